#pragma once
// A starting estimate of the flutter point from linear quasi-steady thin-airfoil theory with the
// Prandtl-Glauert factor: C_l = 2 pi / beta (alpha - hdot + alphadot (3/4 - x_ea)) (the downwash at the
// three-quarter chord point), lift at the quarter chord, so C_m = (x_ea - 1/4) C_l about the elastic
// axis. With eq. (8) this is a 4 x 4 linear system A_qs(Ubar); its first Hopf point (an eigenvalue pair
// crossing the imaginary axis as Ubar grows) is found by bisection. Theodorsen's lag C(k) is left out
// (C = 1, the k -> 0 limit): a start for the Newton iteration, not a prediction.
#include <Eigen/Dense>

#include "src/structure/structure_model.hpp"

namespace hopf {

Eigen::Matrix4d quasi_steady_A(const StructureModel& S, double mach, double ubar);

struct LinearEstimate {
  bool found = false;
  double ubar = 0, omega = 0;
};
// Scans Ubar in (0.05, 50]; the crossing to 1e-12 relative.
LinearEstimate linear_flutter_estimate(const StructureModel& S, double mach);

}  // namespace hopf
