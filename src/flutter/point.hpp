#pragma once
// The Hopf (flutter) point at one Mach number: the start (hopf_start), then Newton on R_A (eq. 26-28).
#include "src/flutter/model.hpp"
#include "src/hopf/hopf_solver.hpp"

namespace hopf {

struct HopfPoint {
  HopfState state;      // Ubar = state.mu, omega, the eigenvector P1 + i P2 (A layout)
  HopfResult newton;    // convergence, history
  PowerResult power;    // the inverse power start
  double power_wall_s = 0;
  bool converged() const { return newton.converged; }
  double omega_over_omega_alpha() const { return state.omega * state.mu / 2.0; }
};

// One progress line per Newton step (rank 0 prints).
void print_hopf_step(const HopfStep& h);

// progress: the start's and each Newton step's line on rank 0. Collective.
HopfPoint solve_point(CoupledModel& m, bool progress = true);

}  // namespace hopf
