#include "src/solvers/steady_params.hpp"

#include "blocks/error.hpp"

namespace hopf {

void check(const SteadyParams& p) {
  auto bad = [](const char* key, const auto& v, const char* allowed) { param_error("solver", key, v, allowed); };
  if (!(p.cfl_start > 0.0)) bad("cfl_start", p.cfl_start, "must be positive");
  if (!(p.cfl_max >= p.cfl_start)) bad("cfl_max", p.cfl_max, "must be at least cfl_start");
  if (!(p.residual_drop > 0.0 && p.residual_drop <= 16.0)) bad("residual_drop", p.residual_drop, "must lie in (0, 16]");
  if (p.max_steps < 1) bad("max_steps", p.max_steps, "must be at least 1");
  if (p.krylov != "tfqmr" && p.krylov != "gmres" && p.krylov != "cgs")
    bad("krylov", p.krylov, "allowed: tfqmr, gmres, cgs");
  if (!(p.linear_tolerance > 0.0 && p.linear_tolerance < 1.0))
    bad("linear_tolerance", p.linear_tolerance, "must lie in (0, 1)");
  if (p.max_linear_iterations < 1) bad("max_linear_iterations", p.max_linear_iterations, "must be at least 1");
  if (!(p.muscl_kappa >= -1.0 && p.muscl_kappa <= 1.0)) bad("muscl_kappa", p.muscl_kappa, "must lie in [-1, 1]");
  if (!(p.limiter_k >= 0.0 && p.limiter_k <= 100.0)) bad("limiter_k", p.limiter_k, "must lie in [0, 100]");
  if (p.first_order_steps < 0) bad("first_order_steps", p.first_order_steps, "must not be negative");
}

}  // namespace hopf
