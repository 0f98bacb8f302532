#pragma once
// Boundary states as functions of the interior state (so Jacobians see through them).
// n is the unit normal of the boundary face pointing OUT of the flow domain, wn the face's normal
// speed along n. N: the geometry's number type (double, or Dual<N> for derivatives along a grid motion).
#include <cmath>

#include "src/physics/gas.hpp"

namespace hopf {

// Slip wall moving with the grid: the velocity relative to the wall is mirrored in its normal.
template <class T, class N = double>
Prim<T> wall_mirror(const Prim<T>& q, const N& nx, const N& ny, const N& wn) {
  const T qn = q[1] * nx + q[2] * ny - wn;
  return {q[0], q[1] - 2.0 * qn * nx, q[2] - 2.0 * qn * ny, q[3]};
}

// Characteristic far field: Riemann invariants q +- 2a/(g-1) from the side they come from, entropy
// and tangential velocity from upstream; supersonic faces take everything from upstream. Where the
// normal speed ub is near zero (a face along the flow, as the C-grid's straight far-field sides) the
// upstream side is blended over |ub| < kFarfieldBand a_inf by a C1 cubic step, instead of switched on
// the sign of ub: a switch there toggles between Newton steps and stalls the steady residual (coarse
// grid, M = 0.95, kappa = 1/3: |R| stuck 5.75 orders down in the corner cell of the far field and the
// outflow). Outside the band the condition is the plain switch.
constexpr double kFarfieldBand = 0.02;

template <class T, class N = double>
Prim<T> farfield_state(const Prim<T>& qi, const Prim<double>& inf, const N& nx, const N& ny, const N& wn, double g) {
  using std::abs;
  using std::pow;
  using std::sqrt;
  const T ui = qi[1] * nx + qi[2] * ny - wn, ai = sqrt(g * qi[3] / qi[0]);
  const N uo = inf[1] * nx + inf[2] * ny - wn;
  const double ao = std::sqrt(g * inf[3] / inf[0]);
  if (abs(uo) >= ao) {
    if (uo < 0.0) return {T(inf[0]), T(inf[1]), T(inf[2]), T(inf[3])};
    return qi;
  }
  const T Rp = ui + 2.0 * ai / (g - 1.0);
  const N Rm = uo - 2.0 * ao / (g - 1.0);
  const T ub = 0.5 * (Rp + Rm), ab = 0.25 * (g - 1.0) * (Rp - Rm);
  // theta: the weight of the interior (outflow) side, 1 for ub > band, 0 for ub < -band
  const T x = ub / (kFarfieldBand * ao);
  T theta = x >= 1.0 ? T(1.0) : x <= -1.0 ? T(0.0) : 0.5 + 0.75 * x - 0.25 * x * x * x;
  const double s_inf = inf[3] / std::pow(inf[0], g);
  const N un_inf = inf[1] * nx + inf[2] * ny;
  const T s_in = qi[3] / pow(qi[0], g), un_in = qi[1] * nx + qi[2] * ny;
  const T s = theta * s_in + (1.0 - theta) * s_inf;  // entropy p / rho^g
  const T ut_x = theta * (qi[1] - un_in * nx) + (1.0 - theta) * (inf[1] - un_inf * nx);  // tangential velocity
  const T ut_y = theta * (qi[2] - un_in * ny) + (1.0 - theta) * (inf[2] - un_inf * ny);
  const T rho = pow(ab * ab / (g * s), 1.0 / (g - 1.0));
  const T p = rho * ab * ab / g, unb = ub + wn;
  return {rho, ut_x + unb * nx, ut_y + unb * ny, p};
}

}  // namespace hopf
