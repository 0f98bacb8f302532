#include "src/structure/structure_params.hpp"

namespace hopf {

void check(const StructureParams& p) {
  check_keys(p, "structure");
  if (!(p.r_alpha * p.r_alpha > p.x_alpha * p.x_alpha))
    param_error("structure", "r_alpha", p.r_alpha, "r_alpha^2 must exceed x_alpha^2 (else the mass matrix of eq. 8 is singular)");
}

}  // namespace hopf
