#pragma once
// Implicit pseudo-time steady solver for dw/dt = R(w) (paper eq. 6):
//   (I / dt_i - Abar) dw = R(w^n),   w^{n+1} = w^n + dw,
// with local time steps dt_i = CFL vol_i / sum (|q| + a) S, the CFL ramped by switched evolution
// relaxation CFL^n = min(cfl_max, cfl_start |R^0| / |R^n|), the modified-order Jacobian on the left,
// BILU(0)-preconditioned Krylov solves to a relative tolerance, and an optional first-order start.
// A step that makes a density or pressure non-positive, or a residual NaN, is retried at a quarter
// of the CFL number.
#include <functional>
#include <string>
#include <vector>

#include "src/discretisation/euler.hpp"
#include "src/solvers/steady_params.hpp"

namespace hopf {

struct SteadyStep {
  int step;
  double cfl, residual, linear_residual, wall_s;
  int linear_iterations;
  int retries = 0;           // updates rejected before this one (each at a quarter of the CFL)
  std::string retry_reason;  // why the last of them was rejected (where, what)
};

struct SteadyResult {
  bool converged = false;
  std::string reason;
  int steps = 0;
  long long linear_iterations = 0;
  int retries = 0;  // rejected updates in all
  double residual_initial = 0, residual_final = 0, wall_s = 0;
  std::vector<SteadyStep> history;
  double drop_orders() const { return std::log10(residual_initial / residual_final); }
};

// Progress: called after every step on every rank (print on rank 0).
using SteadyMonitor = std::function<void(const SteadyStep&, double residual_initial)>;

// reference > 0: converge to reference * 10^-residual_drop (and ramp the CFL from it) instead of
// the initial residual; for a start from a nearby solution, pass the free stream's residual.
SteadyResult solve_steady(Euler& E, Field& w, const SteadyParams& p, const SteadyMonitor& monitor = {},
                          double reference = 0.0);

// |R| of the uniform free stream on this grid: the scale of a steady solve from scratch.
double freestream_residual(const Euler& E);

// Density and pressure positive in every cell of every rank. Collective.
bool physical(const Euler& E, const Field& w);

// Where a field goes wrong: the cell with the smallest global id holding a non-finite value (or, with
// state = true, a non-positive density or pressure), as "rank R, block B, cell (i, j), equation V:
// VALUE"; empty when there is none. Collective; every rank gets the same text.
std::string first_bad_cell(const Euler& E, const Field& f, bool state);
// Where the residual R is largest (rank, block, cell, equation, value): said when a solve stalls.
std::string largest_residual_cell(const Euler& E, const Field& R);

// |R| as the solver measures it: the 2-norm over all cells and the four equations.
double residual_norm(const Euler& E, Field& w, Field& R, bool extended = false);

}  // namespace hopf
