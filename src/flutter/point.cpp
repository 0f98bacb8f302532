#include "src/flutter/point.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "blocks/error.hpp"
#include "blocks/prolong.hpp"
#include "src/flutter/equilibrium.hpp"
#include "src/flutter/start.hpp"

namespace hopf {

void print_hopf_step(const HopfStep& h) {
  std::printf("  newton %3d  |R_A| %10.4e  Ubar %.10f  omega %.10f  krylov %4d (%.1e)  %7.2f s%s\n", h.iteration,
              h.residual, h.mu, h.omega, h.linear_iterations, h.linear_residual, h.wall_s,
              h.attempt > 1 || h.relaxation < 1
                  ? ("  psi " + std::to_string(h.relaxation) + (h.attempt > 1 ? " (retry)" : "")).c_str()
                  : "");
  std::fflush(stdout);
}

namespace {

// Newton from p.state (its start) on the model's system: the reduced one (eq. 19) where the equilibrium does not
// move with Ubar, else the general one, whose equilibrium's static margin is then checked.
void newton_point(CoupledModel& m, HopfPoint& p, const HopfParams& hp, bool say) {
  const HopfMonitor monitor = [&](const HopfStep& h) {
    if (say) print_hopf_step(h);
  };
  if (m.symmetric) {
    p.newton = solve_hopf(*m.problem, p.state, hp, monitor);
    return;
  }
  if (say) std::printf("general Hopf system (the equilibrium's unknowns too): from Ubar = %.8g\n", p.state.mu);
  MovingEquilibrium eq(m);
  p.newton = solve_hopf_general(eq, p.state, hp, monitor);
  if (p.newton.converged) {
    m.equilibrium_ubar = p.state.mu;
    const double margin = equilibrium_margin(m, p.state.mu);  // is the equilibrium statically stable?
    if (say && margin <= 0)
      std::printf("warning: the equilibrium at this Hopf point is statically unstable (static margin %.4g): past static "
                  "divergence, or on a branch the section does not reach from rest\n", margin);
  }
  p.equilibrium_wall_s = eq.rebuild_wall_s();
}

}  // namespace

HopfPoint solve_point(CoupledModel& m, bool progress) {
  HopfPoint p;
  const auto t0 = std::chrono::steady_clock::now();
  p.state = hopf_start(m, &p.power, progress);  // about the model's equilibrium (at the start's Ubar)
  p.power_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  newton_point(m, p, m.params.hopf, progress && m.comm().root());
  return p;
}

namespace {

// Test hook (fault injection): HOPF_FAIL_SEQUENCED_LEVEL=N makes the build of the N-th grid's model from the
// prolonged start fail, as a failed steady or static solve there would, so that the paths leaving it out are tested.
bool fail_injected(size_t level) {
  const char* k = std::getenv("HOPF_FAIL_SEQUENCED_LEVEL");
  return k && std::atoi(k) == int(level) + 1;
}

}  // namespace

std::vector<double> prolong_global(const Layout& coarse, const Layout& fine, const std::vector<double>& g, size_t tail) {
  const size_t nc = size_t(4) * coarse.cells();
  std::vector<double> out = prolong_cells(coarse.blocks(), fine.blocks(), {g.begin(), g.begin() + nc}, 4);
  out.insert(out.end(), g.begin() + nc, g.begin() + nc + tail);
  return out;
}

SequencedPoint solve_point_sequenced(const ModelParams& p, const std::vector<std::shared_ptr<const Layout>>& levels,
                                     const Comm& comm, bool progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool say = progress && comm.root();
  SequencedPoint s;
  std::vector<double> w0, P1, P2;  // the last converged level's, prolonged to the next (rank 0)
  EquilibriumStart eq;             // and its equilibrium's Ubar and structure (w_s0 = 0 where symmetric)
  for (size_t l = 0; l < levels.size(); ++l) {
    const bool last = l + 1 == levels.size();
    if (say) std::printf("grid sequencing: level %zu of %zu, %d cells%s\n", l + 1, levels.size(), levels[l]->cells(),
                         s.sequenced ? " (from the prolonged point)" : "");
    ModelParams pl = p;  // a coarser grid's point is only the next one's start
    pl.hopf.start_only = !last;
    // Where the equilibrium moves with Ubar (at incidence, a cambered section) the finer grid's is solved at the
    // coarser point's Ubar, from its prolonged flow and its deflection. A model that cannot be built (a steady or
    // static solve that fails, alike on every rank) is left out on a coarser level (the next starts afresh) and
    // built again without the prolonged start on the last; only the last level's own failure is the point's.
    CoupledModel m;
    try {
      if (s.sequenced && fail_injected(l)) throw SolveError("HOPF_FAIL_SEQUENCED_LEVEL: the model's build from the prolonged start fails");
      m = s.sequenced ? build_model(pl, levels[l], comm, progress, &w0, eq) : build_model(pl, levels[l], comm, progress);
    } catch (const SolveError& e) {
      if (last && !s.sequenced) throw;
      if (say) std::printf("grid sequencing: level %zu: %s; %s\n", l + 1, e.what(), last ? "again without the prolonged start" : "the next level starts afresh");
      s.sequenced = false;
      if (!last) {
        s.ubar.push_back(NAN);
        continue;
      }
      m = build_model(pl, levels[l], comm, progress);
    }
    HopfPoint pt;
    if (s.sequenced) {
      pt.state.P1 = m.scatter(P1), pt.state.P2 = m.scatter(P2);
      pt.state.mu = s.ubar.back(), pt.state.omega = s.point.state.omega;
      newton_point(m, pt, pl.hopf, say);
    } else {
      pt = solve_point(m, progress);
    }
    s.ubar.push_back(pt.state.mu);
    if (last) {
      const double du = s.sequenced ? pt.state.mu / s.point.state.mu - 1 : 0, dw = s.sequenced ? pt.state.omega / s.point.state.omega - 1 : 0;
      if (pt.converged() && (std::abs(du) > kSequenceJump || std::abs(dw) > kSequenceJump)) {
        char why[320];
        std::snprintf(why, sizeof why,
                      "the point (Ubar %.8g, omega %.8g) lies %+.1f%% / %+.1f%% from the coarser grid's (%.8g, %.8g): the "
                      "grids disagree that much here, or Newton went to another mode's crossing (hopf spectrum tells)",
                      pt.state.mu, pt.state.omega, 100 * du, 100 * dw, s.point.state.mu, s.point.state.omega);
        s.jump = why;
        if (say) std::printf("grid sequencing: warning: %s\n", why);
      }
      s.model = std::move(m), s.point = std::move(pt);
      break;
    }
    s.sequenced = pt.converged();
    if (s.sequenced) {
      const std::vector<double> g0 = m.gather_w0(), g1 = m.gather(pt.state.P1), g2 = m.gather(pt.state.P2);
      if (comm.root())
        w0 = prolong_global(*levels[l], *levels[l + 1], g0, 0), P1 = prolong_global(*levels[l], *levels[l + 1], g1, 4),
        P2 = prolong_global(*levels[l], *levels[l + 1], g2, 4);
      eq.ubar = pt.state.mu, eq.ws = m.ws0;  // the equilibrium at this level's point (w_s0 = 0 where symmetric)
    } else if (say) {
      std::printf("grid sequencing: level %zu did not converge (%s); the next starts afresh\n", l + 1, pt.newton.reason.c_str());
    }
    s.point = std::move(pt);  // its omega starts the next level
    s.coarse_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return s;
}

}  // namespace hopf
