#include "src/flutter/model.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "blocks/error.hpp"
#include "src/discretisation/global_state.hpp"

namespace hopf {

FlowConfig flow_config(const FlowParams& flow, const SteadyParams& scheme) {
  FlowConfig f;
  f.gamma = flow.gamma;
  f.inf = freestream(flow.mach, flow.alpha_deg * M_PI / 180.0, flow.gamma);
  f.muscl.kappa = scheme.muscl_kappa;
  f.muscl.limiter_k = scheme.limiter_k;
  f.contact_band = scheme.contact_band;
  f.farfield_vortex = flow.farfield_vortex;
  return f;
}

void print_steady_step(const SteadyStep& s, double r0) {
  std::printf("  step %4d  CFL %9.3g  |R| %10.4e  drop %6.2f  krylov %4d (%.1e)  %7.2f s\n", s.step, s.cfl, s.residual,
              std::log10(r0 / s.residual), s.linear_iterations, s.linear_residual, s.wall_s);
  if (s.retries > 0)
    std::printf("             (%d update%s rejected first, the CFL cut 4x each: %s)\n", s.retries, s.retries > 1 ? "s" : "",
                s.retry_reason.c_str());
  std::fflush(stdout);
}

std::shared_ptr<const Layout> make_layout(const std::vector<Block>& grid, const Comm& comm, const PartitionParams& partition) {
  return std::make_shared<const Layout>(grid, comm.size(), partition);
}

CoupledModel build_model(const ModelParams& p, std::shared_ptr<const Layout> layout, const Comm& comm, bool progress,
                         const std::vector<double>* initial_state) {
  if (p.flow.alpha_deg != 0.0)
    throw Error("flow.alpha_deg = " + std::to_string(p.flow.alpha_deg) +
                ": the Hopf solve is for the symmetric problem (alpha = 0; paper section III)");
  CoupledModel m;
  m.params = p;
  m.layout = std::move(layout);
  m.euler = std::make_unique<Euler>(*m.layout, comm, flow_config(p.flow, p.solver));
  m.w0 = std::make_unique<Field>(m.euler->make_field());
  m.euler->fill(*m.w0, m.euler->config().inf);
  SteadyParams sp = p.solver;
  sp.residual_drop = std::max(sp.residual_drop, 12.0);
  sp.polish = true;
  if (progress && comm.root())
    std::printf("steady state: M = %g, %d cells, %d ranks\n", p.flow.mach, m.layout->cells(), comm.size());
  auto monitor = [&](const SteadyStep& st, double r0) {
    if (progress && comm.root()) print_steady_step(st, r0);
  };
  if (initial_state) {
    scatter_state(*m.euler, *initial_state, *m.w0);
    m.steady = solve_steady(*m.euler, *m.w0, sp, monitor, freestream_residual(*m.euler));
    if (!m.steady.converged) {
      if (comm.root())
        std::printf("steady state from the previous point failed (%s); again from the free stream\n", m.steady.reason.c_str());
      m.euler->fill(*m.w0, m.euler->config().inf);
    }
  }
  if (!initial_state || !m.steady.converged) m.steady = solve_steady(*m.euler, *m.w0, sp, monitor);
  if (!m.steady.converged)
    throw Error("steady state at M = " + std::to_string(p.flow.mach) + " did not converge: " + m.steady.reason);
  const auto tp = std::chrono::steady_clock::now();
  m.problem = std::make_unique<AeroelasticProblem>(*m.euler, StructureModel(p.structure), *m.w0, 0.0, p.hopf.products);
  m.problem_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();
  return m;
}

std::vector<double> CoupledModel::gather(const VectorXd& v) const {
  Field f = euler->make_field();
  euler->scatter(v.data(), f);
  std::vector<double> g = gather_state(*euler, f);
  if (comm().root())
    for (int k = 0; k < 4; ++k) g.push_back(v[problem->fluid_size() + k]);
  return g;
}

VectorXd CoupledModel::scatter(std::vector<double> g) const {
  const int nc = layout->cells();
  g.resize(size_t(4) * nc + 4);
  comm().broadcast(g);
  VectorXd v(problem->a_size());
  for (int c = 0; c < euler->local_cells(); ++c)
    for (int k = 0; k < 4; ++k) v[4 * c + k] = g[size_t(4) * euler->cell_global()[c] + k];
  if (comm().root())
    for (int k = 0; k < 4; ++k) v[problem->fluid_size() + k] = g[size_t(4) * nc + k];
  return v;
}

std::vector<double> CoupledModel::gather_w0() const { return gather_state(*euler, *w0); }

}  // namespace hopf
