#pragma once
// The flutter boundary on several grid levels and its discretisation error band (hopf sweep --levels).
//
// Every Mach number is solved on each level, coarsest first; a finer level's point starts from the point of
// the level below at the same Mach number, its steady state and mode prolonged (blocks/prolong.hpp), Ubar
// and omega as they are: no inverse power, no continuation in Mach past the first level. Where that start
// fails the point is solved by continuation from this level's previous point, as a plain sweep does.
//
// The error band per Mach number (Roache, "Quantification of uncertainty in computational fluid
// dynamics", Annu. Rev. Fluid Mech. 29, 1997; Celik et al., J. Fluids Eng. 130, 2008), levels refined by
// r = 2, f1 the finest value, f2, f3 the next coarser ones:
//   e21 = f1 - f2, e32 = f2 - f3, R = e21 / e32
//   0 < R < 1 (monotone):  p = ln(1/R) / ln r (observed order), p* = min(p, p_formal)
//                          f_ext = f1 + e21 / (r^p* - 1)       (Richardson extrapolate)
//                          GCI   = Fs |e21| / (r^p* - 1)       (Fs = 1.25)
//   R < 0 (oscillatory) or R >= 1 (not converging): no extrapolate (f_ext = f1), GCI = Fs (max f - min f)
//   two levels:            p* = p_formal, f_ext = f1 + e21 / (r^p* - 1), GCI = 3 |e21| / (r^p* - 1)
// The band is f1 +- GCI (it holds f_ext, since Fs >= 1). p_formal = 2 (the MUSCL scheme's order) in shock-free
// flow, 1 where the finest level's steady flow is supersonic somewhere (a captured shock: integrated loads
// converge at first order downstream of it whatever the scheme's order, Carpenter & Casper, AIAA J. 37(9),
// 1999); p* is held at p_formal where the observed order is higher, as Roache advises, so a band is never
// narrowed by a lucky ratio of three coarse levels.
#include <string>
#include <vector>

#include "src/flutter/sweep.hpp"

namespace hopf {

struct GridConvergence {
  double extrapolated = NAN;    // f_ext
  double observed_order = NAN;  // p (NaN with two levels or where the levels do not converge monotonically)
  double gci = NAN;             // absolute half-width of the band about the finest value
  double low = NAN, high = NAN; // f1 -+ GCI
  std::string kind;             // "monotone", "oscillatory", "diverging", "two levels", "incomplete" (a level failed)
};

// values: one per level, coarsest first, each level with twice the cells each way of the one before; NaN for a
// level whose point failed (then only the finest run of finite values counts, "incomplete" below two).
GridConvergence grid_convergence(const std::vector<double>& values, double formal_order = 2.0);

// Throws hopf::Error (starting with `where`) unless levels are two or more grid level names, coarsest first,
// each the next finer one of the one before (vcoarse, coarse, medium, fine, xfine, xxfine).
void check_level_list(const std::vector<std::string>& levels, const std::string& where);

constexpr double kGciSafetyThree = 1.25, kGciSafetyTwo = 3.0;

// Levels' sweeps over one Mach list: sweeps[l] are level l's points in Mach order, all levels at the same Mach
// numbers (the first level's, its inserted points included).
struct LevelSweeps {
  std::vector<std::string> levels;
  std::vector<std::vector<SweepPoint>> sweeps;
};

// Called on every rank after each finished point: the level's index and its points so far.
using LevelCallback = std::function<void(size_t level, const std::vector<SweepPoint>& points)>;

// layouts[l]: level l's grid, coarsest first (twice the cells each way per level). done[l]: level l's points
// from a checkpoint (a restart goes on after them; the first level's sweep restarts as run_sweep does).
// Collective.
LevelSweeps run_level_sweeps(const ModelParams& base, const SweepParams& sweep, const std::vector<std::string>& levels,
                             const std::vector<std::shared_ptr<const Layout>>& layouts, const Comm& comm,
                             std::vector<std::vector<SweepPoint>> done = {}, const LevelCallback& on_point = {});

// Per Mach number of the first level: each level's Ubar and omega (NaN where failed) and their convergence.
struct ConvergencePoint {
  double mach = 0;
  double max_mach = NAN;      // the finest converged level's largest local Mach number
  double formal_order = 2.0;  // 1 where max_mach > 1 (a shock), else 2
  std::vector<double> ubar, omega;  // per level, coarsest first
  GridConvergence ubar_band, omega_band;
};
std::vector<ConvergencePoint> convergence_table(const LevelSweeps& s);

}  // namespace hopf
