#pragma once
// The static aeroelastic equilibrium at one Ubar (flutter at mean incidence): the steady flow about the
// section deflected by its own mean loads. With w_s = [h, 0, alpha, 0] eq. (8) at rest reads
//   (2 omega_r / Ubar)^2 h = 2 C_l / (mu_s pi),   (2 r_alpha^2 / Ubar^2) (alpha + k_alpha3 alpha^3) = 4 C_m / (mu_s pi),
// the loads those of the flow R_f(w_f, w_s) = 0 on the grid moved by eq. (9) (C_l normal to the free
// stream, C_m about the displaced elastic axis). Newton on the coupled system R(w_f, w_s, Ubar) = 0:
// each step solves A [dw_f; dw_s] = -[0; R_s] with the exact coupled Jacobian A (the structure then sees
// the loads' whole response through the fluid), moves the grid by dw_s (at most kStaticMaxPitchStep in
// pitch) and re-converges the fluid there with the steady solver from w_f + dw_f, so every iterate's
// fluid is a converged steady state. At zero incidence on a symmetric section w_s = 0 at every Ubar.
#include <cmath>

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace hopf {

struct CoupledModel;

constexpr double kStaticMaxPitchStep = 0.05;  // radians: the largest pitch change of one Newton step
constexpr double kStaticTolerance = 1e-11;    // the last update of h, alpha (chords, radians) when converged
constexpr int kStaticContinuationSteps = 6;   // where Newton fails: solves at 0.5, 0.583, ... of Ubar first

struct StaticStep {
  int iteration = 0;
  double h = 0, alpha = 0;          // the deflection (chords, radians) this iteration's fluid is solved at
  double structure_residual = 0;    // |R_s| of eq. (8) with this flow's loads
  double cl = 0, cm = 0;
  double update = 0;                // max |dh|, |dalpha| of the Newton step taken after it (0 on the last)
  int steady_steps = 0;
  long long linear_iterations = 0;  // the coupled solve's Krylov iterations
  double wall_s = 0;
};

struct StaticResult {
  bool converged = false;
  std::string reason;
  double ubar = 0;
  Eigen::Vector4d ws = Eigen::Vector4d::Zero();  // [h, hdot, alpha, alphadot] at the equilibrium
  double cl = 0, cm = 0, cd = 0;                 // the loads at the equilibrium (C_m about the displaced axis)
  double structure_residual = 0;                 // |R_s| (eq. 8) with these loads
  // The aerodynamic stiffness at the equilibrium: dC_l/dalpha and dC_m/dalpha with the fluid re-converged
  // (-A_sf A_ff^-1 A_fs plus the loads' dependence on the grid at fixed fluid), per radian of pitch.
  double dcl_dalpha = 0, dcm_dalpha = 0;
  // Ubar at which the pitch spring's tangent equals that stiffness,
  // 2 r_alpha^2 (1 + 3 k_alpha3 alpha^2) / Ubar^2 = 4 dC_m/dalpha / (mu_s pi)
  // (static divergence at this state; infinite where dC_m/dalpha <= 0).
  double divergence_ubar = 0;
  // The static margin 1 - (Ubar / divergence_ubar)^2: the pitch equation's tangent stiffness over the
  // spring's. The static Jacobian's determinant has its sign (the plunge spring is positive and the
  // steady loads do not depend on h), so < 0 is a statically unstable equilibrium (a real eigenvalue
  // > 0): one past static divergence, or on a branch the section does not reach from rest.
  double margin = NAN;  // computed with the stiffness only
  std::vector<StaticStep> history;
  double wall_s = 0;
};

// Moves m's equilibrium to the static one at ubar, starting from m's current w0 and ws0 (where that fails,
// by continuation in Ubar from 0.5 ubar in kStaticContinuationSteps steps), and rebuilds
// m.problem there; m.symmetric is left as it is (a symmetric model stays at w_s = 0 and only its loads
// and stiffness are computed). Throws hopf::Error when it does not converge (the message says which
// step and why: a steady solve failing, the update growing as beyond the divergence speed). Collective.
// stiffness: also the aerodynamic stiffness and the margin (one more fluid solve); where the margin is
// negative (Newton from a small deflection can land on an unstable branch past the undeflected
// section's divergence speed) the solve is repeated by continuation in Ubar from 0.5 ubar, and the
// statically stable result of the two is kept (the unstable one where both are).
StaticResult solve_static(CoupledModel& m, double ubar, bool progress = false, bool stiffness = true);

// The aerodynamic stiffness (dcl_dalpha, dcm_dalpha), divergence_ubar and margin of res at m's current
// equilibrium (m.problem, m.ws0: a static solve's, or a Hopf point's on the general system) and ubar:
// one fluid solve. Collective.
void aerodynamic_stiffness(CoupledModel& m, double ubar, StaticResult& res);

}  // namespace hopf
