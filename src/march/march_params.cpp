#include "src/march/march_params.hpp"

namespace hopf {

void check(const MarchParams& p) {
  check_keys(p, "march");
  if (p.pitch_deg == 0) param_error("march", "pitch_deg", p.pitch_deg, "must be non-zero and within +-5 degrees");
  if (p.fit_skip_cycles > p.cycles - 1) param_error("march", "fit_skip_cycles", p.fit_skip_cycles, "must be in [0, cycles - 1]");
}

}  // namespace hopf
