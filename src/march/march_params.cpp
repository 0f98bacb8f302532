#include "src/march/march_params.hpp"

#include <string>

#include "blocks/error.hpp"

namespace hopf {

void check(const MarchParams& p) {
  auto positive = [](const char* key, double v) {
    if (!(v > 0)) throw Error(std::string("march.") + key + " = " + std::to_string(v) + ": must be positive");
  };
  positive("dt", p.dt);
  positive("inner_drop", p.inner_drop);
  positive("pseudo_cfl", p.pseudo_cfl);
  positive("linear_tolerance", p.linear_tolerance);
  positive("bracket_width", p.bracket_width);
  if (p.max_inner < 1) throw Error("march.max_inner = " + std::to_string(p.max_inner) + ": must be at least 1");
  if (p.cycles < 2) throw Error("march.cycles = " + std::to_string(p.cycles) + ": must be at least 2 (one is left out of the fit)");
  if (p.period_omega < 0) throw Error("march.period_omega = " + std::to_string(p.period_omega) + ": must be >= 0 (0: hopf.omega_start)");
  if (!(p.pitch_deg != 0) || p.pitch_deg > 5 || p.pitch_deg < -5)
    throw Error("march.pitch_deg = " + std::to_string(p.pitch_deg) + ": must be non-zero and within +-5 degrees");
  if (p.fit_skip_cycles < 0 || p.fit_skip_cycles > p.cycles - 1)
    throw Error("march.fit_skip_cycles = " + std::to_string(p.fit_skip_cycles) + ": must be in [0, cycles - 1]");
}

}  // namespace hopf
