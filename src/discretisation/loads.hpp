#pragma once
// Aerodynamic loads from the wall pressures p_w = Euler::wall_pressure: the pressure of the scheme's
// slip-wall flux (a function of the two cells beside each wall face, as the paper's section IV asks),
// so the loads are the momentum the residual takes from the fluid. (The paper's linear extrapolation
// (3 p_0 - p_1) / 2 carried a spurious drag of ~40 counts in subsonic flow here: README.)
// C_l = L / (1/2 rho U^2 c) normal to the free stream, positive up; C_d along it;
// C_m about the elastic axis (x_ea, y_ea), nose-up positive (DESIGN.md s1). rho = U = c = 1 here.
#include <vector>

#include "src/discretisation/euler.hpp"

namespace hopf {

struct Loads {
  double CL = 0, CD = 0, CM = 0;
};

struct WallPoint {
  double x, y, cp;
  int global_face;  // for ordering round the airfoil
};

// Sums over all ranks. alpha_inf: free-stream direction (radians); (x_ea, y_ea): the moment axis.
Loads compute_loads(const Euler& E, const Field& w, double alpha_inf, double x_ea, double y_ea);

// C_p = (p_w - p_inf) / (1/2 rho U^2) at every wall face midpoint, gathered on rank 0 (empty elsewhere),
// ordered along the wall from the lower trailing edge round the leading edge to the upper one.
std::vector<WallPoint> wall_cp(const Euler& E, const Field& w);

}  // namespace hopf
