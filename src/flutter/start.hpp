#pragma once
// Starts for Newton on the Hopf system R_A (eq. 19): at the first Mach number of a sweep, Ubar and
// omega from the case file or linear quasi-steady theory and the eigenvector by inverse power
// iteration with the shift i omega (eq. 29-30); where continuation fails, a start from the spectrum.
#include "src/flutter/model.hpp"
#include "src/hopf/hopf_solver.hpp"

namespace hopf {

// hopf.ubar_start / omega_start (or the linear estimate for those given as 0), then inverse power:
// its eigenvalue's imaginary part is omega unless its solves did not converge or it lies outside
// (0.5, 2) times the shift; then omega is the shift. progress: lines on rank 0. Collective.
HopfState hopf_start(CoupledModel& m, PowerResult* power = nullptr, bool progress = true);

// A restart where continuation fails (a mode switch: another mode becomes critical): from a stable
// Ubar at or below 0.6 times ubar (found by steps of 1/1.25 downwards, to 0.02 times it) Ubar is
// scanned upwards in steps of 5%; at each the least stable oscillating eigenvalue is found by
// shift-invert Arnoldi (least_stable_real_part); the state at the first crossing of the imaginary
// axis (the nearer side, its inverse-power eigenvector) starts Newton. Where the model is not symmetric
// each Ubar's spectrum is that of its own static equilibrium (set_equilibrium_ubar), and the model is
// left at the chosen Ubar's. Throws hopf::Error when no
// stable start or no crossing below 2 ubar is found. Collective.
// At incidence the scan also stops (throws) where a probe's static equilibrium needs an incidence beyond
// kScanMaxIncidenceDeg (the range of flow.alpha_deg), where its margin is <= 0 (static divergence), and
// where the static solve fails after three halvings of the step.
constexpr double kScanMaxIncidenceDeg = 20.0;

// The scan's own outcomes that say there is no flutter onset to start from (no crossing in its range,
// static divergence first, the equilibrium beyond the incidence limit or not to be followed): a result
// about the section, not a failure of the solver, so a sweep records the point and does not halve its step.
class NoOnset : public SolveError {
 public:
  using SolveError::SolveError;
};
HopfState spectral_start(CoupledModel& m, double ubar, PowerResult* chosen = nullptr);

}  // namespace hopf
