#include "src/physics/flow_params.hpp"

namespace hopf {

void check(const FlowParams& p) { check_keys(p, "flow"); }

}  // namespace hopf
