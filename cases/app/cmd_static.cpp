// hopf static: the static aeroelastic equilibrium at one Ubar (the section deflected by its mean loads),
// its loads, deflections and aerodynamic stiffness.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "blocks/error.hpp"
#include "cases/app/commands.hpp"
#include "io/grid_setup.hpp"
#include "io/output.hpp"
#include "io/results.hpp"
#include "io/solution.hpp"
#include "src/discretisation/global_state.hpp"
#include "src/flutter/flutter.hpp"
#include "src/structure/grid_motion.hpp"

namespace hopf {

int run_static(const Options& o, const Comm& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o);
  if (!o.ubar) throw InputError("--ubar is required");
  if (comm.root()) std::cout << c.echo() << std::flush;
  const std::vector<Block> grid = case_grid(c);
  std::shared_ptr<const Layout> layout = make_layout(grid, comm, c.partition);
  prepare_output(o, comm);
  CoupledModel m = static_model(model_params(c), layout, comm, *o.ubar, true);
  const StaticResult& s = m.statics;
  const std::vector<double> state = m.gather_w0();
  const double wall_s = seconds_since(t0);
  const nlohmann::json figures = run_figures(comm, wall_s);
  if (!comm.root()) return 0;
  const std::filesystem::path dir(o.out);
  write_file_atomic((dir / "static.csv").string(), [&](std::ostream& f) {
    f.precision(15);
    f << "iteration,h,alpha_deg,structure_residual,cl,cm,update,steady_steps,linear_iterations,wall_s\n";
    for (const StaticStep& h : s.history)
      f << h.iteration << "," << h.h << "," << h.alpha * 180 / M_PI << "," << h.structure_residual << "," << h.cl << "," << h.cm
        << "," << h.update << "," << h.steady_steps << "," << h.linear_iterations << "," << h.wall_s << "\n";
  });
  // the flow on the deflected grid (ParaView)
  std::vector<Block> moved = grid;
  const GridState g = moved_grid(grid, s.ws, c.structure.x_ea, c.structure.y_ea);
  for (size_t b = 0; b < moved.size(); ++b) moved[b].x = g.points[b].x, moved[b].y = g.points[b].y;
  write_solution(o.out, "solution", moved, state, c.flow.gamma, m.euler->config().inf[3]);
  nlohmann::json hist = nlohmann::json::array();
  for (const StaticStep& h : s.history)
    hist.push_back({{"iteration", h.iteration}, {"h", h.h}, {"alpha_deg", h.alpha * 180 / M_PI},
                    {"structure_residual", h.structure_residual}, {"update", h.update}, {"steady_steps", h.steady_steps}});
  write_json((dir / "summary.json").string(),
             {{"command", "static"}, {"case", c.path}, {"mach", c.flow.mach}, {"alpha_inf_deg", c.flow.alpha_deg},
              {"level", c.level}, {"cells", m.cells()}, {"ranks", comm.size()}, {"ubar", s.ubar},
              {"converged", s.converged}, {"symmetric", m.symmetric}, {"iterations", int(s.history.size())},
              {"h", s.ws[kH]}, {"alpha", s.ws[kAlpha]}, {"alpha_deg", s.ws[kAlpha] * 180 / M_PI},
              {"incidence_deg", c.flow.alpha_deg + s.ws[kAlpha] * 180 / M_PI}, {"CL", s.cl}, {"CD", s.cd}, {"CM", s.cm},
              {"structure_residual", s.structure_residual}, {"dcl_dalpha", s.dcl_dalpha}, {"dcm_dalpha", s.dcm_dalpha},
              {"divergence_ubar", std::isfinite(s.divergence_ubar) ? nlohmann::json(s.divergence_ubar) : nlohmann::json(nullptr)},
              {"static_margin", s.margin},
              {"history", hist}, {"wall_s", wall_s}, {"machine", figures}});
  std::printf("hopf static: Ubar = %.8g: h = %.10e, alpha = %.10f deg (incidence %.10f deg), C_l = %.10f, C_m = %.10f, "
              "|R_s| = %.2e; %.1f s\n  wrote %s/summary.json, static.csv, solution.h5, solution.xdmf\n",
              s.ubar, s.ws[kH], s.ws[kAlpha] * 180 / M_PI, c.flow.alpha_deg + s.ws[kAlpha] * 180 / M_PI, s.cl, s.cm,
              s.structure_residual, wall_s, o.out.c_str());
  return 0;
}

}  // namespace hopf
