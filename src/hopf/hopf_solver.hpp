#pragma once
// The direct Hopf point of the symmetric problem (paper section III, eq. 19), by the modified Newton
// iteration of section VI (eq. 26-28), started from the inverse power method (eq. 29-30).
//   R_A(P1, P2, mu, w) = [ A P1 + w P2 ;  A P2 - w P1 ;  S^T P1 ;  S^T P2 - 1 ]          (19)
//   dR_A/dw_A ~ [[Abar, w I, Abar_mu P1, P2], [-w I, Abar, Abar_mu P2, -P1], [S^T,0,0,0], [0,S^T,0,0]]  (27)
//   w_A <- w_A + psi dw_A,   (dR_A/dw_A) dw_A = -R_A                                        (26)
// The right-hand side uses the exact products A P1, A P2.
#include <functional>
#include <string>
#include <vector>

#include "src/hopf/bordered.hpp"
#include "src/hopf/hopf_params.hpp"
#include "src/hopf/problem.hpp"

namespace hopf {

struct HopfState {
  VectorXd P1, P2;  // A layout
  double mu = 0, omega = 0;
  double nu = 0;  // the second parameter (EquilibriumProblem::nu): set and changed by solve_hopf_on_line only
};

struct HopfStep {
  int iteration;
  double residual, mu, omega;
  int linear_iterations;
  double linear_residual, wall_s;
  double relaxation;  // psi of the step taken (after halvings of the line search)
  int attempt;        // 1; 2 on the retry with half the relaxation
  double nu = 0;      // the second parameter (solve_hopf_on_line)
};

struct HopfResult {
  bool converged = false;
  std::string reason;
  int iterations = 0;
  int attempts = 1;  // 2 when the first Newton run failed and was retried with half the relaxation
  long long linear_iterations = 0;
  double residual_initial = 0, residual_final = 0, wall_s = 0;
  std::vector<HopfStep> history;
};

using HopfMonitor = std::function<void(const HopfStep&)>;

// |R_A| and, optionally, its parts A P1 + w P2 and A P2 - w P1 (A layout) and the two scalars.
double hopf_residual(HopfProblem& pb, const HopfState& s, VectorXd* r1 = nullptr, VectorXd* r2 = nullptr,
                     double* r3 = nullptr, double* r4 = nullptr);

// A Newton run whose |R_A| has not fallen below its smallest value so far for this many steps stops
// (wandering: the start is outside the basin), so that a failing run costs a fraction of max_iterations.
constexpr int kNewtonNoProgressSteps = 10;
// Newton stops where Ubar or omega has grown past this many times its start (at least 1): a run heading off
// is given up there (xfine M 0.9 from Ubar 3.2445, omega 0.3468 went to Ubar 1664 at step 5, 3.5e7 at step 6,
// past the bound, and 1e77 at step 8; not rerun with the bound).
constexpr double kNewtonRunaway = 1000.0;
// The loosest linear tolerance of a Newton step (forcing_term in hopf_solver.cpp), and the next step's
// estimated change of Ubar and omega (relative) below which the polish to round-off stops.
constexpr double kMaxForcing = 0.1;
constexpr double kPolishedChange = 1e-13;

// A failed Newton run (divergence, non-finite R_A, no convergence in max_iterations) is retried once
// from the same start with half the relaxation. On return omega > 0 (the conjugate point is mapped to
// it); a point with omega -> 0 (a real eigenvalue, static divergence) is reported as not converged.
HopfResult solve_hopf(HopfProblem& pb, HopfState& s, const HopfParams& p, const HopfMonitor& monitor = {});

// The general Hopf system, for an equilibrium w0 that moves with mu (flutter at mean incidence; the
// paper's eq. 16 with its equilibrium rows): unknowns w0, P1, P2, mu, w with
//   R(w0, mu) = 0,  A(w0, mu) P1 + w P2 = 0,  A P2 - w P1 = 0,  S^T P1 = 0,  S^T P2 = 1.
// Newton's step eliminates the equilibrium: dw0 = a + dmu b with A a = -R and A b = -R_mu (one solve
// with the two right-hand sides in the real form's halves), which leaves the bordered system of (20)
// with the mu column A_mu P + B(P, b) (the total derivative of A P along the equilibrium's path) and
// the right-hand side -(A P1 + w P2 + B(P1, a), A P2 - w P1 + B(P2, a), S^T P1, S^T P2 - 1),
// B = R_ww the problem's second derivative. A trial iterate whose residual grows tenfold is tried again
// with its equilibrium settled at its mu by the problem (EquilibriumProblem::settle: the static solve)
// before the relaxation is halved. |R| here is the norm of all five parts. The equilibrium is
// the problem's: on return it is the converged one (the start's where Newton failed). Retry and the
// conjugate point as solve_hopf. With R = 0 and R_mu = 0 at the start (the symmetric problem) a = b = 0
// and the iterates are solve_hopf's.
HopfResult solve_hopf_general(EquilibriumProblem& pb, HopfState& s, const HopfParams& p, const HopfMonitor& monitor = {});

// The general system with the point (nu, mu) on a line of the parameter plane,
//   (nu, mu) = (nu0, mu0) + sigma (dnu, dmu),
// sigma the Newton unknown in place of mu: the corrector of pseudo-arclength continuation (the line
// through the predictor normal to the curve's tangent, trace_hopf_curve), or a fixed mu (dnu = 1,
// dmu = 0: nu free) or a fixed nu (dnu = 0, dmu = 1: solve_hopf_general at s.nu). The mu column of the
// bordered system becomes the derivative along the line, dmu (A_mu P + ...) + dnu (A_nu P + ...), with
// dw0/dsigma from A b = -(dmu R_mu + dnu R_nu). The start's (s.nu, s.mu) is projected onto the line;
// the problem must be at s.nu with its equilibrium there (pb.nu() == s.nu). Converged: |R| as
// solve_hopf_general and the last updates of mu and nu below 1e-10 relative. On failure s, nu and the
// equilibrium are the start's. Requires pb.has_nu() where dnu != 0. A failed run on a line is retried once
// at half the relaxation, one on a plane is not (its caller, the trace, takes a shorter step instead): the
// trace with omega in the arclength was measured so (medium heavy M 0.82-0.90); on a line the retry is
// kept: the validated traces were made with it, and without it (and with distances rounded otherwise) the
// medium light trace M 0.895-0.905 took another path, following the mode change at M 0.8987 into a rise
// where the line corrector stalls. Along the coarse heavy trace M 0.80-0.90 none of 46 failed correctors
// converged when retried.
//
// With (tnu, tmu) not zero the corrector solves on a plane through (nu, mu, w) instead: the unknown in w's
// place, tau, moves w by tw dtau and nu, mu by tnu dtau, tmu dtau (its column tw (P2, -P1) + the total
// derivative along (tnu, tmu), its equilibrium derivative one more linear solve a step). The trace's
// arclength with w in it (trace.omega_scale), where the curve turns faster in w than in (nu, mu): the
// line's system is singular where the curve's tangent has no (nu, mu) part. The start must lie on the
// plane (it is not projected).
struct ParameterLine {
  double nu0 = 0, mu0 = 0;
  double dnu = 0, dmu = 1;
  double tnu = 0, tmu = 0, tw = 1;
  bool plane() const { return tnu != 0 || tmu != 0; }
};
HopfResult solve_hopf_on_line(EquilibriumProblem& pb, HopfState& s, const ParameterLine& line, const HopfParams& p,
                              const HopfMonitor& monitor = {});

// Inverse power iteration with the shift i w_s (eq. 29-30), on Abar as the paper (p.lhs = "modified")
// or on the exact A with Abar's BILU(0) as preconditioner (p.lhs = "exact"); on return s.P1 + i s.P2
// is the eigenvector normalised to S^T P = i and the eigenvalue nearest i w_s is returned as (re, im).
// s.mu is the Ubar at which the matrix is taken.
struct PowerResult {
  double re = 0, im = 0, change = 0;  // change: sine of the angle between the last two iterates
  bool solves_converged = true;       // every linear solve reached power_tolerance
  int iterations = 0;
  long long linear_iterations = 0;
};
PowerResult inverse_power(HopfProblem& pb, double omega_shift, HopfState& s, const HopfParams& p);

// The options of Newton's bordered system (eq. 20 with the exact A, or eq. 27 with Abar, as p.lhs) from the
// Hopf settings: the fluid part's preconditioner and its levels, the Fig. 3 omissions. hopf export solves
// this very system.
BorderedOptions newton_options(const HopfParams& p);

}  // namespace hopf
