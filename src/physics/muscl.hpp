#pragma once
// MUSCL interpolation of primitive variables to a face, with Van Albada's limiter, per grid direction.
// Stencil w0, w1 | w2, w3 along the direction (the face lies between w1 and w2):
//   s = (2 d- d+ + eps) / (d-^2 + d+^2 + eps)              (Van Albada; smooth, so differentiable)
//   L = w1 + s/4 [(1 - kappa s) d- + (1 + kappa s) d+],   d- = w1 - w0, d+ = w2 - w1
//   R = w2 - s/4 [(1 - kappa s) d+ + (1 + kappa s) d-],   d- = w2 - w1, d+ = w3 - w2
// A reconstructed state with non-positive density or pressure falls back to the cell value.
#include "src/physics/gas.hpp"

namespace hopf {

struct MusclParams {
  double kappa = 1.0 / 3.0;  // 1/3: third-order upwind-biased (default); 0: Fromm
  double eps = 1e-6;   // Van Albada's smoothing constant (used as it is when limiter_k = 0)
  // limiter_k > 0: eps = (limiter_k h)^3 q_ref^2 per face and variable (h the face length, q_ref the
  // free stream's density, speed, speed, pressure): smooth extrema are not clipped, while a jump
  // across a cell (d^2 >> h^3) is limited; eps -> 0 with the grid, so the scheme stays second order.
  // 5 (measured, README "Numerics"): on the coarse grid at M = 0.85 the shock gains no overshoot beyond
  // ~1% of its jump (10 gives visible ones); the fixed eps clips the leading-edge suction peak on coarse
  // grids and made the medium-grid steady state at M = 0.9 stall.
  double limiter_k = 5.0;
  bool first_order = false;
};

// The per-variable smoothing constants of a face of length S.
inline Prim<double> limiter_eps(const MusclParams& m, const Prim<double>& inf, double S) {
  if (m.limiter_k <= 0.0) return {m.eps, m.eps, m.eps, m.eps};
  const double h = m.limiter_k * S, h3 = h * h * h, q2 = inf[1] * inf[1] + inf[2] * inf[2];
  return {h3 * inf[0] * inf[0], h3 * q2, h3 * q2, h3 * inf[3] * inf[3]};
}

template <class T>
T van_albada_increment(const T& dm, const T& dp, double kappa, double eps) {
  const T s = (2.0 * dm * dp + eps) / (dm * dm + dp * dp + eps);
  return 0.25 * s * ((1.0 - kappa * s) * dm + (1.0 + kappa * s) * dp);
}

template <class T>
void muscl_face(const Prim<T>& w0, const Prim<T>& w1, const Prim<T>& w2, const Prim<T>& w3, const MusclParams& m,
                const Prim<double>& eps, Prim<T>& L, Prim<T>& R) {
  L = w1;
  R = w2;
  if (m.first_order) return;
  Prim<T> l, r;
  for (int k = 0; k < 4; ++k) {
    l[k] = w1[k] + van_albada_increment(w1[k] - w0[k], w2[k] - w1[k], m.kappa, eps[k]);
    r[k] = w2[k] - van_albada_increment(w3[k] - w2[k], w2[k] - w1[k], m.kappa, eps[k]);
  }
  if (l[0] > 0.0 && l[3] > 0.0) L = l;
  if (r[0] > 0.0 && r[3] > 0.0) R = r;
}

}  // namespace hopf
