#pragma once
// The flutter boundary over a Mach list (paper section VII, DESIGN.md s7). Each point starts from the
// last converged one (steady state, Ubar, omega, eigenvector); a point that fails or jumps in Ubar by
// more than sweep.max_ubar_jump is retried from the last good point with the Mach step halved, down
// to sweep.min_mach_step; then a point that does not converge is recorded as failed and the sweep
// goes on, while a converged point that still jumps is kept (flagged in its reason). Where
// continuation fails the point restarts from the spectrum (spectral_start); sweep.check_lowest makes
// sure each point is the lowest crossing.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "src/flutter/model.hpp"
#include "src/flutter/sweep_params.hpp"

namespace hopf {

struct SweepPoint {
  double mach = 0, ubar = 0, omega = 0, wall_s = 0, steady_wall_s = 0, hopf_wall_s = 0;
  bool converged = false, inserted = false;  // inserted: a point the step control added
  bool spectral_restart = false;             // continuation failed; restarted from the spectrum (not stored)
  bool no_onset = false;                     // failed: the spectral restart found no onset to start from (NoOnset)
  int newton_iterations = 0;
  std::string reason;
  std::vector<double> P1, P2, state;    // global layout (rank 0); empty for a failed point
  std::vector<double> equilibrium;      // at incidence: the structure's static equilibrium [h, hdot, alpha, alphadot]
  double static_margin = NAN;           // at incidence: that equilibrium's static margin (< 0: statically unstable)
  std::vector<double> residual_history;  // |R_A| per Newton step
  // sweep.lyapunov: the point's criticality (src/flutter/criticality.hpp); has_lyapunov false otherwise
  // or where l1 failed (the reason says why)
  bool has_lyapunov = false;
  double lyapunov_l1 = 0, lyapunov_step_sensitivity = 0, dreal_dubar = 0, lyapunov_wall_s = 0;
  double lco_pitch_amplitude_coefficient = 0, lco_plunge_amplitude_coefficient = 0;  // rad, chords per sqrt(Ubar - Ubar*)
  std::string criticality() const;  // "supercritical", "subcritical", "undetermined" or "" (no l1)
  // hopf trace: the arclength from the first point (the (Mach, Ubar / trace.ubar_scale) plane) and the
  // step of the next prediction (a restart goes on with it); NaN for a sweep's points
  double arclength = NAN, trace_next_step = NAN;
  bool trace_station = false;  // solved at one of the case's sweep.mach (the comparison with a sweep)
  // the steady state's largest local Mach number (every rank; NaN for a failed point or one read from a checkpoint
  // before max_local_mach was applied to it): above 1, the flow has a shock (hopf sweep --levels' formal order)
  double max_mach = NAN;
};

// The largest local Mach number of a global-layout state (4 conserved numbers per cell); NaN for an empty one.
double max_local_mach(const std::vector<double>& state, double gamma);

// The flutter mode's plunge against its pitch at a converged point, from the eigenvector's structural
// part (P normalised to pitch = i): |h| / |alpha| (chords per radian) and the phase of h relative to alpha
// (degrees, in (-180, 180]); NaN without an eigenvector.
struct ModeMix {
  double plunge_pitch_ratio = NAN, plunge_phase_deg = NAN;
};
ModeMix mode_mix(const SweepPoint& p);

// One Mach number: steady state and Hopf point, from the last good point when there is one (else
// from hopf_start). Never throws for a failed solve: the point says why. Collective.
SweepPoint sweep_point(const ModelParams& base, double mach, const SweepPoint* good, const SweepParams& sweep,
                       std::shared_ptr<const Layout> layout, const Comm& comm);

// Called on every rank after each finished point with every point so far (finish order).
using SweepCallback = std::function<void(const std::vector<SweepPoint>& points)>;

// The Mach numbers of sweep.mach above the last of `done` (a restart), in order, with the step
// control above; progress lines on rank 0. Returns done and the new points, in finish order (the
// step control finishes inserted points before their target). Collective.
std::vector<SweepPoint> run_sweep(const ModelParams& base, const SweepParams& sweep, std::shared_ptr<const Layout> layout,
                                  const Comm& comm, std::vector<SweepPoint> done = {}, const SweepCallback& on_point = {});

// Points in Mach order (stable: the finish order among equal Mach numbers).
std::vector<SweepPoint> by_mach(std::vector<SweepPoint> points);

}  // namespace hopf
