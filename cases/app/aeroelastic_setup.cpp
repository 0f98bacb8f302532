#include "cases/app/aeroelastic_setup.hpp"

#include <chrono>

#include <cstdio>

#include "blocks/error.hpp"
#include "io/grid_setup.hpp"
#include "io/solution.hpp"

namespace hopf {

AeroSetup setup_aeroelastic(const Case& c, const Comm& comm, bool progress, const std::vector<double>* initial_state,
                            std::shared_ptr<Layout> layout) {
  AeroSetup s;
  s.c = c;
  if (c.flow.alpha_deg != 0.0)
    throw Error("flow.alpha_deg = " + std::to_string(c.flow.alpha_deg) +
                ": the Hopf solve is for the symmetric problem (alpha = 0; paper section III)");
  if (layout) {
    s.layout = layout;
    s.grid = layout->blocks();
  } else {
    s.grid = case_grid(c);
    s.layout = std::make_shared<Layout>(s.grid, comm.size(), c.partition);
  }
  s.euler = std::make_unique<Euler>(*s.layout, comm, flow_config(c));
  s.w0 = std::make_unique<Field>(s.euler->make_field());
  s.euler->fill(*s.w0, s.euler->config().inf);
  SteadyParams sp = c.solver;
  sp.residual_drop = std::max(sp.residual_drop, 12.0);
  sp.polish = true;
  if (progress && comm.root())
    std::printf("steady state: M = %g, level %s (%d cells), %d ranks\n", c.flow.mach, c.level.c_str(), s.layout->cells(),
                comm.size());
  auto monitor = [&](const SteadyStep& st, double r0) {
    if (progress && comm.root()) print_steady_step(st, r0);
  };
  if (initial_state) {
    scatter_state(*s.euler, *initial_state, *s.w0);
    s.steady = solve_steady(*s.euler, *s.w0, sp, monitor, freestream_residual(*s.euler));
    if (!s.steady.converged) {
      if (comm.root()) std::printf("steady state from the previous point failed (%s); again from the free stream\n", s.steady.reason.c_str());
      s.euler->fill(*s.w0, s.euler->config().inf);
    }
  }
  if (!initial_state || !s.steady.converged) s.steady = solve_steady(*s.euler, *s.w0, sp, monitor);
  if (!s.steady.converged)
    throw Error("steady state at M = " + std::to_string(c.flow.mach) + " did not converge: " + s.steady.reason);
  const auto tp = std::chrono::steady_clock::now();
  s.problem = std::make_unique<AeroelasticProblem>(*s.euler, StructureModel(c.structure), *s.w0, 0.0, c.hopf.products);
  s.problem_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();
  return s;
}

std::vector<double> gather_a(AeroSetup& s, const VectorXd& v) {
  Field f = s.euler->make_field();
  s.euler->scatter(v.data(), f);
  std::vector<double> g = gather_state(*s.euler, f);
  if (s.euler->comm().root())
    for (int k = 0; k < 4; ++k) g.push_back(v[s.problem->fluid_size() + k]);
  return g;
}

VectorXd scatter_a(AeroSetup& s, std::vector<double> g) {
  const Comm& comm = s.euler->comm();
  const int nc = s.layout->cells();
  g.resize(size_t(4) * nc + 4);
  comm.broadcast(g);
  VectorXd v(s.problem->a_size());
  for (int c = 0; c < s.euler->local_cells(); ++c)
    for (int k = 0; k < 4; ++k) v[4 * c + k] = g[size_t(4) * s.euler->cell_global()[c] + k];
  if (comm.root())
    for (int k = 0; k < 4; ++k) v[s.problem->fluid_size() + k] = g[size_t(4) * nc + k];
  return v;
}

Eigen::MatrixXd dense_coupled_jacobian(AeroSetup& s, double ubar) { return s.problem->dense_A(ubar); }

}  // namespace hopf
