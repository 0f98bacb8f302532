#include "src/flutter/trace.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "blocks/error.hpp"
#include "src/flutter/equilibrium.hpp"
#include "src/flutter/point.hpp"

namespace hopf {
namespace {

// The static margin of a traced point's equilibrium (as the sweep's at incidence): one fluid solve about it,
// at its Mach number; eq is set there for it, where it is not already, and back after. Collective.
double traced_margin(CoupledModel& m, MovingEquilibrium& eq, const CurvePoint& c) {
  const double nu = eq.nu();
  const VectorXd w = eq.equilibrium();
  const bool here = !m.comm().any(nu != c.state.nu || w.size() != c.w0.size() || w != c.w0);
  if (!here) eq.set_nu(c.state.nu), eq.set_equilibrium(c.w0);
  const double margin = equilibrium_margin(m, c.state.mu);
  if (!here) eq.set_nu(nu), eq.set_equilibrium(w);
  return margin;
}

// A traced point in the sweep's record (global layouts on rank 0), with its equilibrium's static margin.
SweepPoint record(CoupledModel& m, const CurvePoint& c, double wall_s, double margin) {
  SweepPoint s;
  s.static_margin = margin;  // <= 0: flagged in the reason below, as the sweep does
  s.mach = c.state.nu, s.ubar = c.state.mu, s.omega = c.state.omega;
  s.converged = c.newton.converged, s.reason = c.newton.reason, s.newton_iterations = c.newton.iterations;
  for (const HopfStep& h : c.newton.history) s.residual_history.push_back(h.residual);
  s.hopf_wall_s = c.newton.wall_s, s.wall_s = wall_s;
  s.P1 = m.gather(c.state.P1), s.P2 = m.gather(c.state.P2);
  const std::vector<double> w = m.gather(c.w0);  // fluid, then the structure (rank 0; empty elsewhere)
  if (!w.empty()) {
    s.state.assign(w.begin(), w.end() - 4);
    s.equilibrium.assign(w.end() - 4, w.end());
  }
  s.arclength = c.arclength, s.trace_next_step = c.next_step, s.trace_station = c.station;
  if (s.converged && margin <= 0) s.reason += " (the equilibrium is statically unstable: past static divergence)";
  return s;
}

// A checkpoint's point as a start of the continuation, on m's ranks.
CurvePoint start_of(CoupledModel& m, const SweepPoint& p) {
  CurvePoint c;
  c.state.nu = p.mach, c.state.mu = p.ubar, c.state.omega = p.omega;
  c.state.P1 = m.scatter(p.P1), c.state.P2 = m.scatter(p.P2);
  std::vector<double> w = p.state;
  w.insert(w.end(), p.equilibrium.begin(), p.equilibrium.end());
  if (!m.comm().root()) w.clear();
  c.w0 = m.scatter(w);
  c.newton.converged = p.converged, c.newton.iterations = p.newton_iterations, c.newton.reason = p.reason;
  c.arclength = p.arclength, c.next_step = p.trace_next_step, c.station = p.trace_station;
  return c;
}

}  // namespace

FlutterTrace run_trace(const ModelParams& base, const TraceParams& tp, double mach_from, double mach_to,
                       std::shared_ptr<const Layout> layout, const Comm& comm, FlutterTrace out,
                       const TraceCallback& on_change, bool progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool say = progress && comm.root();
  if (base.flow.farfield_vortex)
    throw InputError("flow.farfield_vortex = true: hopf trace follows the free stream in Mach without the far-field vortex");
  ModelParams p = base;
  p.hopf.system = HopfSystem::general;  // the equilibrium moves with Mach at any incidence
  std::vector<CurvePoint> start;
  CoupledModel m;
  double last_time = 0;
  auto elapsed = [&] { return seconds_since(t0); };
  if (out.points.empty()) {
    p.flow.mach = mach_from;
    if (say) std::printf("hopf trace: the first point at M = %.6g\n", mach_from);
    m = build_model(p, layout, comm, progress);
    HopfPoint hp = solve_point(m, progress);
    if (!hp.converged())
      throw SolveError("hopf trace: the first point at M = " + std::to_string(mach_from) + " did not converge: " + hp.newton.reason);
    CurvePoint c;
    c.state = hp.state, c.state.nu = mach_from, c.newton = hp.newton;
    MovingEquilibrium here(m);
    c.w0 = here.equilibrium();
    start = {c};
    const double margin = traced_margin(m, here, c);
    out.points.push_back(record(m, c, last_time = elapsed(), margin));
    if (on_change) on_change(out);
  } else {  // a restart: on from the last (up to) three points
    const SweepPoint& last = out.points.back();
    for (const SweepPoint& q : out.points)
      if (!q.converged || q.P1.empty() || !std::isfinite(q.arclength))
        throw InputError("hopf trace --restart: the checkpoint holds a point that is not a converged traced point (M = " +
                    std::to_string(q.mach) + ")");
    p.flow.mach = last.mach;
    EquilibriumStart es;
    es.ubar = last.ubar;
    if (last.equilibrium.size() == 4) es.ws = Eigen::Map<const Eigen::Vector4d>(last.equilibrium.data());
    m = build_model(p, layout, comm, false, &last.state, es);
    for (size_t k = out.points.size() >= 3 ? out.points.size() - 3 : 0; k < out.points.size(); ++k)
      start.push_back(start_of(m, out.points[k]));
    if (say) std::printf("hopf trace: restart after point %zu (M = %.8g, Ubar = %.8g, arclength %.6g)\n", out.points.size(),
                         last.mach, last.ubar, last.arclength);
  }
  MovingEquilibrium eq(m);
  eq.set_nu(start.back().state.nu);
  eq.set_equilibrium(start.back().w0);
  size_t emitted = start.size();
  const size_t points_before = out.points.size() - start.size(), folds_before = out.folds.size();  // a restart's
  TraceEvents ev;
  ev.say = [&](const std::string& s) {
    if (say) std::printf("%s\n", s.c_str()), std::fflush(stdout);
  };
  ev.on_point = [&](const std::vector<CurvePoint>& pts) {
    for (; emitted < pts.size(); ++emitted) {
      const double margin = traced_margin(m, eq, pts[emitted]);
      const double now = elapsed();
      out.points.push_back(record(m, pts[emitted], now - last_time, margin));
      last_time = now;
      const SweepPoint& s = out.points.back();
      const ModeMix mix = mode_mix(s);
      if (say)
        std::printf("trace %4zu: M = %.8f  Ubar = %.8f  omega = %.8f  (omega/omega_alpha %.5f, |h|/|alpha| %.4f)  newton %2d  "
                    "s = %.5f  next step %.4g  %.1f s\n", out.points.size(), s.mach, s.ubar, s.omega, s.omega * s.ubar / 2,
                    mix.plunge_pitch_ratio, s.newton_iterations, s.arclength, s.trace_next_step, s.wall_s);
      std::fflush(stdout);
    }
    out.wall_s = elapsed();
    if (on_change) on_change(out);
  };
  ev.on_fold = [&](const CurveFold& f) {
    out.folds.push_back(f);
    out.wall_s = elapsed();
    if (on_change) on_change(out);
  };
  ev.on_drop = [&](size_t points, size_t folds) {
    out.points.resize(points_before + points);
    out.folds.resize(folds_before + folds);
    emitted = points;
    if (on_change) on_change(out);
  };
  TraceHistory earlier;  // a restart's: its folds, and its curve before the start points
  earlier.folds = out.folds;
  for (size_t k = 0; k + start.size() < out.points.size(); ++k) earlier.curve.push_back({out.points[k].mach, out.points[k].ubar, out.points[k].omega});
  const TraceResult r = trace_hopf_curve(eq, start, mach_to, p.hopf, tp, ev, out.points.front().mach, earlier);
  out.reached_end = r.reached_end;
  out.reason = r.reason;
  out.wall_s = elapsed();
  return out;
}

}  // namespace hopf
