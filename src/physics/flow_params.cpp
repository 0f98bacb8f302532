#include "src/physics/flow_params.hpp"

#include <cmath>
#include "blocks/error.hpp"

namespace hopf {

void check(const FlowParams& p) {
  auto bad = [](const char* key, const auto& v, const char* allowed) { param_error("flow", key, v, allowed); };
  if (!(p.mach > 0.0 && p.mach < 5.0)) bad("mach", p.mach, "must lie in (0, 5)");
  if (!(std::abs(p.alpha_deg) <= 20.0)) bad("alpha_deg", p.alpha_deg, "must lie in [-20, 20] degrees");
  if (!(p.gamma > 1.0 && p.gamma < 2.0)) bad("gamma", p.gamma, "must lie in (1, 2)");
}

}  // namespace hopf
