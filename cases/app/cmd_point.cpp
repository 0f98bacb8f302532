// hopf point: the steady state, then the Hopf (flutter) point at one Mach number.
// hopf spectrum: eigenvalues of the coupled Jacobian nearest the imaginary axis at a given Ubar.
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
#include "src/flutter/flutter.hpp"

namespace hopf {

int run_point(const Options& o, const Comm& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o);
  if (comm.root()) std::cout << c.echo() << std::flush;
  // the grids before the output folder is touched (hopf.sequenced, point_grids: the coarser ones too)
  std::vector<std::shared_ptr<const Layout>> levels;
  for (const std::vector<Block>& g : point_grids(c)) levels.push_back(make_layout(g, comm, c.partition));
  const bool sequencing = levels.size() > 1;
  prepare_output(o, comm);
  SequencedPoint seq;  // grid sequencing: the points on the coarser grids first
  if (sequencing)
    seq = solve_point_sequenced(model_params(c), levels, comm, true);
  else
    seq.model = build_model(model_params(c), levels.back(), comm, true);
  CoupledModel& m = seq.model;
  const HopfPoint pt = sequencing ? seq.point : solve_point(m);
  const HopfState& st = pt.state;
  const HopfResult& r = pt.newton;
  Criticality cr;
  const bool lyapunov = o.lyapunov && r.converged;
  if (lyapunov) cr = criticality(m, st.mu, st.omega);
  const double wall_s = seconds_since(t0);
  const nlohmann::json figures = run_figures(comm, wall_s);
  const std::vector<double> g1 = m.gather(st.P1), g2 = m.gather(st.P2);  // the mode, global order
  if (!comm.root()) return r.converged ? 0 : 1;
  const std::filesystem::path dir(o.out);
  write_file_atomic((dir / "newton.csv").string(), [&](std::ostream& f) {
    f.precision(15);
    f << "iteration,residual,ubar,omega,linear_iterations,linear_residual,wall_s\n";
    for (const HopfStep& h : r.history)
      f << h.iteration << "," << h.residual << "," << h.mu << "," << h.omega << "," << h.linear_iterations << ","
        << h.linear_residual << "," << h.wall_s << "\n";
  });
  const size_t nf = size_t(4) * m.cells();
  write_cell_fields(o.out, "mode", m.grid(), {{"real", {g1.begin(), g1.begin() + nf}}, {"imag", {g2.begin(), g2.begin() + nf}}});
  nlohmann::json ps = nlohmann::json::array();
  for (size_t k = 0; k < 4; ++k) ps.push_back({g1[nf + k], g2[nf + k]});
  nlohmann::json l1_keys = criticality_json(cr.lyapunov.l1, cr.lyapunov.step_sensitivity, cr.lyapunov.dlambda_dubar.real(),
                                            cr.pitch_amplitude_coefficient, cr.plunge_amplitude_coefficient, cr.wall_s);
  l1_keys.update({{"dimag_dubar", cr.lyapunov.dlambda_dubar.imag()}, {"lyapunov_step", c.hopf.lyapunov_step},
                  {"lyapunov_l1_triple_step", cr.lyapunov.l1_check}});
  nlohmann::json summary =
             {{"command", "point"}, {"case", c.path}, {"mach", c.flow.mach}, {"level", c.level}, {"cells", m.cells()},
              {"ranks", comm.size()}, {"ubar", st.mu}, {"omega", st.omega},
              {"omega_over_omega_alpha", pt.omega_over_omega_alpha()},
              {"flutter_speed_index", st.mu / std::sqrt(c.structure.mu_s)}, {"converged", r.converged},
              {"reason", r.reason}, {"newton_iterations", r.iterations}, {"residual_initial", r.residual_initial},
              {"residual_final", r.residual_final}, {"residual_drop_orders", std::log10(r.residual_initial / r.residual_final)},
              {"linear_iterations_total", r.linear_iterations}, {"lhs", name(c.hopf.lhs)}, {"products", name(c.hopf.products)},
              {"power_eigenvalue", {pt.power.re, pt.power.im}}, {"structural_mode", ps},
              {"steady_wall_s", m.steady.wall_s}, {"hopf_wall_s", r.wall_s}, {"power_wall_s", pt.power_wall_s},
              {"problem_wall_s", m.problem_wall_s}, {"hopf_total_wall_s", m.problem_wall_s + pt.power_wall_s + r.wall_s + seq.coarse_wall_s},
              {"hopf_attempts", r.attempts}, {"wall_s", wall_s}, {"machine", figures}};
  if (lyapunov) summary.update(l1_keys);  // --lyapunov
  summary["alpha_inf_deg"] = c.flow.alpha_deg;
  summary["system"] = m.symmetric ? "symmetric" : "general";
  if (!m.symmetric)  // the deflected equilibrium at the Hopf point
    summary.update({{"equilibrium_h", m.ws0[kH]}, {"equilibrium_alpha_deg", m.ws0[kAlpha] * 180 / M_PI},
                    {"equilibrium_incidence_deg", c.flow.alpha_deg + m.ws0[kAlpha] * 180 / M_PI},
                    {"equilibrium_wall_s", pt.equilibrium_wall_s},
                    {"equilibrium_static_margin", std::isfinite(m.static_margin) ? nlohmann::json(m.static_margin) : nlohmann::json(nullptr)}});
  summary["sequenced"] = seq.sequenced;  // started from the coarser grids' point
  if (sequencing)  // the coarser grids' models and points are in hopf_total_wall_s
    summary.update({{"sequence_ubar", seq.ubar}, {"coarse_wall_s", seq.coarse_wall_s}, {"sequence_warning", seq.jump}});
  write_json((dir / "summary.json").string(), summary);
  std::printf("hopf point: %s after %d Newton steps (|R_A| %.3e -> %.3e), Ubar = %.8f, omega = %.8f "
              "(omega/omega_alpha = %.5f); steady %.1f s, Hopf %.1f s\n  wrote %s/summary.json, newton.csv, mode.h5, mode.xdmf\n",
              r.reason.c_str(), r.iterations, r.residual_initial, r.residual_final, st.mu, st.omega,
              pt.omega_over_omega_alpha(), m.steady.wall_s, r.wall_s, o.out.c_str());
  if (lyapunov)
    std::printf("  first Lyapunov coefficient l1 = %.6e (%.6e at 3 x the step: %.2g%%): %s; d Re(lambda) / d Ubar = %.6e; "
                "limit cycle: pitch amplitude %.4g deg x sqrt(|Ubar - Ubar*|) (%.1f s)\n",
                cr.lyapunov.l1, cr.lyapunov.l1_check, 100 * cr.lyapunov.step_sensitivity, cr.lyapunov.criticality.c_str(),
                cr.lyapunov.dlambda_dubar.real(),
                cr.pitch_amplitude_coefficient * 180 / M_PI, cr.wall_s);
  if (!r.converged) std::fprintf(stderr, "hopf point: the Hopf point did not converge: %s\n", r.reason.c_str());
  return r.converged ? 0 : 1;
}

int run_spectrum(const Options& o, const Comm& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o);
  if (!o.ubar) throw InputError("--ubar is required");
  const int count = o.count.value_or(10);
  if (comm.root()) std::cout << c.echo() << std::flush;
  prepare_output(o, comm);
  EquilibriumStart eq;  // at mean incidence: the static equilibrium at this Ubar
  eq.ubar = *o.ubar;
  CoupledModel m = build_model(model_params(c), make_layout(case_grid(c), comm, c.partition), comm, false, nullptr, eq);
  const double shift = o.shift ? *o.shift : (c.hopf.omega_start > 0 ? c.hopf.omega_start : 0.5);
  const Spectrum s = spectrum(m, *o.ubar, count, shift);
  if (!comm.root()) return 0;
  nlohmann::json list = nlohmann::json::array();
  for (auto [re, im] : s.eigenvalues) {
    list.push_back({re, im});
    std::printf("  %+.10e %+.10e i\n", re, im);
  }
  write_json((std::filesystem::path(o.out) / "summary.json").string(),
             {{"command", "spectrum"}, {"case", c.path}, {"mach", c.flow.mach}, {"level", c.level}, {"ubar", *o.ubar},
              {"unknowns", s.unknowns}, {"eigenvalues", list}, {"method", s.method},
              {"note", "one of each conjugate pair (imaginary part >= 0), largest real part first"},
              {"wall_s", seconds_since(t0)}});
  return 0;
}

}  // namespace hopf
