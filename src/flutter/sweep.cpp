#include "src/flutter/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <optional>

#include "blocks/error.hpp"
#include "src/flutter/criticality.hpp"
#include "src/flutter/equilibrium.hpp"
#include "src/flutter/spectrum.hpp"
#include "src/flutter/start.hpp"

namespace hopf {
namespace {

// sweep.check_lowest: a mode already unstable below Ubar* means another mode crossed first; the
// spectral restart's upward scan from a stable Ubar finds that one. Probes at 0.6 .. 0.97 Ubar*: a mode
// unstable over a band below Ubar* and stable again is found when the band is wider than about 10%.
void keep_lowest_crossing(CoupledModel& m, double mach, HopfState& st, HopfResult& r, SweepPoint& pt) {
  double im = 0, re = -1e300, at = 0;
  for (double f : {0.97, 0.9, 0.8, 0.7, 0.6}) {
    re = least_stable_real_part(m, f * st.mu, &im);
    at = f * st.mu;
    if (re > 0) break;
  }
  if (!(re > 0)) return;
  if (m.comm().root())
    std::printf("sweep M = %.4f: at Ubar = %.5f (below Ubar* = %.5f) an eigenvalue %+.3e %+.4f i is unstable: not "
                "the lowest crossing; spectral restart\n", mach, at, st.mu, re, im);
  HopfState alt;
  try {
    alt = spectral_start(m, st.mu);
  } catch (const NoOnset& e) {  // no lower crossing after all: the point stands
    if (m.comm().root()) std::printf("sweep M = %.4f: %s; the point stands\n", mach, e.what());
    return;
  }
  HopfResult r2 = solve_hopf(*m.problem, alt, m.params.hopf);
  if (r2.converged && alt.mu > 0 && alt.mu < st.mu) {
    st = alt, r = r2;
    pt.spectral_restart = true;
  }
}

// sweep.lyapunov: l1 at the converged point pt, with the model that solved it (also for an attempt the step
// control then rejects: a model rebuilt from the point's state changes l1 by up to 4e-5 relative, through
// the steady state's last digits). A failure is kept in the point's reason; the point stays.
void add_criticality(CoupledModel& m, SweepPoint& pt) {
  try {
    const Criticality c = criticality(m, pt.ubar, pt.omega);
    pt.has_lyapunov = true;
    pt.lyapunov_l1 = c.lyapunov.l1, pt.lyapunov_step_sensitivity = c.lyapunov.step_sensitivity;
    pt.dreal_dubar = c.lyapunov.dlambda_dubar.real(), pt.lyapunov_wall_s = c.wall_s;
    pt.lco_pitch_amplitude_coefficient = c.pitch_amplitude_coefficient;
    pt.lco_plunge_amplitude_coefficient = c.plunge_amplitude_coefficient;
    if (m.comm().root())
      std::printf("sweep M = %.4f: l1 = %+.6e (%s; %.1f%% from the step to 3 steps), pitch amplitude %.4g deg x "
                  "sqrt(Ubar - Ubar*) (%.1f s)\n", pt.mach, pt.lyapunov_l1, pt.criticality().c_str(),
                  100 * pt.lyapunov_step_sensitivity, pt.lco_pitch_amplitude_coefficient * 180 / M_PI, c.wall_s);
  } catch (const SolveError& e) {
    pt.reason += "; first Lyapunov coefficient failed: " + std::string(e.what());
  }
}

}  // namespace

ModeMix mode_mix(const SweepPoint& p) {
  ModeMix m;
  const size_t n = p.P1.size();
  if (n < 4 || p.P2.size() != n) return m;
  const std::complex<double> h(p.P1[n - 4], p.P2[n - 4]), alpha(p.P1[n - 2], p.P2[n - 2]);  // [h, hdot, alpha, alphadot]
  if (std::abs(alpha) == 0) return m;
  m.plunge_pitch_ratio = std::abs(h) / std::abs(alpha);
  m.plunge_phase_deg = std::arg(h / alpha) * 180 / M_PI;
  return m;
}

double max_local_mach(const std::vector<double>& state, double gamma) {
  if (state.size() < 4) return NAN;
  double m2 = 0;
  for (size_t c = 0; c + 3 < state.size(); c += 4) {
    const double rho = state[c], u = state[c + 1] / rho, v = state[c + 2] / rho;
    const double p = (gamma - 1.0) * (state[c + 3] - 0.5 * rho * (u * u + v * v));
    m2 = std::max(m2, (u * u + v * v) * rho / (gamma * p));
  }
  return std::sqrt(m2);
}

std::string SweepPoint::criticality() const {
  return has_lyapunov ? criticality_of(lyapunov_l1, lyapunov_step_sensitivity) : "";
}

SweepPoint sweep_point(const ModelParams& base, double mach, const SweepPoint* good, const SweepParams& sweep,
                       std::shared_ptr<const Layout> layout, const Comm& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  ModelParams p = base;
  p.flow.mach = mach;
  SweepPoint pt;
  pt.mach = mach;
  try {
    EquilibriumStart eq;  // the last point's Ubar, deflection (at incidence) and Mach number (its flow moved to this one's)
    if (good) eq.ubar = good->ubar, eq.mach = good->mach;
    if (good && good->equilibrium.size() == 4) eq.ws = Eigen::Map<const Eigen::Vector4d>(good->equilibrium.data());
    CoupledModel m = build_model(p, layout, comm, false, good ? &good->state : nullptr, eq);
    auto newton = [&](HopfState& s) {  // the general system where the equilibrium moves with Ubar
      if (m.symmetric) return solve_hopf(*m.problem, s, p.hopf);
      MovingEquilibrium me(m);
      return solve_hopf_general(me, s, p.hopf);
    };
    pt.steady_wall_s = m.steady.wall_s;
    const auto th = std::chrono::steady_clock::now();  // the Hopf point's cost: from here, and the problem's set-up
    HopfState st;
    if (good) {
      st.P1 = m.scatter(good->P1), st.P2 = m.scatter(good->P2);
      st.mu = good->ubar, st.omega = good->omega;
    } else {
      st = hopf_start(m, nullptr);
    }
    HopfResult r = newton(st);
    if (good && !(r.converged && st.mu > 0 && st.omega > 0)) {
      // continuation failed: start again from the least stable mode of the spectrum at the last Ubar
      if (comm.root()) std::printf("sweep M = %.4f: continuation failed (%s); spectral restart\n", mach, r.reason.c_str());
      const double wall = r.wall_s;
      st = spectral_start(m, good->ubar);
      r = newton(st);
      r.wall_s += wall;
      pt.spectral_restart = true;
    }
    // Continuation in Mach can carry the equilibrium onto a statically unstable branch (coarse, 1 deg,
    // M 0.725: margin -0.14): such a point solves the Hopf equations but is not an onset; it is kept and
    // flagged (a spectral restart from the branch the section reaches from rest found no crossing there
    // up to a static pitch of 20 deg: docs/validation.md s11)
    const double static_margin = !m.symmetric && r.converged ? equilibrium_margin(m, st.mu) : NAN;
    if (sweep.check_lowest && m.symmetric && r.converged && st.omega > 0 && !pt.spectral_restart) keep_lowest_crossing(m, mach, st, r, pt);
    pt.hopf_wall_s = m.problem_wall_s + seconds_since(th);
    pt.newton_iterations = r.iterations;
    for (const HopfStep& h : r.history) pt.residual_history.push_back(h.residual);
    pt.ubar = st.mu, pt.omega = st.omega;
    pt.converged = r.converged && st.mu > 0 && st.omega > 0;
    pt.reason = r.converged && !pt.converged ? "converged to a non-physical point (Ubar or omega <= 0)" : r.reason;
    if (pt.spectral_restart) pt.reason += " (after a spectral restart: a mode switch)";
    if (pt.converged) {
      pt.P1 = m.gather(st.P1), pt.P2 = m.gather(st.P2);
      pt.state = m.gather_w0();
      pt.max_mach = comm.max(comm.root() ? max_local_mach(pt.state, p.flow.gamma) : 0.0);
      if (!m.symmetric) {
        pt.equilibrium.assign(m.ws0.data(), m.ws0.data() + 4);
        pt.static_margin = static_margin;
        if (pt.static_margin <= 0) pt.reason += " (the equilibrium is statically unstable: past static divergence)";
      }
    }
    if (pt.converged && sweep.lyapunov) add_criticality(m, pt);
  } catch (const NoOnset& e) {
    pt.converged = false;
    pt.no_onset = true;
    pt.reason = e.what();
  } catch (const SolveError& e) {  // an input or internal error ends the sweep
    pt.converged = false;
    pt.reason = e.what();
  }
  pt.wall_s = seconds_since(t0);
  return pt;
}

std::vector<SweepPoint> run_sweep(const ModelParams& base, const SweepParams& sweep, std::shared_ptr<const Layout> layout,
                                  const Comm& comm, std::vector<SweepPoint> points, const SweepCallback& on_point) {
  if (base.flow.alpha_deg != 0 && sweep.lyapunov)
    throw InputError("flow.alpha_deg = " + std::to_string(base.flow.alpha_deg) + ": sweep.lyapunov at mean incidence is not available yet");
  const SweepPoint* last_good = nullptr;
  double last_done = -1.0;
  for (const SweepPoint& p : points) {
    last_done = std::max(last_done, p.mach);
    if (p.converged) last_good = &p;
  }
  SweepPoint good;
  bool have_good = last_good != nullptr;
  if (have_good) good = *last_good;
  auto finish = [&](SweepPoint p) {
    if (comm.root())
      std::printf("sweep M = %.4f: %s  Ubar = %.8f  omega = %.8f  (omega/omega_alpha %.5f)  newton %2d  "
                  "steady %.1f s  hopf %.1f s%s\n",
                  p.mach, p.converged ? "converged" : p.no_onset ? "NO ONSET " : "FAILED   ", p.ubar, p.omega, p.omega * p.ubar / 2, p.newton_iterations,
                  p.steady_wall_s, p.hopf_wall_s, p.converged ? "" : ("  (" + p.reason + ")").c_str());
    std::fflush(stdout);
    points.push_back(std::move(p));
    if (on_point) on_point(points);
  };
  for (double target : sweep.mach) {
    if (target <= last_done + 1e-12) continue;
    double attempt = target;
    bool may_halve = true;  // until a halved attempt finds no onset: then the target is tried once more as it is
    // A converged target point rejected only for its jump: once the points in between are done it is
    // taken as it is where it no longer jumps from the last of them (it solves the same equations at the
    // same Mach number), not solved again; where it still jumps at the smallest step it is solved again
    // from the last of them (it may lie on another branch: medium heavy M 0.83, a divergence-like point at
    // Ubar 153.9 solved from M 0.82, where continuation from M 0.8275 gives the flutter point at 4.29).
    std::optional<SweepPoint> jumped;
    while (true) {
      const bool reuse = jumped && attempt == target;
      SweepPoint p = reuse ? *jumped : sweep_point(base, attempt, have_good ? &good : nullptr, sweep, layout, comm);
      const double jump = have_good && p.converged ? std::abs(p.ubar - good.ubar) / good.ubar : 0.0;
      if (reuse && comm.root())
        std::printf("sweep M = %.4f: the point solved before the intermediate ones, Ubar %.1f%% from M = %.4f's\n", attempt,
                    100 * jump, good.mach);
      if (p.no_onset) {  // a finding, not a solver failure: recorded where it was tried, no step halving
        p.inserted = attempt != target;
        finish(std::move(p));
        if (attempt == target) break;
        attempt = target;
        may_halve = false;
        continue;
      }
      // after a spectral restart the jump is the mode switch itself: accept it
      if (!(p.converged && (jump <= sweep.max_ubar_jump || p.spectral_restart))) {
        const std::string why = p.converged ? "Ubar jumped by " + std::to_string(100 * jump) + "%" : p.reason;
        const double half = have_good ? 0.5 * (attempt - good.mach) : 0.0;
        if (have_good && half >= sweep.min_mach_step && may_halve) {  // halve the step from the last good point
          if (comm.root()) std::printf("sweep M = %.4f: %s; retrying at M = %.4f\n", attempt, why.c_str(), good.mach + half);
          if (p.converged && attempt == target) jumped = p;
          attempt = good.mach + half;
          continue;
        }
        if (reuse) {  // the point solved before still jumps at the smallest step: solved again from the last good point
          if (comm.root()) std::printf("sweep M = %.4f: solved again from M = %.4f's point\n", attempt, good.mach);
          jumped.reset();
          continue;
        }
        if (!p.converged) {  // at the smallest step: recorded as failed, the sweep goes on
          SweepPoint failed;
          failed.mach = target;
          failed.reason = why;
          failed.ubar = p.ubar, failed.omega = p.omega, failed.newton_iterations = p.newton_iterations;
          failed.wall_s = p.wall_s, failed.steady_wall_s = p.steady_wall_s, failed.hopf_wall_s = p.hopf_wall_s;
          finish(std::move(failed));
          break;
        }
        // a converged Hopf point that still jumps at the smallest step: a steep or discontinuous part of
        // the boundary (another branch takes over). It solves eq. (19): keep it, say so, go on from it.
        p.reason = "converged; Ubar jumped by " + std::to_string(100 * jump) + "% within the minimum Mach step";
      }
      p.inserted = attempt != target;
      good = p;
      have_good = true;
      finish(std::move(p));
      if (attempt == target) break;
      attempt = target;  // the intermediate point is done: on towards the target
    }
    last_done = target;
  }
  return points;
}

std::vector<SweepPoint> by_mach(std::vector<SweepPoint> points) {
  std::stable_sort(points.begin(), points.end(), [](const SweepPoint& a, const SweepPoint& b) { return a.mach < b.mach; });
  return points;
}

}  // namespace hopf
