// Steady solver costs and results.
//  1. NACA0012, M = 0.8, alpha = 0, medium grid: steps to 10 orders, wall time, Krylov iterations per
//     linear solve; Newton-Krylov (exact Jacobian operator, Abar preconditioner) against the
//     modified-order matrix on both sides, measured in the same run.
//  2. M = 0.8, alpha = 1.25 deg on all four levels, without and with the point-vortex far field:
//     CL, CD, CM (published grid-converged Euler values: CL about 0.35, CD about 0.022).
//   mpirun -n R build/bench/bench_steady [bench/results/steady_npR.json] [--quick]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "bench/bench_common.hpp"
#include "blocks/cmesh.hpp"
#include "io/output.hpp"
#include "src/discretisation/loads.hpp"
#include "src/solvers/steady.hpp"

using namespace hopf;

namespace {

struct Outcome {
  SteadyResult res;
  Loads loads;
};

Outcome run(const Comm& comm, const std::vector<Block>& fine, int stride, double alpha_deg, bool vortex, bool nk) {
  const Layout L(coarsen(fine, stride), comm.size());
  FlowConfig cfg;
  cfg.inf = freestream(0.8, alpha_deg * M_PI / 180.0, 1.4);
  cfg.farfield_vortex = vortex;
  Euler E(L, comm, cfg);
  Field w = E.make_field();
  E.fill(w, cfg.inf);
  SteadyParams p;
  p.newton_krylov = nk;
  p.max_steps = 400;
  p.preconditioner = Preconditioner::bilu0;  // the figures in bench/README.md are BILU(0)'s (the default takes the cycle from xfine on)
  Outcome o;
  o.res = solve_steady(E, w, p);
  o.loads = compute_loads(E, w, alpha_deg * M_PI / 180.0, 0.4, 0.0);
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  MpiSession mpi(argc, argv);
  const Comm comm;
  std::string out = "bench/results/steady_np" + std::to_string(comm.size()) + ".json";
  bool quick = false;
  for (int k = 1; k < argc; ++k)
    if (!std::strcmp(argv[k], "--quick")) quick = true;
    else out = argv[k];
  const auto fine = make_cmesh(Airfoil::naca4("naca0012"), MeshParams{});
  nlohmann::json conv = nlohmann::json::array(), levels = nlohmann::json::array();
  if (comm.root()) std::printf("1. M = 0.8, alpha = 0, medium grid, %d ranks\n%-22s %6s %7s %9s %9s %9s %8s\n", comm.size(),
                               "operator", "steps", "orders", "wall_s", "krylov", "per_solve", "converged");
  double t_nk = 0, t_mod = 0;
  for (bool nk : {true, false}) {
    const Outcome o = run(comm, fine, 2, 0.0, false, nk);
    int kmax = 0;
    for (const auto& s : o.res.history) kmax = std::max(kmax, s.linear_iterations);
    const double per = double(o.res.linear_iterations) / std::max(1, o.res.steps);
    (nk ? t_nk : t_mod) = o.res.wall_s;
    if (comm.root())
      std::printf("%-22s %6d %7.2f %9.2f %9lld %9.1f %8s\n", nk ? "exact A (Newton-Krylov)" : "Abar (modified order)",
                  o.res.steps, o.res.drop_orders(), o.res.wall_s, o.res.linear_iterations, per,
                  o.res.converged ? "yes" : "no");
    conv.push_back({{"operator", nk ? "exact" : "modified"}, {"steps", o.res.steps}, {"orders", o.res.drop_orders()},
                    {"wall_s", o.res.wall_s}, {"krylov_total", o.res.linear_iterations},
                    {"krylov_per_solve", per}, {"krylov_max", kmax}, {"converged", o.res.converged},
                    {"CD", o.loads.CD}});
  }
  if (comm.root()) std::printf("   time ratio modified / Newton-Krylov: %.2f\n\n", t_mod / t_nk);
  if (comm.root())
    std::printf("2. M = 0.8, alpha = 1.25 deg\n%-8s %-7s %12s %10s %10s %6s %8s\n", "level", "vortex", "CL", "CD", "CM",
                "steps", "wall_s");
  for (auto [name, stride] : {std::pair{"vcoarse", 8}, std::pair{"coarse", 4}, std::pair{"medium", 2}, std::pair{"fine", 1}}) {
    if (quick && stride == 1) continue;
    for (bool vortex : {false, true}) {
      const Outcome o = run(comm, fine, stride, 1.25, vortex, true);
      if (comm.root())
        std::printf("%-8s %-7s %12.6f %10.6f %10.6f %6d %8.2f\n", name, vortex ? "yes" : "no", o.loads.CL, o.loads.CD,
                    o.loads.CM, o.res.steps, o.res.wall_s);
      levels.push_back({{"level", name}, {"vortex", vortex}, {"CL", o.loads.CL}, {"CD", o.loads.CD}, {"CM", o.loads.CM},
                        {"steps", o.res.steps}, {"wall_s", o.res.wall_s}, {"converged", o.res.converged}});
    }
  }
  if (comm.root()) {
    write_json(out, {{"benchmark", "steady"}, {"ranks", comm.size()}, {"machine", bench::machine()},
                     {"medium_m08_alpha0", conv}, {"time_ratio_modified_over_newton_krylov", t_mod / t_nk},
                     {"m08_alpha125_levels", levels}});
    std::cout << "wrote " << out << "\n";
  }
  return 0;
}
