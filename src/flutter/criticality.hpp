#pragma once
// Criticality of the airfoil's Hopf point: the first Lyapunov coefficient l1 (src/flutter/lyapunov.hpp)
// of the coupled Euler / pitch-plunge residual R(w_f, w_s, Ubar) (eq. 11-13, the grid moved by eq. 9-10,
// the cubic pitch spring of structure.k_alpha3 included), the transversality Re(d lambda / d Ubar) and
// the first-order limit-cycle amplitudes of pitch and plunge.
#include <memory>
#include <string>

#include "src/flutter/lyapunov.hpp"
#include "src/flutter/model.hpp"

namespace hopf {

struct Criticality {
  Lyapunov lyapunov;
  double pitch_amplitude_coefficient = 0;   // pitch amplitude (rad) / sqrt(|Ubar - Ubar*|)
  double plunge_amplitude_coefficient = 0;  // plunge amplitude (h / c) / sqrt(|Ubar - Ubar*|)
  double wall_s = 0;
};

// The coupled residual about the model's equilibrium at ubar as l1 sees it (global layout on rank 0:
// fluid cells then the structure), its difference step hopf.lyapunov_step.
std::unique_ptr<HopfNonlinearity> airfoil_nonlinearity(CoupledModel& m, double ubar);

// At the Hopf point (ubar, omega) of m (its steady state the equilibrium). Same result on every rank.
// Throws hopf::Error when an eigenpair or a solve fails. Collective.
Criticality criticality(CoupledModel& m, double ubar, double omega);

}  // namespace hopf
