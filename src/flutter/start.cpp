#include "src/flutter/start.hpp"

#include <cmath>
#include <cstdio>

#include "blocks/error.hpp"
#include "src/flutter/spectrum.hpp"
#include "src/flutter/linear_theory.hpp"

namespace hopf {

HopfState hopf_start(CoupledModel& m, PowerResult* power_out, bool progress) {
  const ModelParams& p = m.params;
  const bool say = progress && m.comm().root();
  double ubar = p.hopf.ubar_start, omega = p.hopf.omega_start;
  if (ubar <= 0 || omega <= 0) {
    const LinearEstimate e = linear_flutter_estimate(StructureModel(p.structure), p.flow.mach);
    if (!e.found) throw Error("no start: linear theory finds no flutter point; give hopf.ubar_start and hopf.omega_start");
    if (ubar <= 0) ubar = e.ubar;
    if (omega <= 0) omega = e.omega;
    if (say) std::printf("start from linear quasi-steady theory: Ubar = %.5g, omega = %.5g\n", e.ubar, e.omega);
  }
  HopfState st;
  st.mu = ubar;
  const PowerResult pw = inverse_power(*m.problem, omega, st, p.hopf);  // eq. (29-30)
  if (say)
    std::printf("inverse power (eq. 29-30) at Ubar = %.6g, shift %.6g i: eigenvalue %.6g %+.6g i "
                "(%d steps, last change %.1e, %lld Krylov iterations)\n",
                ubar, omega, pw.re, pw.im, pw.iterations, pw.change, pw.linear_iterations);
  st.omega = pw.im;
  // an estimate from solves that did not converge, or far from the shift, is not to be trusted: Newton
  // then starts from the shift itself (with the power iterate as the eigenvector)
  if (!pw.solves_converged || !(pw.im > 0.5 * omega && pw.im < 2.0 * omega)) {
    if (say)
      std::printf("inverse power: %s; Newton starts from omega = %.6g instead\n",
                  pw.solves_converged ? "the eigenvalue found is far from the shift"
                                      : "its linear solves did not converge (raise hopf.max_linear_iterations)",
                  omega);
    st.omega = omega;
  }
  if (power_out) *power_out = pw;
  return st;
}

namespace {

// The least stable oscillating eigenvalue at Ubar (least_stable_real_part) and the state that inverse
// power iteration about it gives.
bool least_stable(CoupledModel& m, double ubar, HopfState& best, PowerResult& bp) {
  double im = 0;
  const double re = least_stable_real_part(m, ubar, &im);
  if (re == -1e300) return false;
  HopfParams hp = m.params.hopf;
  hp.power_iterations = std::max(hp.power_iterations, 12);
  best = HopfState{};
  best.mu = ubar;
  bp = inverse_power(*m.problem, im, best, hp);
  bp.re = re;  // the Arnoldi value (inverse power about i im converges to it)
  return true;
}

}  // namespace

HopfState spectral_start(CoupledModel& m, double ubar, PowerResult* chosen) {
  const Comm& comm = m.comm();
  HopfState prev, cur;
  PowerResult pp, pc;
  auto probe = [&](double u) {
    const bool ok = least_stable(m, u, cur, pc);
    if (ok && comm.root()) std::printf("  spectral restart: Ubar %.5f: least stable eigenvalue %+.5e %+.5f i\n", u, pc.re, pc.im);
    std::fflush(stdout);
    return ok;
  };
  // down to a stable start (far down when the last point was a high crossing, e.g. sweep.check_lowest
  // on the very coarse grid's second Hopf point at Ubar 28.5, whose pitch mode is unstable from 1.7)
  double u = 0.6 * ubar;
  while (probe(u) && pc.re > 0 && u > 0.02 * ubar) u /= 1.25;
  if (!(pc.re < 0))
    throw Error("spectral restart: no stable Ubar found between " + std::to_string(0.02 * ubar) + " and " +
                std::to_string(0.6 * ubar));
  prev = cur, pp = pc;
  for (u *= 1.05; u < 2.0 * ubar; u *= 1.05) {
    if (!probe(u)) continue;
    if (pc.re > 0) {
      // the crossing lies between the last two values: start from the nearer, with its mode
      const bool lower = std::abs(pp.re) < std::abs(pc.re);
      HopfState st = lower ? prev : cur;
      const PowerResult& pw = lower ? pp : pc;
      st.omega = pw.im;
      if (chosen) *chosen = pw;
      return st;
    }
    prev = cur, pp = pc;
  }
  throw Error("spectral restart: no eigenvalue crosses the imaginary axis below Ubar = " + std::to_string(2.0 * ubar));
}

}  // namespace hopf
