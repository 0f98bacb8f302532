#include "src/hopf/hopf_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <stdexcept>

#include "blocks/error.hpp"
#include "src/hopf/bordered.hpp"
#include "src/linalg/krylov.hpp"
#include "src/linalg/step_control.hpp"

namespace hopf {
namespace {

using cplx = std::complex<double>;

double sq_norm(const Comm& c, const VectorXd& v) { return c.sum(v.squaredNorm()); }

// S^T P (the normalisation component, on every rank)
cplx s_component(HopfProblem& pb, const VectorXd& P1, const VectorXd& P2) {
  std::vector<double> v(2, 0.0);
  if (pb.comm().root()) v = {P1[pb.fluid_size() + pb.normalisation_index()], P2[pb.fluid_size() + pb.normalisation_index()]};
  pb.comm().broadcast(v);
  return {v[0], v[1]};
}

// (P1 + i P2) * c
void scale(VectorXd& P1, VectorXd& P2, cplx c) {
  const VectorXd a = P1;
  P1 = c.real() * a - c.imag() * P2;
  P2 = c.imag() * a + c.real() * P2;
}

// The entry of largest modulus of P1 + i P2 over all ranks (eq. 30's infinity norm), as a complex number.
cplx largest_entry(const Comm& comm, const VectorXd& P1, const VectorXd& P2) {
  struct {
    double mod;
    int rank;
  } in{0.0, comm.rank()}, out{};
  int at = -1;
  for (long k = 0; k < P1.size(); ++k) {
    const double m = std::hypot(P1[k], P2[k]);
    if (m > in.mod) in.mod = m, at = int(k);
  }
  std::vector<double> v(2, 0.0);
  {
    MpiTimer t;
    MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm.raw());
    if (comm.rank() == out.rank && at >= 0) v = {P1[at], P2[at]};
    MPI_Bcast(v.data(), 2, MPI_DOUBLE, out.rank, comm.raw());
  }
  return {v[0], v[1]};
}

}  // namespace

double hopf_residual(HopfProblem& pb, const HopfState& s, VectorXd* r1, VectorXd* r2, double* r3, double* r4) {
  VectorXd a1, a2;
  pb.apply_A(s.mu, s.P1, a1);
  pb.apply_A(s.mu, s.P2, a2);
  a1 += s.omega * s.P2;  // A P1 + w P2
  a2 -= s.omega * s.P1;  // A P2 - w P1
  const cplx sp = s_component(pb, s.P1, s.P2);
  const double e3 = sp.real(), e4 = sp.imag() - 1.0;  // S^T P1, S^T P2 - 1
  const double n = std::sqrt(sq_norm(pb.comm(), a1) + sq_norm(pb.comm(), a2) + e3 * e3 + e4 * e4);
  if (r1) *r1 = a1;
  if (r2) *r2 = a2;
  if (r3) *r3 = e3;
  if (r4) *r4 = e4;
  return n;
}

namespace {

// |R| of the general system (with eq) or of R_A (eq null), and its parts; r0 = R(w0, mu).
double full_residual(HopfProblem& pb, EquilibriumProblem* eq, const HopfState& s, VectorXd& r0, VectorXd& r1, VectorXd& r2,
                     double& r3, double& r4) {
  const double n = hopf_residual(pb, s, &r1, &r2, &r3, &r4);
  if (!eq) return n;
  eq->residual(s.mu, r0);
  return std::sqrt(n * n + sq_norm(pb.comm(), r0));
}

// The last Newton update of mu (and of nu, on a line) below 1e-10 relative: the change between the last
// two steps (none before the second).
// The larger relative change of Ubar and omega from step y to step x.
double relative_change(const HopfStep& x, const HopfStep& y) {
  return std::max(std::abs(x.mu - y.mu) / std::abs(x.mu), std::abs(x.omega - y.omega) / std::abs(x.omega));
}

bool parameters_settled(const std::vector<HopfStep>& h, const HopfState& s, bool with_nu) {
  if (h.size() < 2) return false;
  const HopfStep &x = h[h.size() - 1], &y = h[h.size() - 2];
  return std::abs(x.mu - y.mu) <= 1e-10 * std::abs(s.mu) && (!with_nu || std::abs(x.nu - y.nu) <= 1e-10 * std::abs(s.nu));
}

// A start's test (HopfParams::start_only): the error left in Ubar, the last change times the last
// fall of |R_A| (Newton's contraction), below kStartSettled relative.
bool start_settled(const std::vector<HopfStep>& h, const HopfState& s) {
  if (h.size() < 2) return false;
  const HopfStep &x = h[h.size() - 1], &y = h[h.size() - 2];
  return std::abs(x.mu - y.mu) * std::min(1.0, x.residual / y.residual) <= kStartSettled * std::abs(s.mu);
}

// The parameters' part of the convergence test: a start's, or the full one (on a line, nu's too).
bool settled(const std::vector<HopfStep>& h, const HopfState& s, const HopfParams& p, bool on_line) {
  return p.start_only ? start_settled(h, s) : parameters_settled(h, s, on_line);
}

// The linear tolerance of a Newton step (inexact Newton, Eisenstat and Walker's choice 2, SIAM J. Sci.
// Comput. 17, 1996): no tighter than the fall of |R_A| can use, eta = 0.9 (|R_A| / |R_A| one step
// before)^2 within [tightest, kMaxForcing] (tightest alone where that is looser); kMaxForcing at the first
// step. Near the point the falls are large and eta is hopf.linear_tolerance, the fixed-tolerance steps.
// (Their safeguard against a lucky fall, eta >= 0.9 eta_before^2 where that exceeds 0.1, never acts
// below an eta of 1/3.)
double forcing_term(double r, double r_before, double tightest) {
  const double eta = std::isfinite(r_before) && r_before > 0 ? 0.9 * (r / r_before) * (r / r_before) : kMaxForcing;
  return std::clamp(eta, tightest, std::max(tightest, kMaxForcing));
}

// One Newton run (eq. 26) from s with the relaxation p.relaxation; with eq, on the general system.
HopfResult newton_hopf(HopfProblem& pb, HopfState& s, const HopfParams& p, const HopfMonitor& monitor, int attempt,
                       EquilibriumProblem* eq, const ParameterLine* line) {
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  HopfResult res;
  VectorXd r0, r1, r2;
  double r3 = 0, r4 = 0;
  double rn = full_residual(pb, eq, s, r0, r1, r2, r3, r4);
  res.residual_initial = rn;
  BorderedOptions opt = newton_options(p);
  KrylovParams kp = krylov_params(p, p.linear_tolerance);
  // |R| is measured against the larger of its start and the system's own scale omega |P| (A P1 = -omega P2 at
  // the point): a start already close (a trace's predictor; a point started beside it: fine, 2 deg, M 0.75
  // from 4e-3, whose |R_A| stalls at 2e-10) then converges rather than never falling 8 orders below itself.
  const double scale = std::max(res.residual_initial, std::abs(s.omega) * std::sqrt(sq_norm(pb.comm(), s.P1) + sq_norm(pb.comm(), s.P2)));
  const double target = scale * std::pow(10.0, -(p.start_only ? std::min(p.residual_drop, kStartResidualDrop) : p.residual_drop));
  int stalled = 0, polished = 0;
  double r_prev = NAN;  // |R_A| one step before (the forcing term)
  double best = rn;  // the smallest |R_A| so far and its step: a run that stops improving is given up early
  int best_it = 0;
  const double start_mu = s.mu, start_omega = s.omega;
  for (int it = 1; it <= p.max_iterations; ++it) {
    if (!std::isfinite(rn)) {
      res.reason = "R_A is not finite at Newton step " + std::to_string(it);
      break;
    }
    // converged: R_A down by the orders asked for, and the last Ubar update below 1e-10 relative
    if (rn <= target && settled(res.history, s, p, line != nullptr)) {
      res.converged = true;
      res.reason = "converged";
      if (p.start_only) break;  // a start for a finer grid: no polish
      // then on to round-off while a step still halves |R_A| (results independent of the rank count),
      // until the next step's change of Ubar and omega, estimated as the last change times the last fall
      // of |R_A| (Newton's contraction), is under kPolishedChange
      const size_t n = res.history.size();
      if (n < 2 || !(res.history[n - 1].residual < 0.5 * res.history[n - 2].residual) || ++polished > 3) break;
      const double fall = res.history[n - 1].residual / res.history[n - 2].residual;
      if (relative_change(res.history[n - 1], res.history[n - 2]) * fall < kPolishedChange) break;
    }
    // the general system: dw0 = a + dmu b, A a = -R, A b = -R_mu (the two halves of one real-form solve)
    // (on a plane, line->plane(): c = dw0/dtau, A c = -(tmu R_mu + tnu R_nu), one more solve)
    VectorXd a, b, c, col1, col2, wcol1, wcol2;
    const bool plane = line && line->plane();
    int linear_iterations = 0;
    if (eq) {
      BorderedOptions o0;
      o0.with_parameters = false;
      o0.exact_A = true;
      o0.preconditioner_shift = kEquilibriumPreconditionerShift;
      o0.preconditioner = p.preconditioner;
      o0.multilevel.levels = p.multilevel_levels;
      o0.multilevel.overlap = p.multilevel_overlap;
      const BorderedSystem sys0(pb, s.mu, 0.0, s.P1, s.P2, o0);
      VectorXd Rmu, Rtau, z0;
      eq->apply_Rmu(s.mu, Rmu);
      if (line) {  // the derivative along the line
        VectorXd Rnu;
        eq->apply_Rnu(s.mu, Rnu);
        if (plane) Rtau = line->tmu * Rmu + line->tnu * Rnu;
        Rmu = line->dmu * Rmu + line->dnu * Rnu;
      }
      KrylovParams k0 = kp;
      k0.rtol = std::min(kp.rtol, 1e-6);
      const KrylovResult kr0 = solve_bordered(sys0, -sys0.join(r0, Rmu, 0, 0), z0, k0, pb.comm());
      linear_iterations += kr0.iterations;
      double u0, u1;
      sys0.split(z0, a, b, u0, u1);
      if (plane) {
        VectorXd z1, junk;
        const KrylovResult kr1 = solve_bordered(sys0, -sys0.join(Rtau, VectorXd::Zero(Rtau.size()), 0, 0), z1, k0, pb.comm());
        linear_iterations += kr1.iterations;
        sys0.split(z1, c, junk, u0, u1);
      }
      VectorXd t;
      pb.apply_Amu(s.mu, s.P1, col1);
      pb.apply_Amu(s.mu, s.P2, col2);
      if (line) {
        VectorXd t1, t2;
        eq->apply_Anu(s.mu, s.P1, t1);
        eq->apply_Anu(s.mu, s.P2, t2);
        if (plane) {  // tau's column: tw (P2, -P1) + tmu A_mu P + tnu A_nu P + B(P, c)
          wcol1 = line->tw * s.P2 + line->tmu * col1 + line->tnu * t1;
          wcol2 = -line->tw * s.P1 + line->tmu * col2 + line->tnu * t2;
        }
        col1 = line->dmu * col1 + line->dnu * t1;
        col2 = line->dmu * col2 + line->dnu * t2;
      }
      eq->second_derivative(s.mu, s.P1, b, t), col1 += t;  // A_mu P + B(P, dw0/dmu)
      eq->second_derivative(s.mu, s.P2, b, t), col2 += t;
      if (plane) {
        eq->second_derivative(s.mu, s.P1, c, t), wcol1 += t;
        eq->second_derivative(s.mu, s.P2, c, t), wcol2 += t;
        opt.omega_column1 = &wcol1, opt.omega_column2 = &wcol2;
      }
      eq->second_derivative(s.mu, s.P1, a, t), r1 += t;    // the right-hand side's B(P, a)
      eq->second_derivative(s.mu, s.P2, a, t), r2 += t;
      opt.mu_column1 = &col1, opt.mu_column2 = &col2;
    }
    const BorderedSystem sys(pb, s.mu, s.omega, s.P1, s.P2, opt);
    const VectorXd rhs = -sys.join(r1, r2, r3, r4);
    if (p.forcing) kp.rtol = forcing_term(rn, r_prev, p.linear_tolerance);
    VectorXd z;
    const KrylovResult kr = solve_bordered(sys, rhs, z, kp, pb.comm());
    linear_iterations += kr.iterations;
    res.linear_iterations += linear_iterations;
    VectorXd d1, d2;
    double dmu = 0, dw = 0;
    sys.split(z, d1, d2, dmu, dw);
    const VectorXd w0 = eq ? eq->equilibrium() : VectorXd();
    const VectorXd dw0 = !eq ? VectorXd() : plane ? VectorXd(a + dmu * b + dw * c) : VectorXd(a + dmu * b);
    // relaxed update (eq. 26); halve psi while the residual grows tenfold (or turns NaN), 6 tries
    StepControl damping{p.relaxation, 0.5, 1.0, p.relaxation, p.relaxation / 32};
    double rnew = NAN;
    HopfState trial;
    while (true) {
      const double psi = damping.scale;
      trial = s;
      trial.P1 += psi * d1, trial.P2 += psi * d2;
      if (plane) {  // dmu, dw the steps of sigma and tau
        trial.omega += psi * dw * line->tw;
        trial.mu += psi * (dmu * line->dmu + dw * line->tmu), trial.nu += psi * (dmu * line->dnu + dw * line->tnu);
        eq->set_nu(trial.nu);
      } else if (line) {  // dmu is the step of sigma along the line
        trial.omega += psi * dw;
        trial.mu += psi * dmu * line->dmu, trial.nu += psi * dmu * line->dnu;
        eq->set_nu(trial.nu);
      } else {
        trial.omega += psi * dw;
        trial.mu += psi * dmu;
      }
      if (eq) eq->set_equilibrium(w0 + psi * dw0);
      rnew = full_residual(pb, eq, trial, r0, r1, r2, r3, r4);
      auto accepted = [&] { return std::isfinite(rnew) && rnew < 10.0 * rn && trial.mu > 0; };
      // the linear prediction of the equilibrium too far off: the full step once more with it settled at
      // trial.mu (once per Newton step: a static solve each)
      if (!accepted() && eq && psi == p.relaxation)
        rnew = eq->settle(trial.mu) ? full_residual(pb, eq, trial, r0, r1, r2, r3, r4) : NAN;
      if (accepted()) break;
      if (!damping.reject(psi)) break;
    }
    const double psi = damping.scale;
    if (!std::isfinite(rnew) || !(trial.mu > 0)) {
      if (line) eq->set_nu(s.nu);
      if (eq) eq->set_equilibrium(w0);
      res.reason = "Newton step " + std::to_string(it) + " diverged (|R_A| = " + std::to_string(rnew) + ")";
      break;
    }
    stalled = (rnew > 0.5 * rn && rnew < 1e-9 * scale) ? stalled + 1 : 0;
    s = trial;
    r_prev = rn;
    rn = rnew;
    res.iterations = it;
    res.history.push_back({it, rn, s.mu, s.omega, linear_iterations, kr.true_residual, seconds(), psi, attempt, s.nu});
    if (monitor) monitor(res.history.back());
    if (stalled >= 2) {  // at round-off: further steps do not reduce R_A
      res.converged = true;
      res.reason = "converged to round-off";
      break;
    }
    if (std::abs(s.mu) > kNewtonRunaway * std::max(1.0, std::abs(start_mu)) ||
        std::abs(s.omega) > kNewtonRunaway * std::max(1.0, std::abs(start_omega))) {
      char why[200];
      std::snprintf(why, sizeof why, "Newton ran away: Ubar %.6g, omega %.6g at step %d (from %.6g, %.6g)", s.mu, s.omega, it,
                    start_mu, start_omega);
      res.reason = why;
      break;
    }
    if (rn < best) {
      best = rn, best_it = it;
    } else if (it - best_it >= kNewtonNoProgressSteps) {
      char why[160];
      std::snprintf(why, sizeof why, "no progress: |R_A| has stayed above %.3e (step %d) for %d steps", best, best_it,
                    kNewtonNoProgressSteps);
      res.reason = why;
      break;
    }
  }
  if (res.reason.empty()) {
    res.converged = rn <= target && res.history.size() > 1 && settled(res.history, s, p, line != nullptr);
    res.reason = res.converged ? "converged" : "max_iterations reached";
  }
  res.residual_final = rn;
  res.wall_s = seconds();
  return res;
}


// Newton, retried (max_attempts 2) once at half the relaxation; then the conjugate point and the omega check.
HopfResult solve(HopfProblem& pb, EquilibriumProblem* eq, HopfState& s, const HopfParams& p, const HopfMonitor& monitor,
                 const ParameterLine* line = nullptr, int max_attempts = 2) {
  const HopfState start = s;
  const VectorXd w0 = eq ? eq->equilibrium() : VectorXd();
  HopfParams q = p;
  HopfResult res;
  std::string first_failure;
  for (int attempt = 1; attempt <= max_attempts; ++attempt, q.relaxation *= 0.5) {
    if (attempt > 1) {  // the retry starts where the first attempt did, with half the relaxation
      s = start;
      if (line) eq->set_nu(start.nu);
      if (eq) eq->set_equilibrium(w0);
    }
    HopfResult r = newton_hopf(pb, s, q, monitor, attempt, eq, line);
    r.attempts = attempt;
    r.linear_iterations += res.linear_iterations;
    r.wall_s += res.wall_s;
    if (!first_failure.empty()) r.reason += " (after a retry with relaxation " + std::to_string(q.relaxation) + ": " + first_failure + ")";
    res = std::move(r);
    if (res.converged) break;
    if (!std::isfinite(res.residual_initial)) break;  // a non-finite start: no relaxation helps
    first_failure = res.reason;
  }
  if (!res.converged) {
    if (line) eq->set_nu(start.nu), s = start;
    if (eq) eq->set_equilibrium(w0);
    return res;
  }
  // the conjugate pair: P1 - i P2 at -w is the same point; keep w > 0 with S^T P = i (P1 -> -P1)
  if (s.omega < 0) s.omega = -s.omega, s.P1 = -s.P1;
  // w -> 0 is a real eigenvalue crossing the axis (static divergence), not a Hopf point
  if (!(s.omega > 1e-6)) {
    res.converged = false;
    res.reason = "Newton converged to omega = " + std::to_string(s.omega) +
                 ": a real eigenvalue on the axis (static divergence), not a Hopf point";
  }
  return res;
}

}  // namespace

HopfResult solve_hopf(HopfProblem& pb, HopfState& s, const HopfParams& p, const HopfMonitor& monitor) {
  return solve(pb, nullptr, s, p, monitor);
}

HopfResult solve_hopf_general(EquilibriumProblem& pb, HopfState& s, const HopfParams& p, const HopfMonitor& monitor) {
  return solve(pb, &pb, s, p, monitor);
}

HopfResult solve_hopf_on_line(EquilibriumProblem& pb, HopfState& s, const ParameterLine& line, const HopfParams& p,
                              const HopfMonitor& monitor) {
  const double n2 = line.dnu * line.dnu + line.dmu * line.dmu;
  if (!(n2 > 0) || ((line.dnu != 0 || line.tnu != 0) && !pb.has_nu()))
    throw InternalError("solve_hopf_on_line: a line with no direction, or along a nu the problem does not have");
  // the start projected onto the line (on a plane: taken as on it)
  const double sigma = ((s.nu - line.nu0) * line.dnu + (s.mu - line.mu0) * line.dmu) / n2;
  const double nu = line.plane() ? s.nu : line.nu0 + sigma * line.dnu, mu = line.plane() ? s.mu : line.mu0 + sigma * line.dmu;
  if (nu != pb.nu()) {
    pb.set_nu(nu);
    pb.set_equilibrium(pb.equilibrium());
  }
  s.nu = nu, s.mu = mu;
  return solve(pb, &pb, s, p, monitor, &line, line.plane() ? 1 : 2);
}

BorderedOptions newton_options(const HopfParams& p) {
  BorderedOptions opt;
  opt.exact_A = p.lhs == HopfLhs::exact;
  opt.preconditioner = p.preconditioner;
  opt.multilevel.levels = p.multilevel_levels;
  opt.multilevel.overlap = p.multilevel_overlap;
  opt.omit_upper = p.omit_upper;
  opt.omit_lower = p.omit_lower;
  return opt;
}

PowerResult inverse_power(HopfProblem& pb, double omega_shift, HopfState& s, const HopfParams& p) {
  PowerResult pr;
  BorderedOptions opt;
  opt.with_parameters = false;
  opt.exact_A = p.lhs == HopfLhs::exact;  // the eigenvalue of A itself; Abar preconditions either way
  opt.preconditioner = p.preconditioner;
  opt.multilevel.levels = p.multilevel_levels;
  opt.multilevel.overlap = p.multilevel_overlap;
  const BorderedSystem sys(pb, s.mu, omega_shift, s.P1, s.P2, opt);
  const int na = pb.a_size();
  VectorXd x1 = VectorXd::Zero(na), x2 = VectorXd::Zero(na);
  if (s.P1.size() == na && std::sqrt(sq_norm(pb.comm(), s.P1) + sq_norm(pb.comm(), s.P2)) > 0) x1 = s.P1, x2 = s.P2;
  else if (pb.comm().root()) x1[pb.fluid_size() + pb.normalisation_index()] = 1.0;  // a pure pitch start
  const KrylovParams kp = krylov_params(p, p.power_tolerance);
  cplx lambda;
  for (int m = 1; m <= p.power_iterations; ++m) {
    // (Abar - i w_s I) P^m = x^{m-1}, in real form (eq. 29)
    const VectorXd rhs = sys.join(x1, x2, 0, 0);
    VectorXd z;
    const KrylovResult kr = solve_bordered(sys, rhs, z, kp, pb.comm());
    pr.linear_iterations += kr.iterations;
    pr.solves_converged = pr.solves_converged && kr.converged;
    VectorXd P1, P2;
    double d0, d1;
    sys.split(z, P1, P2, d0, d1);
    // the eigenvalue: P^m ~ x^{m-1} / (lambda - i w_s), so 1 / (lambda - i w_s) = <x^{m-1}, P^m> / <x^{m-1}, x^{m-1}>
    // (complex inner products: a Rayleigh-type estimate, whatever entry is largest)
    std::vector<double> d = {x1.dot(P1) + x2.dot(P2), x1.dot(P2) - x2.dot(P1), x1.squaredNorm() + x2.squaredNorm(),
                             P1.squaredNorm() + P2.squaredNorm()};
    pb.comm().sum(d);
    const cplx q = cplx(d[0], d[1]) / d[2];
    lambda = cplx(0.0, omega_shift) + 1.0 / q;
    // the change of direction, whatever the phase: the sine of the angle between x^{m-1} and P^m
    const double cosine = std::min(1.0, std::abs(cplx(d[0], d[1])) / std::sqrt(d[2] * d[3]));
    pr.change = std::sqrt(1.0 - cosine * cosine);
    // x^m = P^m / (its largest entry) (eq. 30)
    scale(P1, P2, 1.0 / largest_entry(pb.comm(), P1, P2));
    x1 = P1, x2 = P2;
    pr.iterations = m;
    if (pr.change < 1e-7) break;  // the direction no longer moves (the floor of this measure is ~1e-8)
  }
  // normalise so that S^T P = i: S^T P1 = 0, S^T P2 = 1
  const cplx sp = s_component(pb, x1, x2);
  scale(x1, x2, cplx(0.0, 1.0) / sp);
  s.P1 = x1, s.P2 = x2;
  pr.re = lambda.real(), pr.im = lambda.imag();
  return pr;
}

}  // namespace hopf
