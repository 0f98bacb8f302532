#include "src/flutter/point.hpp"

#include <chrono>
#include <cstdio>
#include <string>

#include "src/flutter/start.hpp"

namespace hopf {

void print_hopf_step(const HopfStep& h) {
  std::printf("  newton %3d  |R_A| %10.4e  Ubar %.10f  omega %.10f  krylov %4d (%.1e)  %7.2f s%s\n", h.iteration,
              h.residual, h.mu, h.omega, h.linear_iterations, h.linear_residual, h.wall_s,
              h.attempt > 1 || h.relaxation < 1
                  ? ("  psi " + std::to_string(h.relaxation) + (h.attempt > 1 ? " (retry)" : "")).c_str()
                  : "");
  std::fflush(stdout);
}

HopfPoint solve_point(CoupledModel& m, bool progress) {
  HopfPoint p;
  const auto t0 = std::chrono::steady_clock::now();
  p.state = hopf_start(m, &p.power, progress);
  p.power_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool say = progress && m.comm().root();
  p.newton = solve_hopf(*m.problem, p.state, m.params.hopf, [&](const HopfStep& h) {
    if (say) print_hopf_step(h);
  });
  return p;
}

}  // namespace hopf
