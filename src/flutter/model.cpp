#include "src/flutter/model.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "blocks/error.hpp"
#include "src/discretisation/global_state.hpp"
#include "src/discretisation/loads.hpp"
#include "src/flutter/linear_theory.hpp"
#include "src/structure/grid_motion.hpp"

namespace hopf {

FlowConfig flow_config(const FlowParams& flow, const SteadyParams& scheme) {
  FlowConfig f;
  f.gamma = flow.gamma;
  f.inf = freestream(flow.mach, flow.alpha_deg * M_PI / 180.0, flow.gamma);
  f.muscl.kappa = scheme.muscl_kappa;
  f.muscl.limiter_k = scheme.limiter_k;
  f.muscl.switch_theta = scheme.limiter_switch;
  f.muscl.switch_mach = scheme.limiter_switch_mach;
  f.contact_band = scheme.contact_band;
  f.sonic_band = scheme.sonic_band;
  f.shock.k2 = scheme.shock_dissipation;
  f.shock.theta = scheme.shock_sensor;
  f.shock.mach_on = scheme.shock_sensor_mach;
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
                         const std::vector<double>* initial_state, const EquilibriumStart& eq) {
  CoupledModel m;
  m.params = p;
  m.layout = std::move(layout);
  m.euler = std::make_unique<Euler>(*m.layout, comm, flow_config(p.flow, p.solver));
  m.ws0 = eq.ws;
  m.ws0[kHdot] = m.ws0[kAlphadot] = 0.0;
  if (m.ws0 != Eigen::Vector4d::Zero()) m.euler->set_grid(moved_grid(m.layout->blocks(), m.ws0, p.structure.x_ea, p.structure.y_ea));
  m.w0 = std::make_unique<Field>(m.euler->make_field());
  m.euler->fill(*m.w0, m.euler->config().inf);
  SteadyParams sp = p.solver;
  sp.residual_drop = std::max(sp.residual_drop, 12.0);
  sp.polish = true;
  // a start for a finer grid's point (hopf.start_only): to the double floor, without the binary128 step
  // that makes the state independent of the rank count (the finer grid's point is, whatever its start)
  if (p.hopf.start_only) sp.extended_polish_steps = 0;
  if (progress && comm.root())
    std::printf("steady state: M = %g, %d cells, %d ranks\n", p.flow.mach, m.layout->cells(), comm.size());
  auto monitor = [&](const SteadyStep& st, double r0) {
    if (progress && comm.root()) print_steady_step(st, r0);
  };
  if (initial_state) {
    if (eq.mach > 0 && eq.mach != p.flow.mach) {  // the state is on rank 0 (empty elsewhere)
      std::vector<double> start = *initial_state;
      for (size_t c = 0; c + 4 <= start.size(); c += 4) {
        const Cons<double> w = rebase_mach({start[c], start[c + 1], start[c + 2], start[c + 3]}, eq.mach, p.flow.mach,
                                           p.flow.gamma);
        std::copy(w.begin(), w.end(), start.begin() + c);
      }
      scatter_state(*m.euler, start, *m.w0);
    } else {
      scatter_state(*m.euler, *initial_state, *m.w0);
    }
    m.steady = solve_steady(*m.euler, *m.w0, sp, monitor, freestream_residual(*m.euler));
    if (!m.steady.converged) {
      if (comm.root())
        std::printf("steady state from the previous point failed (%s); again from the free stream\n", m.steady.reason.c_str());
      m.euler->fill(*m.w0, m.euler->config().inf);
    }
  }
  if (!initial_state || !m.steady.converged) m.steady = solve_steady(*m.euler, *m.w0, sp, monitor);
  if (!m.steady.converged)
    throw SolveError("steady state at M = " + std::to_string(p.flow.mach) + " did not converge: " + m.steady.reason);
  const double alpha_inf = p.flow.alpha_deg * M_PI / 180.0;
  const auto tp = std::chrono::steady_clock::now();
  rebuild_problem(m);
  m.problem_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();
  m.symmetric = p.hopf.system == HopfSystem::automatic && p.flow.alpha_deg == 0.0 && m.ws0 == Eigen::Vector4d::Zero();
  if (m.symmetric) {
    const Loads L = compute_loads(*m.euler, *m.w0, alpha_inf, p.structure.x_ea, p.structure.y_ea);
    m.symmetric = std::abs(L.CL) <= kSymmetricLoad && std::abs(L.CM) <= kSymmetricLoad;
    if (!m.symmetric && progress && comm.root())
      std::printf("the section carries C_l = %.3e, C_m = %.3e at rest: the equilibrium moves with Ubar (general Hopf system)\n",
                  L.CL, L.CM);
  }
  if (!m.symmetric) m.statics = solve_static(m, eq.ubar > 0 ? eq.ubar : equilibrium_start_ubar(p), progress);
  return m;
}

CoupledModel static_model(const ModelParams& p, std::shared_ptr<const Layout> layout, const Comm& comm, double ubar,
                          bool progress) {
  EquilibriumStart eq;
  eq.ubar = ubar;
  CoupledModel m = build_model(p, std::move(layout), comm, progress, nullptr, eq);
  if (m.symmetric) m.statics = solve_static(m, ubar, progress);
  return m;
}

double equilibrium_start_ubar(const ModelParams& p) {
  if (p.hopf.ubar_start > 0) return p.hopf.ubar_start;
  const LinearEstimate e = linear_flutter_estimate(StructureModel(p.structure), p.flow.mach);
  if (!e.found) throw SolveError("no Ubar for the static equilibrium: linear theory finds no flutter point; give hopf.ubar_start");
  return e.ubar;
}

void require_symmetric(const CoupledModel& m, const std::string& what) {
  if (!m.symmetric)
    throw InputError(what + " at flow.alpha_deg = " + std::to_string(m.params.flow.alpha_deg) +
                " (a deflected equilibrium) is not available yet (static, point, sweep, march, spectrum and vg are)");
}

void rebuild_problem(CoupledModel& m) {
  const ModelParams& p = m.params;
  m.problem = std::make_unique<AeroelasticProblem>(*m.euler, StructureModel(p.structure), *m.w0, p.flow.alpha_deg * M_PI / 180.0,
                                                   p.hopf.products, m.ws0);
}

double equilibrium_margin(CoupledModel& m, double ubar) {
  StaticResult s;
  aerodynamic_stiffness(m, ubar, s);
  return m.static_margin = s.margin;
}

void set_equilibrium_ubar(CoupledModel& m, double ubar, bool progress, bool stiffness) {
  if (m.symmetric || ubar == m.equilibrium_ubar) return;
  m.statics = solve_static(m, ubar, progress, stiffness);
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
