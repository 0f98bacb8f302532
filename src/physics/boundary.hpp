#pragma once
// Boundary states as functions of the interior state (so Jacobians see through them).
// n is the unit normal of the boundary face pointing OUT of the flow domain, wn the face's normal
// speed along n.
#include <cmath>

#include "src/physics/gas.hpp"

namespace hopf {

// Slip wall moving with the grid: the velocity relative to the wall is mirrored in its normal.
template <class T>
Prim<T> wall_mirror(const Prim<T>& q, double nx, double ny, double wn) {
  const T qn = q[1] * nx + q[2] * ny - wn;
  return {q[0], q[1] - 2.0 * qn * nx, q[2] - 2.0 * qn * ny, q[3]};
}

// Characteristic far field: Riemann invariants q +- 2a/(g-1) from the side they come from, entropy
// and tangential velocity from upstream; supersonic faces take everything from upstream.
template <class T>
Prim<T> farfield_state(const Prim<T>& qi, const Prim<double>& inf, double nx, double ny, double wn, double g) {
  using std::pow;
  using std::sqrt;
  const T ui = qi[1] * nx + qi[2] * ny - wn, ai = sqrt(g * qi[3] / qi[0]);
  const double uo = inf[1] * nx + inf[2] * ny - wn, ao = std::sqrt(g * inf[3] / inf[0]);
  if (std::abs(uo) >= ao) {
    if (uo < 0.0) return {T(inf[0]), T(inf[1]), T(inf[2]), T(inf[3])};
    return qi;
  }
  const T Rp = ui + 2.0 * ai / (g - 1.0);
  const double Rm = uo - 2.0 * ao / (g - 1.0);
  const T ub = 0.5 * (Rp + Rm), ab = 0.25 * (g - 1.0) * (Rp - Rm);
  T s, ut_x, ut_y;  // entropy p / rho^g and tangential velocity, from upstream
  if (ub < 0.0) {
    s = T(inf[3] / std::pow(inf[0], g));
    const double un = inf[1] * nx + inf[2] * ny;
    ut_x = T(inf[1] - un * nx), ut_y = T(inf[2] - un * ny);
  } else {
    s = qi[3] / pow(qi[0], g);
    const T un = qi[1] * nx + qi[2] * ny;
    ut_x = qi[1] - un * nx, ut_y = qi[2] - un * ny;
  }
  const T rho = pow(ab * ab / (g * s), 1.0 / (g - 1.0));
  const T p = rho * ab * ab / g, unb = ub + wn;
  return {rho, ut_x + unb * nx, ut_y + unb * ny, p};
}

}  // namespace hopf
