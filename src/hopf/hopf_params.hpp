#pragma once
// Settings of the Hopf solve (case file section [hopf]).
#include <string>

namespace hopf {

struct HopfParams {
  double ubar_start = 0.0;        // starting Ubar; 0: from linear quasi-steady theory
  double omega_start = 0.0;       // starting omega (U t / c time); 0: from linear quasi-steady theory
  int max_iterations = 40;        // Newton steps (eq. 26) at most
  double residual_drop = 8.0;     // orders to reduce |R_A| by (or round-off)
  double relaxation = 1.0;        // psi in (0, 1]
  std::string lhs = "exact";      // exact: eq. (20) with the exact A (Abar preconditions); modified: eq. (27)
  std::string products = "exact"; // A x products: exact (assembled exact A_ff), dual (matrix-free dual
                                  // numbers, the same to round-off) or fd (central differences, eq. 23)
  double linear_tolerance = 1e-3; // relative residual of each Newton step's linear solve
  int max_linear_iterations = 400;
  std::string krylov = "tfqmr";
  int power_iterations = 3;       // inverse power steps (eq. 29-30) at most: a start for Newton (bench_solvers)
  double power_tolerance = 1e-5;  // relative residual of each inverse power solve
  bool omit_upper = false;        // Fig. 3 experiment: drop + omega I from the left-hand side
  bool omit_lower = false;        // ... drop - omega I
};

void check(const HopfParams& p);

}  // namespace hopf
