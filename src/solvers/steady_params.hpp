#pragma once
// Implicit pseudo-time steady solver settings (case file section [solver]).
#include <string>

namespace hopf {

struct SteadyParams {
  double cfl_start = 5.0;         // first pseudo-time CFL number
  double cfl_max = 1e6;           // ceiling of the switched-evolution-relaxation ramp
  double residual_drop = 10.0;    // orders of magnitude to converge the residual by
  int max_steps = 300;            // nonlinear steps at most
  std::string krylov = "tfqmr";   // tfqmr | gmres | cgs
  double linear_tolerance = 0.1;  // relative residual of each linear solve
  int max_linear_iterations = 200;
  double muscl_kappa = 1.0 / 3.0; // 1/3 (third-order upwind-biased, the default: README) or 0 (Fromm)
  double limiter_k = 5.0;         // Van Albada eps = (limiter_k h)^3 q_ref^2 per face; 0: fixed eps 1e-6
  int first_order_steps = 0;      // steps with first-order fluxes before MUSCL is switched on
  bool newton_krylov = true;      // Krylov on the exact Jacobian, Abar only in the preconditioner
  bool polish = false;            // once converged, go on while a step still halves |R| (to round-off),
  int extended_polish_steps = 2;  // then this many Newton steps on the binary128 residual (0: none)
};

void check(const SteadyParams& p);

}  // namespace hopf
