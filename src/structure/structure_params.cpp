#include "src/structure/structure_params.hpp"

#include <cmath>
#include "blocks/error.hpp"

namespace hopf {

void check(const StructureParams& p) {
  auto bad = [](const char* key, const auto& v, const char* allowed) { param_error("structure", key, v, allowed); };
  if (!(p.mu_s > 0.0)) bad("mu_s", p.mu_s, "the mass ratio must be positive");
  if (!(p.r_alpha > 0.0)) bad("r_alpha", p.r_alpha, "the radius of gyration must be positive");
  if (!(std::abs(p.x_alpha) < 2.0)) bad("x_alpha", p.x_alpha, "must lie in (-2, 2) semichords");
  if (!(p.r_alpha * p.r_alpha > p.x_alpha * p.x_alpha))
    bad("r_alpha", p.r_alpha, "r_alpha^2 must exceed x_alpha^2 (else the mass matrix of eq. 8 is singular)");
  if (!(p.omega_r > 0.0)) bad("omega_r", p.omega_r, "the frequency ratio must be positive");
  if (!(std::abs(p.x_ea) < 10.0 && std::abs(p.y_ea) < 10.0)) bad("x_ea", p.x_ea, "elastic axis too far away");
}

}  // namespace hopf
