// hopf steady: the steady Euler flow at one Mach number and incidence, its loads and surface C_p.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "blocks/layout.hpp"
#include "blocks/error.hpp"
#include "cases/app/commands.hpp"
#include "src/flutter/model.hpp"
#include "io/grid_setup.hpp"
#include "io/output.hpp"
#include "io/solution.hpp"
#include "src/discretisation/loads.hpp"
#include "src/solvers/steady.hpp"

namespace hopf {

int run_steady(const Options& o, const Comm& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o);
  if (comm.root()) std::cout << c.echo() << std::flush;
  prepare_output(o, comm);
  const std::vector<Block> grid = case_grid(c);
  const Layout layout(grid, comm.size(), c.partition);
  Euler E(layout, comm, flow_config(c.flow, c.solver));
  Field w = E.make_field();
  E.fill(w, E.config().inf);
  if (comm.root())
    std::printf("hopf steady: M = %g, alpha = %g deg, level %s (%d cells) on %d ranks\n", c.flow.mach,
                c.flow.alpha_deg, c.level.c_str(), layout.cells(), comm.size());
  const SteadyResult res = solve_steady(E, w, c.solver, [&](const SteadyStep& s, double r0) {
    if (comm.root()) print_steady_step(s, r0);
  });
  const Loads L = compute_loads(E, w, c.flow.alpha_deg * M_PI / 180.0, c.structure.x_ea, c.structure.y_ea);
  const std::vector<WallPoint> cp = wall_cp(E, w);
  const std::vector<double> state = gather_state(E, w);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const nlohmann::json figures = run_figures(comm, wall_s);
  if (comm.root()) {
    namespace fs = std::filesystem;
    const fs::path dir(o.out);
    write_file_atomic((dir / "convergence.csv").string(), [&](std::ostream& f) {
      f << "step,cfl,residual,residual_drop_orders,linear_iterations,linear_residual,wall_s\n";
      f.precision(10);
      for (const SteadyStep& s : res.history)
        f << s.step << "," << s.cfl << "," << s.residual << "," << std::log10(res.residual_initial / s.residual) << ","
          << s.linear_iterations << "," << s.linear_residual << "," << s.wall_s << "\n";
    });
    write_file_atomic((dir / "cp.csv").string(), [&](std::ostream& f) {
      f << "x,y,cp\n";
      f.precision(12);
      for (const WallPoint& p : cp) f << p.x << "," << p.y << "," << p.cp << "\n";
    });
    Series up{"upper surface", {}, {}, "linespoints"}, lo{"lower surface", {}, {}, "linespoints"};
    for (const WallPoint& p : cp) {
      Series& s = p.y >= 0 ? up : lo;
      s.x.push_back(p.x), s.y.push_back(p.cp);
    }
    char title[160];
    std::snprintf(title, sizeof title, "%s, M = %g, alpha = %g deg, %s grid: CL = %.4f, CD = %.4f", section_name(c).c_str(), c.flow.mach,
                  c.flow.alpha_deg, c.level.c_str(), L.CL, L.CD);
    PlotSpec ps{title, "x/c", "C_p", {up, lo}};
    ps.reverse_y = true;
    plot_png((dir / "cp.png").string(), ps);
    write_solution(o.out, "solution", grid, state, c.flow.gamma, E.config().inf[3]);
    nlohmann::json j = {{"command", "steady"},
                        {"case", c.path},
                        {"mach", c.flow.mach},
                        {"alpha", c.flow.alpha_deg},
                        {"level", c.level},
                        {"cells", layout.cells()},
                        {"ranks", comm.size()},
                        {"CL", L.CL},
                        {"CD", L.CD},
                        {"CM", L.CM},
                        {"converged", res.converged},
                        {"reason", res.reason},
                        {"residual_initial", res.residual_initial},
                        {"residual_final", res.residual_final},
                        {"residual_drop_orders", res.drop_orders()},
                        {"nonlinear_iterations", res.steps},
                        {"linear_iterations", res.linear_iterations},
                        {"rejected_updates", res.retries},
                        {"farfield_vortex", c.flow.farfield_vortex},
                        {"wall_s", wall_s},
                        {"machine", figures}};
    write_json((dir / "summary.json").string(), j);
    std::printf("hopf steady: %s after %d steps (residual down %.2f orders, %lld Krylov iterations), "
                "CL = %.10f, CD = %.6f, CM = %.6f, %.1f s\n  wrote %s/summary.json, convergence.csv, cp.csv, cp.png, "
                "solution.h5, solution.xdmf\n",
                res.reason.c_str(), res.steps, res.drop_orders(), res.linear_iterations, L.CL, L.CD, L.CM, wall_s,
                o.out.c_str());
    if (!res.converged) std::fprintf(stderr, "hopf steady: the steady state did not converge: %s\n", res.reason.c_str());
  }
  return res.converged ? 0 : 1;
}

}  // namespace hopf
