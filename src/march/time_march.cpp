#include "src/march/time_march.hpp"

#include <chrono>
#include <cmath>

#include "src/discretisation/loads.hpp"
#include "src/linalg/step_control.hpp"
#include "src/solvers/implicit.hpp"
#include "src/solvers/steady.hpp"
#include "src/structure/grid_motion.hpp"

namespace hopf {

namespace {

double norm(const Euler& E, const Eigen::VectorXd& v) { return std::sqrt(E.comm().sum(v.squaredNorm())); }

}  // namespace

MarchResult time_march(Euler& E, const StructureModel& S, const std::vector<Block>& reference, Field& wf,
                       Eigen::Vector4d ws0, double alpha_inf, double ubar, int steps, const MarchParams& p,
                       const SteadyParams& sp, const MarchMonitor& monitor) {
  const auto t0 = std::chrono::steady_clock::now();
  const Comm& comm = E.comm();
  const StructureParams& st = S.params();
  const int n = 4 * E.local_cells();
  SteadyParams lin = sp;
  lin.linear_tolerance = p.linear_tolerance;
  ImplicitSystem sys(E, lin);
  Field R = E.make_field();
  auto move = [&](const Eigen::Vector4d& ws) { E.set_grid(moved_grid(reference, ws, st.x_ea, st.y_ea)); };
  auto loads = [&](const Field& w, const Eigen::Vector4d& ws) {
    return compute_loads(E, w, alpha_inf, st.x_ea, st.y_ea + ws[kH]);  // grid already at ws
  };
  auto sample = [&](double t, const Eigen::Vector4d& ws, const Loads& L, int inner, double drop) {
    return MarchSample{t, ws[kH], ws[kAlpha], L.CL, L.CM, inner, drop};
  };
  // levels n (now) and n-1 (before); the new level is (w, ws)
  Eigen::VectorXd w(n), wn(n), wm(n), r(n), dw(n);
  E.gather(wf, w.data());
  wn = wm = w;
  Eigen::Vector4d ws = ws0, wsn = ws0, wsm = ws0;
  MarchResult res;
  move(ws);
  res.history.push_back(sample(0.0, ws, loads(wf, ws), 0, 0.0));
  if (monitor) monitor(0, res.history.back());
  std::vector<double> D;
  for (int step = 1; step <= steps; ++step) {
    const bool bdf2 = step > 1;
    const double a0 = bdf2 ? 1.5 : 1.0, a1 = bdf2 ? -2.0 : -1.0, a2 = bdf2 ? 0.5 : 0.0;
    const Eigen::VectorXd src = (a1 * wn + a2 * wm) / p.dt;  // R* = R - a0 w / dt - src
    const Eigen::Vector4d srcs = (a1 * wsn + a2 * wsm) / p.dt;
    if (bdf2) w = 2.0 * wn - wm, ws = 2.0 * wsn - wsm;  // predictor: linear extrapolation
    double rf0 = 0, rs0 = 0, rf = 0, drop = 0;
    StepControl damping{1.0, 0.25, 1.0, 1.0, 1e-6};  // the pseudo-CFL's, per real step
    Loads L;
    int k = 0;
    for (;; ++k) {
      move(ws);
      E.scatter(w.data(), wf);
      E.fill_halo(wf);
      E.residual(wf, R);
      E.gather(R, r.data());
      r -= a0 / p.dt * w + src;
      L = loads(wf, ws);
      const double rs = (S.residual(ws, L.CL, L.CM, ubar) - a0 / p.dt * ws - srcs).norm();
      rf = norm(E, r);
      if (!std::isfinite(rf) || !std::isfinite(rs)) {
        res.reason = "unsteady residual not finite at real step " + std::to_string(step) + ", inner iteration " +
                     std::to_string(k) + ": " + first_bad_cell(E, R, false);
        break;
      }
      if (k == 0) rf0 = rf, rs0 = rs;
      drop = rf0 > 0 ? std::log10(rf0 / std::max(rf, 1e-300)) : 99.0;
      const double tol = std::pow(10.0, -p.inner_drop);
      if ((rf <= tol * rf0 || rf == 0) && (rs <= tol * rs0 || rs < 1e-15)) break;
      if (k == p.max_inner) {
        ++res.steps_not_converged;
        break;
      }
      // fluid: (a0/dt + 1/dtau - A) dw = R*, the CFL cut when the update turns unphysical
      E.local_timestep(wf, damping.scale * p.pseudo_cfl, D);
      for (double& d : D) d = a0 / p.dt + 1.0 / d;
      const KrylovResult kr = sys.solve(E, wf, D, r, dw);
      res.linear_iterations += kr.iterations;
      const bool singular = kr.reason.rfind("breakdown: BILU(0)", 0) == 0;  // retried at a smaller pseudo-CFL
      E.scatter(Eigen::VectorXd(w + dw).data(), R);
      if (singular || !physical(E, R)) {
        if (!damping.reject(damping.scale)) {
          res.reason = "no admissible inner update at real step " + std::to_string(step) + ", t = " +
                       std::to_string(step * p.dt) + " (|R*| " + std::to_string(rf) + "): " +
                       (singular ? kr.reason.substr(11) : "state not physical at " + first_bad_cell(E, R, true));
          break;
        }
        continue;
      }
      w += dw;
      E.scatter(w.data(), wf);
      // structure: eq. (8) with the new loads, solved for w_s (rank 0 owns it)
      L = loads(wf, ws);
      const Eigen::Vector4d Rs = S.residual(ws, L.CL, L.CM, ubar) - a0 / p.dt * ws - srcs;
      const Eigen::Matrix4d Ms = a0 / p.dt * Eigen::Matrix4d::Identity() - S.A_ss_structural(ubar, ws);  // Newton on eq. (8)
      ws += Ms.partialPivLu().solve(Rs);
      std::vector<double> b(ws.data(), ws.data() + 4);
      comm.broadcast(b);
      ws = Eigen::Map<Eigen::Vector4d>(b.data());
    }
    if (!res.reason.empty()) break;
    res.inner_iterations += k;
    res.history.push_back(sample(step * p.dt, ws, L, k, drop));
    if (monitor) monitor(step, res.history.back());
    wm = wn, wn = w, wsm = wsn, wsn = ws;
  }
  move(Eigen::Vector4d::Zero());
  E.scatter(wn.data(), wf);
  res.ok = res.reason.empty();
  if (res.ok) res.reason = "ok";
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

ResponseFit fit_march(const MarchResult& m, const MarchParams& p, double period) {
  std::vector<std::vector<double>> ch(2);
  for (const MarchSample& s : m.history) ch[0].push_back(s.alpha), ch[1].push_back(s.h);
  return fit_response(ch, p.dt, 0.0, p.fit_skip_cycles * period, period);
}

BracketResult bisect_flutter(double lo, double hi, double width, const std::function<double(double)>& growth) {
  BracketResult b;
  auto run = [&](double u) {
    const double g = growth(u);
    b.runs.push_back({u, g});
    return g;
  };
  double glo = run(lo), ghi = run(hi);
  if (!std::isfinite(glo) || !std::isfinite(ghi)) {
    b.reason = "a response at an end of the bracket failed";
    return b;
  }
  if (!(glo < 0 && ghi > 0)) {
    b.reason = "not a bracket: growth rate " + std::to_string(glo) + " at Ubar " + std::to_string(lo) + " and " +
               std::to_string(ghi) + " at " + std::to_string(hi) + " (need decay at LO, growth at HI)";
    b.lo = lo, b.hi = hi;
    return b;
  }
  while ((hi - lo) / lo >= width) {
    const double mid = 0.5 * (lo + hi), g = run(mid);
    if (!std::isfinite(g)) {
      b.reason = "the response at Ubar " + std::to_string(mid) + " failed";
      b.lo = lo, b.hi = hi;
      return b;
    }
    (g < 0 ? lo : hi) = mid;
    (g < 0 ? glo : ghi) = g;
  }
  b.ok = true;
  b.reason = "ok";
  b.lo = lo, b.hi = hi;
  b.ubar_flutter = lo - glo * (hi - lo) / (ghi - glo);
  return b;
}

}  // namespace hopf
