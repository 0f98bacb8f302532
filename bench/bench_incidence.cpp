// Flutter at mean incidence (issue 18), light case: the general Hopf point against the crossing found
// independently, the static equilibrium solved at a series of Ubar values (solve_static), the critical
// eigenvalue of each (shift-invert Arnoldi about i omega*, eigen_near) and a secant on its real part
// from 0.99 and 1.01 Ubar* to 1e-12. Per case: Ubar*, omega*, the crossing's, the relative differences,
// the deflection, Newton steps and wall times. --march: also time-marching responses from the deflected
// equilibrium at 0.98 and 1.02 Ubar* (the [march] defaults), their fitted growth rates.
//   mpirun -n R build/bench/bench_incidence [--level coarse|medium] [--march] [OUT.json]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "bench/bench_common.hpp"
#include "blocks/cmesh.hpp"
#include "io/output.hpp"
#include "src/flutter/flutter.hpp"

using namespace hopf;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

struct Case {
  double alpha, mach, ubar_start, omega_start;
};

// The eigenvalue of A at the static equilibrium of Ubar u nearest i omega (distance in the plane).
Eigenvalue critical(CoupledModel& m, double u, double omega) {
  set_equilibrium_ubar(m, u);
  const std::vector<Eigenvalue> e = eigen_near(m, u, omega, 4);
  Eigenvalue best = e.at(0);
  for (const Eigenvalue& x : e)
    if (std::hypot(x.first, x.second - omega) < std::hypot(best.first, best.second - omega)) best = x;
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  MpiSession mpi(argc, argv);
  const Comm comm;
  std::string level = "coarse", out;
  bool march = false;
  for (int k = 1; k < argc; ++k)
    if (!std::strcmp(argv[k], "--level") && k + 1 < argc) level = argv[++k];
    else if (!std::strcmp(argv[k], "--march")) march = true;
    else out = argv[k];
  if (out.empty()) out = "bench/results/incidence_" + level + ".json";
  const auto L = make_layout(coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), level_stride(level)), comm);
  const Case cases[] = {{1, 0.5, 1.6311, 0.75}, {2, 0.5, 1.6311, 0.75}, {1, 0.75, 1.70, 0.62}, {2, 0.75, 1.80, 0.62}};
  nlohmann::json list = nlohmann::json::array();
  for (const Case& c : cases) {
    ModelParams p;
    p.flow.mach = c.mach, p.flow.alpha_deg = c.alpha;
    p.hopf.ubar_start = c.ubar_start, p.hopf.omega_start = c.omega_start;
    nlohmann::json j = {{"alpha_deg", c.alpha}, {"mach", c.mach}};
    try {
      double t = now();
      CoupledModel m = build_model(p, L, comm);
      const HopfPoint pt = solve_point(m, false);
      const double t_point = now() - t;
      j.update({{"converged", pt.converged()}, {"reason", pt.newton.reason}, {"newton_iterations", pt.newton.iterations},
                {"point_wall_s", t_point}});
      if (pt.converged()) {
        const double us = pt.state.mu, ws = pt.state.omega, alpha0 = m.ws0[kAlpha] * 180 / M_PI;
        t = now();
        double u0 = 0.99 * us, u1 = 1.01 * us;
        Eigenvalue e0 = critical(m, u0, ws), e1 = critical(m, u1, ws);
        const double re_below = e0.first, re_above = e1.first;
        for (int k = 0; k < 10 && std::abs(u1 - u0) > 1e-12 * us; ++k) {
          const double u2 = u1 - e1.first * (u1 - u0) / (e1.first - e0.first);
          u0 = u1, e0 = e1, u1 = u2, e1 = critical(m, u1, ws);
        }
        j.update({{"ubar", us}, {"omega", ws}, {"equilibrium_alpha_deg", alpha0}, {"crossing_ubar", u1},
                  {"crossing_omega", e1.second}, {"ubar_difference", std::abs(u1 / us - 1)},
                  {"omega_difference", std::abs(e1.second / ws - 1)}, {"real_part_at_0.99", re_below},
                  {"real_part_at_1.01", re_above}, {"crossing_wall_s", now() - t}});
        if (comm.root())
          std::printf("alpha %g deg, M %g: Hopf Ubar %.12f omega %.12f (alpha0 %.4f deg, %d Newton steps, %.1f s); crossing "
                      "%.12f %.12f: %.1e, %.1e (Re %.2e at 0.99, %.2e at 1.01; %.1f s)\n",
                      c.alpha, c.mach, us, ws, alpha0, pt.newton.iterations, t_point, u1, e1.second, std::abs(u1 / us - 1),
                      std::abs(e1.second / ws - 1), re_below, re_above, now() - t);
        for (double f : {0.98, 1.02}) {
          if (!march) break;
          t = now();
          const MarchParams mp;
          const Response r = respond(m, mp, f * us, steps_per_cycle(mp, ws), mp.cycles, false);
          const std::string key = f < 1 ? "march_0.98" : "march_1.02";
          j[key] = {{"ubar", f * us}, {"ok", r.ok()}, {"growth_rate", r.fit.growth_rate}, {"frequency", r.fit.frequency},
                    {"decays", r.decays()}, {"wall_s", now() - t}};
          if (comm.root())
            std::printf("  march at %.2f Ubar*: growth rate %+.4e, frequency %.6f (%s; %.1f s)\n", f, r.fit.growth_rate,
                        r.fit.frequency, r.ok() ? (r.decays() ? "decays" : "grows") : "failed", now() - t);
          std::fflush(stdout);
        }
      } else if (comm.root()) {
        std::printf("alpha %g deg, M %g: not converged (%s)\n", c.alpha, c.mach, pt.newton.reason.c_str());
      }
    } catch (const Error& e) {
      j.update({{"converged", false}, {"reason", e.what()}});
      if (comm.root()) std::printf("alpha %g deg, M %g: %s\n", c.alpha, c.mach, e.what());
    }
    std::fflush(stdout);
    list.push_back(j);
  }
  if (comm.root())
    write_json(out, {{"benchmark", "incidence"}, {"level", level}, {"cells", L->cells()}, {"ranks", comm.size()},
                     {"march", march}, {"cases", list}, {"machine", bench::machine()}});
  return 0;
}
