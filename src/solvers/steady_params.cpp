#include "src/solvers/steady_params.hpp"

namespace hopf {

void check(const SteadyParams& p) {
  check_keys(p, "solver");
  if (!(p.cfl_max >= p.cfl_start)) param_error("solver", "cfl_max", p.cfl_max, "must be at least cfl_start");
}

}  // namespace hopf
