#include "src/hopf/hopf_params.hpp"

#include "blocks/error.hpp"

namespace hopf {

void check(const HopfParams& p) {
  auto bad = [](const char* key, const auto& v, const char* allowed) { param_error("hopf", key, v, allowed); };
  if (p.ubar_start < 0) bad("ubar_start", p.ubar_start, "must be positive (or 0 for linear theory)");
  if (p.omega_start < 0) bad("omega_start", p.omega_start, "must be positive (or 0 for linear theory)");
  if (p.max_iterations < 1) bad("max_iterations", p.max_iterations, "must be at least 1");
  if (!(p.residual_drop > 0 && p.residual_drop <= 16)) bad("residual_drop", p.residual_drop, "must lie in (0, 16]");
  if (!(p.relaxation > 0 && p.relaxation <= 1)) bad("relaxation", p.relaxation, "must lie in (0, 1]");
  if (p.lhs != "modified" && p.lhs != "exact") bad("lhs", p.lhs, "allowed: modified, exact");
  if (p.products != "exact" && p.products != "dual" && p.products != "fd")
    bad("products", p.products, "allowed: exact, dual, fd");
  if (!(p.linear_tolerance > 0 && p.linear_tolerance < 1)) bad("linear_tolerance", p.linear_tolerance, "must lie in (0, 1)");
  if (p.max_linear_iterations < 1) bad("max_linear_iterations", p.max_linear_iterations, "must be at least 1");
  if (p.krylov != "tfqmr" && p.krylov != "gmres" && p.krylov != "cgs") bad("krylov", p.krylov, "allowed: tfqmr, gmres, cgs");
  if (p.power_iterations < 1) bad("power_iterations", p.power_iterations, "must be at least 1");
  if (!(p.power_tolerance > 0 && p.power_tolerance < 1)) bad("power_tolerance", p.power_tolerance, "must lie in (0, 1)");
}

}  // namespace hopf
