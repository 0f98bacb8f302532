#include "src/flutter/start.hpp"

#include <chrono>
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
    if (!e.found) throw SolveError("no start: linear theory finds no flutter point; give hopf.ubar_start and hopf.omega_start");
    if (ubar <= 0) ubar = e.ubar;
    if (omega <= 0) omega = e.omega;
    if (say) std::printf("start from linear quasi-steady theory: Ubar = %.5g, omega = %.5g\n", e.ubar, e.omega);
  }
  HopfState st;
  st.mu = ubar;
  PowerResult pw = inverse_power(*m.problem, omega, st, p.hopf);  // eq. (29-30)
  if (!pw.solves_converged) {
    // (A - i w_s I) is nearly singular by design, and BILU(0) weakens as the grid is split over more
    // ranks (fine, M 0.8, 8 ranks: 400 iterations do not reach the tolerance, and Newton from that start
    // wandered to the grid's second Hopf point, Ubar 28): once more, from the same start, with four times
    // the Krylov limit
    HopfParams more = p.hopf;
    more.max_linear_iterations = 4 * p.hopf.max_linear_iterations;
    if (say)
      std::printf("inverse power: its linear solves did not converge within %d Krylov iterations (%lld in all); "
                  "again with %d\n", p.hopf.max_linear_iterations, pw.linear_iterations, more.max_linear_iterations);
    const long long spent = pw.linear_iterations;
    st = HopfState();
    st.mu = ubar;
    pw = inverse_power(*m.problem, omega, st, more);
    pw.linear_iterations += spent;
  }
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

// The least stable oscillating eigenvalue at Ubar (least_stable_real_part), about the static equilibrium
// there where the model is not symmetric.
struct Probe {
  double ubar = 0, re = -1e300, im = 0;
};

Probe probe_at(CoupledModel& m, double ubar) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!m.symmetric) set_equilibrium_ubar(m, ubar, false, true);
  Probe p;
  p.ubar = ubar;
  p.re = least_stable_real_part(m, ubar, &p.im);
  if (m.comm().root() && p.re != -1e300) {
    std::printf("  spectral restart: Ubar %.5f: least stable eigenvalue %+.5e %+.5f i", ubar, p.re, p.im);
    if (!m.symmetric) std::printf(" (alpha0 %.3f deg, static margin %.3f)", m.statics.ws[kAlpha] * 180 / M_PI, m.statics.margin);
    std::printf(" (%.1f s)\n", seconds_since(t0));
  }
  std::fflush(stdout);
  return p;
}

}  // namespace

HopfState spectral_start(CoupledModel& m, double ubar, PowerResult* chosen) {
  // down to a stable start (far down when the last point was a high crossing, e.g. sweep.check_lowest
  // on the very coarse grid's second Hopf point at Ubar 28.5, whose pitch mode is unstable from 1.7)
  double u = 0.6 * ubar;
  Probe cur = probe_at(m, u);
  while (cur.re > 0 && u > 0.02 * ubar) cur = probe_at(m, u /= 1.25);
  if (!(cur.re < 0 && cur.re != -1e300))
    throw SolveError("spectral restart: no stable Ubar found between " + std::to_string(0.02 * ubar) + " and " +
                std::to_string(0.6 * ubar));
  double last = u;  // the last Ubar whose static equilibrium was found (at incidence)
  for (Probe prev = cur; (u *= 1.05) < 2.0 * ubar; prev = cur) {
    if (!m.symmetric) {
      // where the static equilibrium cannot be followed this far (a steady solve failing at a large
      // deflection), shorter steps from the last one's
      for (int halving = 0;; ++halving) {
        try {
          set_equilibrium_ubar(m, u, false, true);
          break;
        } catch (const SolveError& e) {
          if (halving == 3)
            throw NoOnset("spectral restart: every probe stable up to Ubar " + std::to_string(last) +
                          ", and the static equilibrium cannot be followed beyond it: " + e.what());
          u = last + 0.5 * (u - last);
          if (m.comm().root()) std::printf("  spectral restart: no static equilibrium found: Ubar %.5f next\n", u);
        }
      }
      const double before = last;
      last = u;
      const double incidence = m.params.flow.alpha_deg + m.ws0[kAlpha] * 180 / M_PI;
      if (std::abs(incidence) > kScanMaxIncidenceDeg)
        throw NoOnset("spectral restart: every probe stable up to Ubar " + std::to_string(before) + "; at " + std::to_string(u) +
                      " the static equilibrium's incidence is " + std::to_string(incidence) + " deg, beyond " +
                      std::to_string(int(kScanMaxIncidenceDeg)) + " deg (no flutter onset on the branch from rest below it)");
      if (m.statics.margin <= 0)
        throw NoOnset("spectral restart: static divergence between Ubar " + std::to_string(before) + " and " + std::to_string(u) +
                      " (static margin " + std::to_string(m.statics.margin) + "; the oscillating modes stable up to " +
                      std::to_string(before) + ")");
    }
    cur = probe_at(m, u);  // about the equilibrium just solved (set_equilibrium_ubar returns at once)
    if (cur.re == -1e300) {  // no oscillating eigenvalue found here: compare the next with the last found
      cur = prev;
      continue;
    }
    if (cur.re > 0) {
      // the crossing lies between the last two values: start from the nearer, with its mode's
      // eigenvector by inverse power about it (at its own equilibrium)
      const Probe& near = std::abs(prev.re) < std::abs(cur.re) ? prev : cur;
      if (!m.symmetric) set_equilibrium_ubar(m, near.ubar, false, false);
      HopfParams hp = m.params.hopf;
      hp.power_iterations = std::max(hp.power_iterations, 12);
      HopfState st;
      st.mu = near.ubar;
      PowerResult pw = inverse_power(*m.problem, near.im, st, hp);
      pw.re = near.re;  // the Arnoldi value (inverse power about i im converges to it)
      st.omega = pw.im;
      if (chosen) *chosen = pw;
      return st;
    }
  }
  throw NoOnset("spectral restart: no eigenvalue crosses the imaginary axis below Ubar = " + std::to_string(2.0 * ubar));
}

}  // namespace hopf
