#include "src/flutter/response.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "blocks/error.hpp"
#include "src/structure/grid_motion.hpp"

namespace hopf {

int steps_per_cycle(const MarchParams& march, double omega) {
  if (!(omega > 0)) throw InputError("march.period_omega and hopf.omega_start are 0: one of them sets the cycle length");
  const int per_cycle = int(std::lround(2 * M_PI / omega / march.dt));
  if (per_cycle < 8) throw InputError("march.dt = " + std::to_string(march.dt) + ": fewer than 8 steps per cycle");
  return per_cycle;
}

Response respond(CoupledModel& m, const MarchParams& mp, double ubar, int per_cycle, int cycles, bool progress,
                 const Field* w0) {
  const bool say = progress && m.comm().root();
  const int steps = per_cycle * cycles;
  // from the equilibrium at this Ubar (deflected at incidence: the static one, solved here) plus the pitch
  // disturbance
  if (!m.symmetric) set_equilibrium_ubar(m, ubar, progress);
  Field wf = w0 && m.symmetric ? *w0 : *m.w0;
  const Eigen::Vector4d ws_eq = m.ws0;
  const Eigen::Vector4d ws0 = ws_eq + Eigen::Vector4d(0.0, 0.0, mp.pitch_deg * M_PI / 180.0, 0.0);
  if (say)
    std::printf("march: Ubar = %.6g, dt = %g, %d steps (%d per cycle), pitch disturbance %g deg\n", ubar, mp.dt, steps,
                per_cycle, mp.pitch_deg);
  const int every = std::max(1, per_cycle / 4);
  const auto t0 = std::chrono::steady_clock::now();
  Response r;
  r.ubar = ubar;
  r.run = time_march(*m.euler, m.problem->structure(), m.grid(), wf, ws0, m.params.flow.alpha_deg * M_PI / 180.0, ubar,
                     steps, mp, m.params.solver,
                     [&](int step, const MarchSample& s) {
                       if (!say || step == 0 || (step % every != 0 && step != steps)) return;
                       const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                       std::printf("  step %5d  t %8.3f  alpha %11.4e  h %11.4e  CL %10.3e  inner %2d (%.1f orders)  %7.1f s\n",
                                   step, s.t, s.alpha, s.h, s.CL, s.inner, s.drop, el);
                       std::fflush(stdout);
                     });
  if (!m.symmetric) m.euler->set_grid(moved_grid(m.grid(), ws_eq, m.params.structure.x_ea, m.params.structure.y_ea));
  if (!r.run.ok) {
    r.settled.state = "diverged";
    return r;
  }
  // growth, frequency and amplitudes of the motion about the equilibrium
  MarchResult about = r.run;
  for (MarchSample& s : about.history) s.alpha -= ws_eq[kAlpha], s.h -= ws_eq[kH];
  r.fit = fit_march(about, mp, mp.dt * per_cycle);
  std::vector<std::vector<double>> ch(2);
  for (const MarchSample& s : about.history) ch[0].push_back(s.alpha), ch[1].push_back(s.h);
  r.settled = settling(ch, mp.dt, r.fit.ok && r.fit.frequency > 0 ? 2 * M_PI / r.fit.frequency : mp.dt * per_cycle);
  if (say)
    std::printf("  response at Ubar = %.6g: growth rate %+.5e, frequency %.6f (%d modes; peaks: %+.5e, %.6f, %d), %s; "
                "%lld inner iterations (%.2f per step), %.1f s\n",
                ubar, r.fit.growth_rate, r.fit.frequency, r.fit.modes, r.fit.growth_rate_peaks, r.fit.frequency_peaks,
                r.fit.peaks, r.fit.ok ? (r.fit.growth_rate < 0 ? "decays" : "grows") : r.fit.reason.c_str(),
                r.run.inner_iterations, double(r.run.inner_iterations) / std::max(1, steps), r.run.wall_s);
  if (say && r.settled.ok)
    std::printf("  last cycle: pitch amplitude %.5g deg, plunge %.5g, %+.3f%% per cycle: %s\n",
                r.settled.pitch_amplitude * 180 / M_PI, r.settled.plunge_amplitude, 100 * r.settled.change_per_cycle,
                r.settled.state.c_str());
  return r;
}

FlutterSearch bracket_flutter(CoupledModel& m, const MarchParams& mp, double lo, double hi, int per_cycle, int cycles,
                              const std::function<void(const Response&, int)>& after_run, bool progress) {
  FlutterSearch s;
  const Field w0 = *m.w0;
  s.bracket = bisect_flutter(lo, hi, mp.bracket_width, [&](double u) {
    s.runs.push_back(respond(m, mp, u, per_cycle, cycles, progress, &w0));
    const Response& r = s.runs.back();
    if (after_run) after_run(r, int(s.runs.size()));
    return r.ok() ? r.fit.growth_rate : NAN;
  });
  if (progress && m.comm().root())
    std::printf("bracket: %s; Ubar_flutter = %.6f in [%.6f, %.6f] after %zu responses\n", s.bracket.reason.c_str(),
                s.bracket.ubar_flutter, s.bracket.lo, s.bracket.hi, s.runs.size());
  return s;
}

std::vector<BoundaryCheck> check_boundary(const ModelParams& base, const MarchParams& march,
                                          const std::vector<BoundaryPoint>& points, double margin,
                                          std::shared_ptr<const Layout> layout, const Comm& comm, bool progress) {
  std::vector<BoundaryCheck> rows;
  for (const BoundaryPoint& b : points) {
    ModelParams p = base;
    p.flow.mach = b.mach;
    MarchParams mp = march;
    mp.period_omega = b.omega;
    const int per_cycle = steps_per_cycle(mp, b.omega);
    if (progress && comm.root()) std::printf("check at M = %g: Hopf Ubar = %.6f, omega = %.6f\n", b.mach, b.ubar, b.omega);
    CoupledModel m = build_model(p, layout, comm, false);
    const Field w0 = *m.w0;
    for (double f : {1 - margin, 1 + margin})
      rows.push_back({b, f * b.ubar, respond(m, mp, f * b.ubar, per_cycle, mp.cycles, progress, &w0)});
  }
  return rows;
}

}  // namespace hopf
