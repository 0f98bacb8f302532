#include "src/hopf/hopf_params.hpp"

namespace hopf {

void check(const HopfParams& p) { check_keys(p, "hopf"); }

}  // namespace hopf
