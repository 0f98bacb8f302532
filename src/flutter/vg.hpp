#pragma once
// Damping diagrams (V-g, V-f): the eigenvalues of the exact coupled Jacobian A(Ubar) (eq. 21) of the
// aeroelastic modes, followed along a list of Ubar values at one Mach number. Each mode's eigenvalue
// at the next Ubar is sought by shift-invert Arnoldi about its value extrapolated from the last two
// (arnoldi.hpp, sparse LU of the gathered A on rank 0), and the eigenpairs found are matched to the modes
// by eigenvector overlap |v_prev^H v| (greedy, largest first), so a mode keeps its identity where two
// frequencies come together. Damping g = 2 Re(lambda) / |Im(lambda)| (the structural damping that
// would put the mode on the axis, with the sign of Re); frequency omega / omega_alpha = Im(lambda) Ubar / 2.
#include <complex>
#include <string>
#include <vector>

#include "src/flutter/model.hpp"

namespace hopf {

struct VgSample {
  double ubar = 0;
  std::complex<double> lambda;  // eigenvalue, Im >= 0
  double overlap = 1;           // |v_prev^H v| with the previous sample's unit eigenvector (1 at the first)
  double pitch_fraction = 0;    // |alpha|^2 / (|h|^2 + |alpha|^2) of the eigenvector: 1 pitch, 0 plunge
  double damping() const { return 2 * lambda.real() / std::abs(lambda.imag()); }
  double frequency_ratio() const { return lambda.imag() * ubar / 2; }  // omega / omega_alpha
};

struct VgMode {
  std::vector<VgSample> samples;  // one per Ubar of the diagram, in its order
};

// Where a mode's real part changes sign between two samples: the zero of the cubic through the four
// samples about the change (two at the ends of the list), omega interpolated the same way.
// At incidence also where the static margin changes sign (mode -1, omega 0: static divergence), by
// linear interpolation of the margin.
struct VgCrossing {
  int mode = 0;
  double ubar = 0, omega = 0;
  bool destabilising = false;  // Re goes from < 0 to > 0 as Ubar grows: a flutter onset
};

struct VgDiagram {
  std::vector<double> ubar;
  std::vector<VgMode> modes;  // modes[0], [1]: the plunge-like and pitch-like structural modes
  std::vector<VgCrossing> crossings;
  // At incidence (the model not symmetric), per Ubar: the static equilibrium's pitch (rad) and margin
  // (StaticResult::margin); empty otherwise.
  std::vector<double> equilibrium_alpha, static_margin;
  double min_overlap = 1;     // over every mode and step: a small value says a step was too large
  int factorisations = 0;     // sparse LUs of A_ff - sigma I made while following (the first Ubar's not counted)
  double wall_s = 0;
};

// The first Ubar's modes: the eigenvalue with the largest structural share among the six nearest
// i omega_h and among the six nearest i omega_alpha (the wind-off frequencies omega_alpha = 2 / Ubar,
// omega_h = omega_r omega_alpha), then (modes > 2) the least stable other oscillating eigenvalues near
// them. ubar: increasing or decreasing, at least 2 values. Same result on every rank; progress: a line
// per Ubar on rank 0. At incidence each Ubar's A is that of its own static equilibrium, each solved from
// the last one's (the branch followed from ubar[0]; a list from low to high Ubar follows the section from
// rest). Throws hopf::Error when Arnoldi or a static solve fails. Collective.
VgDiagram damping_diagram(CoupledModel& m, const std::vector<double>& ubar, int modes = 2, bool progress = true);

// The crossings of the samples' real parts (used by damping_diagram; exposed for tests).
std::vector<VgCrossing> find_crossings(const std::vector<VgMode>& modes);

// "LO:HI:N": N values from LO to HI, evenly spaced (N >= 2, 0 < LO, LO != HI). Throws hopf::Error
// naming `what` and the text.
std::vector<double> parse_range(const std::string& text, const std::string& what);

}  // namespace hopf
