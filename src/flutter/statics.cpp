#include "src/flutter/statics.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "blocks/error.hpp"
#include "src/discretisation/loads.hpp"
#include "src/flutter/model.hpp"
#include "src/hopf/bordered.hpp"
#include "src/linalg/bilu0.hpp"
#include "src/structure/grid_motion.hpp"

namespace hopf {
namespace {

// x_f = A_ff^-1 b_f on this rank's fluid unknowns: Krylov on the exact A_ff (the problem's product with
// the structure part zero), BILU(0) of Abar_ff as preconditioner. Collective.
VectorXd solve_fluid(HopfProblem& pb, const VectorXd& b, const HopfParams& hp) {
  const int nf = pb.fluid_size();
  BlockMatrix<4> M = pb.Abar_ff();  // shifted as the equilibrium's solves (a singular pivot otherwise)
  for (int r = 0; r < M.rows; ++r) M.val[M.diag[r]].diagonal().array() -= kEquilibriumPreconditionerShift;
  const BILU0<4> ilu(M);
  VectorXd full = VectorXd::Zero(pb.a_size()), out;
  auto op = [&](const VectorXd& x, VectorXd& y) {
    full.head(nf) = x;
    pb.apply_A(0.0, full, out);  // the fluid rows: A_ff x + A_fs 0
    y = out.head(nf);
  };
  auto prec = [&](const VectorXd& r, VectorXd& z) {
    z.resize(nf);
    ilu.apply(r.data(), z.data());
  };
  const KrylovParams kp = krylov_params(hp, 1e-10);
  VectorXd x = VectorXd::Zero(nf);
  krylov_solve(op, prec, b, x, kp, pb.comm());
  return x;
}

// The static rows of R_s (eq. 8 at rest): the accelerations; the velocity rows vanish with hdot = alphadot = 0.
double static_norm(const Eigen::Vector4d& Rs) { return std::hypot(Rs[kHdot], Rs[kAlphadot]); }

}  // namespace

void aerodynamic_stiffness(CoupledModel& m, double ubar, StaticResult& res) {
  // the loads' total pitch derivative, the fluid re-converged
  const ModelParams& p = m.params;
  AeroelasticProblem& pb = *m.problem;
  const VectorXd x = solve_fluid(pb, -pb.A_fs()[kAlpha], p.hopf);
  std::vector<double> dl = {pb.dCL_dwf().dot(x), pb.dCM_dwf().dot(x)};
  m.comm().sum(dl);
  res.dcl_dalpha = dl[0] + pb.dCL_dws()[kAlpha], res.dcm_dalpha = dl[1] + pb.dCM_dws()[kAlpha];
  const double a0 = m.ws0[kAlpha];
  const double spring = 2 * p.structure.r_alpha * p.structure.r_alpha * (1 + 3 * p.structure.k_alpha3 * a0 * a0);
  const double aero = 4 * res.dcm_dalpha / (p.structure.mu_s * M_PI);
  res.divergence_ubar = res.dcm_dalpha > 0 ? std::sqrt(spring / aero) : INFINITY;
  res.margin = 1 - ubar * ubar * aero / spring;
}

namespace {

StaticResult solve_static_once(CoupledModel& m, double ubar, bool progress, bool stiffness) {
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  if (!(ubar > 0) || !std::isfinite(ubar)) throw SolveError("static equilibrium: Ubar = " + std::to_string(ubar) + " must be positive (a Newton iterate or a continuation step left the positive speeds)");
  const ModelParams& p = m.params;
  const Comm& comm = m.comm();
  const bool say = progress && comm.root();
  Euler& E = *m.euler;
  const StructureModel S(p.structure);
  const double alpha_inf = p.flow.alpha_deg * M_PI / 180.0;
  SteadyParams sp = p.solver;
  sp.residual_drop = std::max(sp.residual_drop, 12.0);
  sp.polish = true;
  StaticResult res;
  res.ubar = ubar;
  Eigen::Vector4d ws = m.ws0;
  ws[kHdot] = ws[kAlphadot] = 0.0;
  if (say)
    std::printf("static equilibrium: M = %g, alpha_inf = %g deg, Ubar = %.8g, %d cells, %d ranks\n", p.flow.mach, p.flow.alpha_deg,
                ubar, m.cells(), comm.size());
  const int max_iterations = 16;
  Field last = *m.w0;  // the last iterate's converged flow (on its grid)
  for (int it = 1;; ++it) {
    // the fluid on the grid of ws, from the last iterate (its prediction w_f + dw_f)
    E.set_grid(moved_grid(m.layout->blocks(), ws, p.structure.x_ea, p.structure.y_ea));
    SteadyResult st = solve_steady(E, *m.w0, sp, {}, freestream_residual(E));
    if (!st.converged && it > 1) {  // a prediction the steady solver cannot take: from the last converged flow
      *m.w0 = last;
      E.fill_halo(*m.w0);
      st = solve_steady(E, *m.w0, sp, {}, freestream_residual(E));
    }
    if (!st.converged) {  // from the free stream on this grid, with twice the steps (a strong shock forms slowly)
      E.fill(*m.w0, E.config().inf);
      SteadyParams longer = sp;
      longer.max_steps = 2 * sp.max_steps;
      st = solve_steady(E, *m.w0, longer);
    }
    last = *m.w0;
    if (!st.converged)
      throw SolveError("static equilibrium at Ubar = " + std::to_string(ubar) + ", iteration " + std::to_string(it) +
                  ": the steady solve at alpha = " + std::to_string(ws[kAlpha] * 180 / M_PI) + " deg did not converge: " + st.reason);
    m.steady = st;
    m.ws0 = ws;
    rebuild_problem(m);
    const Loads L = compute_loads(E, *m.w0, alpha_inf, p.structure.x_ea, p.structure.y_ea + ws[kH]);
    const Eigen::Vector4d Rs = S.residual(ws, L.CL, L.CM, ubar);
    StaticStep step;
    step.iteration = it, step.h = ws[kH], step.alpha = ws[kAlpha], step.structure_residual = static_norm(Rs);
    step.cl = L.CL, step.cm = L.CM, step.steady_steps = st.steps;
    res.cl = L.CL, res.cm = L.CM, res.cd = L.CD, res.structure_residual = step.structure_residual;
    const bool done = !res.history.empty() && res.history.back().update <= kStaticTolerance;
    if (done || it > max_iterations) {
      step.wall_s = seconds();
      res.history.push_back(step);
      if (say)
        std::printf("  static %2d  h %+.10e  alpha %+.10e deg  |R_s| %.3e  C_l %+.8f  C_m %+.8f  steady %3d  %7.2f s\n", it,
                    step.h, step.alpha * 180 / M_PI, step.structure_residual, step.cl, step.cm, step.steady_steps, step.wall_s);
      res.converged = done;
      break;
    }
    // Newton: A [dw_f; dw_s] = -[0; R_s] with the exact coupled A (the second half of the real form unused)
    BorderedOptions opt;
    opt.with_parameters = false;
    opt.exact_A = true;
    opt.preconditioner_shift = kEquilibriumPreconditionerShift;
    const VectorXd none;
    const BorderedSystem sys(*m.problem, ubar, 0.0, none, none, opt);
    VectorXd b = VectorXd::Zero(m.problem->a_size());
    if (comm.root()) b.tail(4) = -Rs;
    const KrylovParams kp = krylov_params(p.hopf, 1e-10);
    VectorXd z, d, d2;
    double u1, u2;
    const KrylovResult kr = solve_bordered(sys, sys.join(b, VectorXd::Zero(b.size()), 0, 0), z, kp, comm);
    sys.split(z, d, d2, u1, u2);
    std::vector<double> dws(4, 0.0);
    if (comm.root())
      for (int k = 0; k < 4; ++k) dws[k] = d[m.problem->fluid_size() + k];
    comm.broadcast(dws);
    double scale = 1.0;
    if (std::abs(dws[kAlpha]) > kStaticMaxPitchStep) scale = kStaticMaxPitchStep / std::abs(dws[kAlpha]);
    step.update = scale * std::max(std::abs(dws[kH]), std::abs(dws[kAlpha]));
    step.linear_iterations = kr.iterations;
    step.wall_s = seconds();
    res.history.push_back(step);
    if (say)
      std::printf("  static %2d  h %+.10e  alpha %+.10e deg  |R_s| %.3e  C_l %+.8f  C_m %+.8f  steady %3d  krylov %4d  update %.2e  %7.2f s\n",
                  it, step.h, step.alpha * 180 / M_PI, step.structure_residual, step.cl, step.cm, step.steady_steps, kr.iterations,
                  step.update, step.wall_s);
    if (!std::isfinite(step.update) || (it > 4 && step.update > 0.5 * res.history[res.history.size() - 2].update))
      throw SolveError("static equilibrium at Ubar = " + std::to_string(ubar) + ": Newton does not converge (iteration " +
                  std::to_string(it) + ", update " + std::to_string(step.update) + ", alpha " +
                  std::to_string(ws[kAlpha] * 180 / M_PI) + " deg): beyond the static divergence speed, or a flow the steady solver cannot hold");
    ws[kH] += scale * dws[kH], ws[kAlpha] += scale * dws[kAlpha];
    // the fluid's prediction w_f + dw_f (kept only where it stays physical)
    Field dwf = E.make_field(), trial = *m.w0;
    E.scatter(d.data(), dwf);
    for (size_t s = 0; s < trial.slots() * 4; ++s) trial.data()[s] += scale * dwf.data()[s];
    E.fill_halo(trial);
    if (physical(E, trial)) *m.w0 = trial;
  }
  if (!res.converged)
    throw SolveError("static equilibrium at Ubar = " + std::to_string(ubar) + ": no convergence in " + std::to_string(max_iterations) +
                " Newton steps (last update " + std::to_string(res.history.back().update) + ")");
  res.ws = ws;
  m.equilibrium_ubar = ubar;
  m.static_margin = NAN;
  res.wall_s = seconds();
  if (!stiffness) return res;
  aerodynamic_stiffness(m, ubar, res);
  m.static_margin = res.margin;
  res.wall_s = seconds();
  if (say)
    std::printf("static equilibrium: converged in %d iterations: h = %.8e, alpha = %.8f deg (incidence %.8f deg), C_l = %.8f, "
                "C_m = %.8f; dC_l/dalpha = %.6g, dC_m/dalpha = %.6g per rad, divergence Ubar %.6g (margin %.4g); %.2f s\n",
                int(res.history.size()), ws[kH], ws[kAlpha] * 180 / M_PI, p.flow.alpha_deg + ws[kAlpha] * 180 / M_PI, res.cl,
                res.cm, res.dcl_dalpha, res.dcm_dalpha, res.divergence_ubar, res.margin, res.wall_s);
  return res;
}

}  // namespace

StaticResult solve_static(CoupledModel& m, double ubar, bool progress, bool stiffness) {
  const Field w0 = *m.w0;
  const Eigen::Vector4d ws0 = m.ws0;
  const double ubar0 = m.equilibrium_ubar, margin0 = m.static_margin;
  const bool say = progress && m.comm().root();
  // the model as it came (a failed solve leaves the grid, the problem and the steady result of its last try)
  auto restore = [&] {
    *m.w0 = w0;
    m.ws0 = ws0;
    m.equilibrium_ubar = ubar0, m.static_margin = margin0;
    const ModelParams& p = m.params;
    m.euler->set_grid(moved_grid(m.layout->blocks(), ws0, p.structure.x_ea, p.structure.y_ea));
    rebuild_problem(m);
  };
  // continuation in Ubar from half of it, each step from the last
  auto by_continuation = [&] {
    const int steps = kStaticContinuationSteps;
    for (int k = 0; k < steps; ++k) solve_static_once(m, ubar * (0.5 + 0.5 * k / steps), false, false);
    return solve_static_once(m, ubar, progress, stiffness);
  };
  StaticResult direct;
  try {
    direct = solve_static_once(m, ubar, progress, stiffness);
  } catch (const SolveError& first) {
    // Newton from here can head for the wrong side (the linearisation about a small deflection already
    // beyond divergence while the deflected flow is stiffer)
    if (say) std::printf("static equilibrium: %s; continuation in Ubar from %.6g\n", first.what(), 0.5 * ubar);
    restore();
    try {
      return by_continuation();
    } catch (const SolveError& second) {
      restore();
      throw SolveError(std::string(first.what()) + "; continuation in Ubar from " + std::to_string(0.5 * ubar) + " failed too: " + second.what());
    }
  }
  if (!stiffness || direct.margin > 0) return direct;
  // a statically unstable equilibrium: is there a stable one on the branch from lower speeds?
  if (say)
    std::printf("static equilibrium: statically unstable (margin %.4g, alpha %.4f deg); continuation in Ubar from %.6g\n",
                direct.margin, direct.ws[kAlpha] * 180 / M_PI, 0.5 * ubar);
  const Field w_direct = *m.w0;
  restore();
  std::string why;
  try {
    StaticResult cont = by_continuation();
    if (cont.margin > 0) return cont;
    why = "it is statically unstable too (margin " + std::to_string(cont.margin) + ")";
  } catch (const SolveError& e) {
    why = std::string("it failed: ") + e.what();
  }
  // both unstable (past divergence) or continuation failing: the direct solve's equilibrium
  if (say) std::printf("static equilibrium: continuation from %.6g kept nothing (%s); the statically unstable one at alpha %.4f deg\n",
                       0.5 * ubar, why.c_str(), direct.ws[kAlpha] * 180 / M_PI);
  *m.w0 = w_direct;
  m.ws0 = direct.ws;
  StaticResult again = solve_static_once(m, ubar, false, stiffness);  // converged at once: rebuilds m.problem there
  again.history = direct.history;
  return again;
}

}  // namespace hopf
