#pragma once
// The Hopf (flutter) point at one Mach number: the start (hopf_start), then Newton on R_A (eq. 26-28).
#include <string>

#include "src/flutter/model.hpp"
#include "src/hopf/hopf_solver.hpp"

namespace hopf {

struct HopfPoint {
  HopfState state;      // Ubar = state.mu, omega, the eigenvector P1 + i P2 (A layout)
  HopfResult newton;    // convergence, history
  PowerResult power;    // the inverse power start
  double power_wall_s = 0;
  double equilibrium_wall_s = 0;  // the general system: rebuilding the linearisation about each iterate
  bool converged() const { return newton.converged; }
  double omega_over_omega_alpha() const { return state.omega * state.mu / 2.0; }
};

// One progress line per Newton step (rank 0 prints).
void print_hopf_step(const HopfStep& h);

// progress: the start's and each Newton step's line on rank 0. Collective.
HopfPoint solve_point(CoupledModel& m, bool progress = true);

// A global-order vector (4 per cell, then `tail` structural numbers) from coarse to the grid with twice its
// cells each way (blocks/prolong.hpp), on rank 0.
std::vector<double> prolong_global(const Layout& coarse, const Layout& fine, const std::vector<double>& g, size_t tail);

// Grid sequencing (hopf.sequenced): levels[0] is the coarsest grid, each next one has twice the cells
// each way (the one before is every second point of it), the last is the grid wanted. The Hopf point is
// solved on levels[0] with its own start and inverse power; on each finer level the steady solve starts
// from the prolonged steady state (blocks/prolong.hpp) and Newton from the prolonged mode, Ubar and
// omega: no inverse power there. Where the equilibrium moves with Ubar (the general system: at incidence, a
// cambered section) the finer level's static equilibrium is solved at the coarser point's Ubar, from its
// prolonged flow and its deflection, and Newton runs on the general system. Where a level's point does not
// converge, the next starts as solve_point does. Collective.
struct SequencedPoint {
  CoupledModel model;          // on the last level
  HopfPoint point;             // on the last level
  std::vector<double> ubar;    // per level, coarsest first
  double coarse_wall_s = 0;    // the coarser levels' models and points
  bool sequenced = false;      // the last level started from the one before
  // Where the last level's point lies far from the one before (Ubar or omega more than kSequenceJump apart,
  // relative), a line saying so (also printed), else empty. From coarse on the grids' points differ by 1e-4 to
  // 3e-2 (light case, M 0.5 to 0.92); more is a grid too coarse for the flow (very coarse to coarse at M 0.9:
  // +30%) or a mode switch (xxfine's Newton from xfine's point at M 0.9 went to Ubar 3.245, omega 0.347 from
  // 2.842, 0.553: bench/README.md).
  std::string jump;
};
constexpr double kSequenceJump = 0.05;
SequencedPoint solve_point_sequenced(const ModelParams& p, const std::vector<std::shared_ptr<const Layout>>& levels,
                                     const Comm& comm, bool progress = true);

}  // namespace hopf
