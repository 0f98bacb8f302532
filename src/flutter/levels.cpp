#include "src/flutter/levels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "blocks/cmesh.hpp"
#include "blocks/error.hpp"
#include "src/flutter/point.hpp"

namespace hopf {

GridConvergence grid_convergence(const std::vector<double>& values, double formal_order) {
  GridConvergence g;
  // the finest run of finite values: a failed level ends what can be compared
  std::vector<double> f;  // finest first
  for (auto it = values.rbegin(); it != values.rend() && std::isfinite(*it); ++it) f.push_back(*it);
  if (f.empty()) {
    g.kind = "incomplete";
    return g;
  }
  g.extrapolated = f[0];
  if (f.size() < 2) {
    g.kind = "incomplete";
    return g;
  }
  constexpr double r = 2.0;
  const double e21 = f[0] - f[1];
  auto band = [&](double gci) { g.gci = gci, g.low = f[0] - gci, g.high = f[0] + gci; };
  if (f.size() == 2) {
    g.kind = "two levels";
    const double d = std::pow(r, formal_order) - 1.0;  // e21 / d: the error left in f1 at the formal order
    g.extrapolated = f[0] + e21 / d;
    band(kGciSafetyTwo * std::abs(e21) / d);
    return g;
  }
  const double e32 = f[1] - f[2];
  const double spread = std::max({f[0], f[1], f[2]}) - std::min({f[0], f[1], f[2]});
  if (e32 == 0.0 && e21 == 0.0) {  // the same value on all three: nothing left to extrapolate
    g.kind = "monotone", g.observed_order = formal_order;
    band(0.0);
    return g;
  }
  const double R = e32 == 0.0 ? INFINITY : e21 / e32;
  if (!(R > 0.0 && R < 1.0)) {  // the levels do not settle monotonically: no order, the spread is the band
    g.kind = R < 0.0 ? "oscillatory" : "diverging";
    band(kGciSafetyThree * spread);
    return g;
  }
  g.kind = "monotone";
  g.observed_order = std::log(1.0 / R) / std::log(r);
  const double d = std::pow(r, std::min(g.observed_order, formal_order)) - 1.0;
  g.extrapolated = f[0] + e21 / d;
  band(kGciSafetyThree * std::abs(e21) / d);
  return g;
}

void check_level_list(const std::vector<std::string>& levels, const std::string& where) {
  static const std::vector<std::string> order{"vcoarse", "coarse", "medium", "fine", "xfine", "xxfine"};
  for (const std::string& l : levels)
    if (std::find(order.begin(), order.end(), l) == order.end())
      throw InputError(where + ": unknown grid level '" + l + "' (allowed: " + kLevelNames + ")");
  if (levels.size() < 2) throw InputError(where + ": give two or more levels, e.g. medium,fine,xfine");
  for (size_t k = 1; k < levels.size(); ++k)
    if (std::find(order.begin(), order.end(), levels[k]) != std::find(order.begin(), order.end(), levels[k - 1]) + 1)
      throw InputError(where + ": '" + levels[k] + "' after '" + levels[k - 1] + "': the levels must run coarsest first, each the next "
                  "finer one (" + kLevelNames + ")");
}

namespace {

constexpr double kSameMach = 1e-9;

const SweepPoint* at_mach(const std::vector<SweepPoint>& pts, double mach) {
  for (const SweepPoint& p : pts)
    if (std::abs(p.mach - mach) < kSameMach) return &p;
  return nullptr;
}

// The coarser level's converged point c as the start of this level's: its state and mode prolonged (rank 0).
SweepPoint prolonged(const SweepPoint& c, const Layout& coarse, const Layout& fine, const Comm& comm) {
  SweepPoint s;
  s.mach = c.mach, s.ubar = c.ubar, s.omega = c.omega, s.converged = true;
  s.equilibrium = c.equilibrium;
  if (comm.root()) {
    s.state = prolong_global(coarse, fine, c.state, 0);
    s.P1 = prolong_global(coarse, fine, c.P1, 4);
    s.P2 = prolong_global(coarse, fine, c.P2, 4);
  }
  return s;
}

// One Mach number on a finer level: from the coarser level's point there (coarse, may be null or failed), else
// (or where that fails) by continuation from this level's last converged point (last, may be null).
SweepPoint level_point(const ModelParams& base, const SweepParams& sweep, const SweepPoint& target, const SweepPoint* last,
                       const Layout& coarse_layout, std::shared_ptr<const Layout> layout, const Comm& comm) {
  SweepPoint p;
  std::string from;
  if (target.converged) {
    const SweepPoint start = prolonged(target, coarse_layout, *layout, comm);
    p = sweep_point(base, target.mach, &start, sweep, layout, comm);
    from = "from the coarser level's point";
    if (p.converged) {
      const double du = p.ubar / target.ubar - 1, dw = p.omega / target.omega - 1;
      if (std::abs(du) > kSequenceJump || std::abs(dw) > kSequenceJump) {
        char why[200];
        std::snprintf(why, sizeof why, "; Ubar %+.1f%%, omega %+.1f%% from the coarser level's point (a mode switch, or the "
                      "grids disagree that much)", 100 * du, 100 * dw);
        p.reason += why;
      }
      return p;
    }
    if (comm.root()) std::printf("sweep M = %.4f: from the coarser level's point: %s\n", target.mach, p.reason.c_str());
  }
  if (!last && target.converged) return p;  // nothing else to start from
  SweepPoint q = sweep_point(base, target.mach, last, sweep, layout, comm);
  q.reason += last ? "; by continuation from M = " + std::to_string(last->mach) + " on this level"
                   : "; from the case's start (hopf.ubar_start)";
  if (!target.converged) return q;
  return q.converged ? q : p;
}

}  // namespace

LevelSweeps run_level_sweeps(const ModelParams& base, const SweepParams& sweep, const std::vector<std::string>& levels,
                             const std::vector<std::shared_ptr<const Layout>>& layouts, const Comm& comm,
                             std::vector<std::vector<SweepPoint>> done, const LevelCallback& on_point) {
  if (levels.size() != layouts.size() || levels.empty()) throw InternalError("run_level_sweeps: one layout per level");
  done.resize(levels.size());
  LevelSweeps out;
  out.levels = levels;
  out.sweeps.resize(levels.size());
  auto say = [&](size_t l, const char* what) {
    if (comm.root())
      std::printf("sweep --levels: level %zu of %zu, %s (%d cells)%s\n", l + 1, levels.size(), levels[l].c_str(),
                  layouts[l]->cells(), what);
    std::fflush(stdout);
  };
  say(0, ": the Mach list with continuation and step control");
  out.sweeps[0] = by_mach(run_sweep(base, sweep, layouts[0], comm, done[0], [&](const std::vector<SweepPoint>& pts) {
    if (on_point) on_point(0, pts);
  }));
  for (size_t l = 1; l < levels.size(); ++l) {
    say(l, ": each Mach number from the coarser level's point");
    std::vector<SweepPoint> pts = by_mach(done[l]);
    std::ptrdiff_t last = -1;  // this level's last converged point, by index (pts grows)
    for (size_t k = 0; k < pts.size(); ++k)
      if (pts[k].converged) last = std::ptrdiff_t(k);
    for (const SweepPoint& target : out.sweeps[l - 1]) {
      if (at_mach(pts, target.mach)) continue;  // from the checkpoint
      SweepPoint p = level_point(base, sweep, target, last >= 0 ? &pts[size_t(last)] : nullptr, *layouts[l - 1], layouts[l], comm);
      p.inserted = target.inserted;
      if (comm.root())
        std::printf("sweep %s M = %.4f: %s  Ubar = %.8f  omega = %.8f  newton %2d  steady %.1f s  hopf %.1f s%s\n",
                    levels[l].c_str(), p.mach, p.converged ? "converged" : "FAILED   ", p.ubar, p.omega, p.newton_iterations,
                    p.steady_wall_s, p.hopf_wall_s, p.reason.empty() || p.reason == "converged" ? "" : ("  (" + p.reason + ")").c_str());
      std::fflush(stdout);
      pts.push_back(std::move(p));
      if (pts.back().converged) last = std::ptrdiff_t(pts.size() - 1);
      if (on_point) on_point(l, pts);
    }
    out.sweeps[l] = by_mach(pts);
  }
  return out;
}

std::vector<ConvergencePoint> convergence_table(const LevelSweeps& s) {
  std::vector<ConvergencePoint> table;
  if (s.sweeps.empty()) return table;
  for (const SweepPoint& first : s.sweeps[0]) {
    ConvergencePoint c;
    c.mach = first.mach;
    for (const std::vector<SweepPoint>& level : s.sweeps) {
      const SweepPoint* p = at_mach(level, first.mach);
      const bool ok = p && p->converged;
      c.ubar.push_back(ok ? p->ubar : NAN), c.omega.push_back(ok ? p->omega : NAN);
      if (ok && std::isfinite(p->max_mach)) c.max_mach = p->max_mach;
    }
    c.formal_order = c.max_mach > 1.0 ? 1.0 : 2.0;
    c.ubar_band = grid_convergence(c.ubar, c.formal_order), c.omega_band = grid_convergence(c.omega, c.formal_order);
    table.push_back(std::move(c));
  }
  return table;
}

}  // namespace hopf
