#pragma once
// MUSCL interpolation of primitive variables to a face, with Van Albada's limiter, per grid direction.
// Stencil w0, w1 | w2, w3 along the direction (the face lies between w1 and w2):
//   s = (2 d- d+ + eps) / (d-^2 + d+^2 + eps)              (Van Albada; smooth, so differentiable)
//   L = w1 + s/4 [(1 - kappa s) d- + (1 + kappa s) d+],   d- = w1 - w0, d+ = w2 - w1
//   R = w2 - s/4 [(1 - kappa s) d+ + (1 + kappa s) d-],   d- = w2 - w1, d+ = w3 - w2
// A reconstructed state with non-positive density or pressure falls back to the cell value.
// Limiter switch (switch_theta > 0; docs/validation.md s15): the limiter acts only where the pressure
// sensor (sensor.hpp) sees a shock, s -> 1 - phi (1 - s) with the face weight
//   phi = g (1 - (1 - psi(p0, p1, p2)) (1 - psi(p1, p2, p3)))     (either cell beside the face, gated)
// so that smooth flow is reconstructed by the unlimited kappa scheme (s = 1) and the limiter's
// dissipation and its steep switches (ds/dd ~ 1 / sqrt(eps) where a difference passes zero) are left out there.
#include <array>

#include "src/physics/sensor.hpp"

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
  double switch_theta = 0.0;  // limiter switch: its pressure sensor's threshold; 0: the limiter acts everywhere
  double switch_mach = 0.0;   // the switch's Mach gate (sensor.hpp); 0: none
  bool first_order = false;
};

// The per-variable smoothing constants of a face of length S.
inline Prim<double> limiter_eps(const MusclParams& m, const Prim<double>& inf, double S) {
  if (m.limiter_k <= 0.0) return {m.eps, m.eps, m.eps, m.eps};
  const double h = m.limiter_k * S, h3 = h * h * h, q2 = inf[1] * inf[1] + inf[2] * inf[2];
  return {h3 * inf[0] * inf[0], h3 * q2, h3 * q2, h3 * inf[3] * inf[3]};
}

// The limiter switch's face weight phi (1: Van Albada as it is; 0: unlimited) from the stencil's states.
template <class T>
T limiter_weight(const std::array<Prim<T>, 4>& q, const MusclParams& m, double gamma) {
  if (m.switch_theta <= 0.0) return T(1.0);
  const T a = pressure_sensor(q[0][3], q[1][3], q[2][3], m.switch_theta);
  const T b = pressure_sensor(q[1][3], q[2][3], q[3][3], m.switch_theta);
  return mach_gate(q, gamma, m.switch_mach) * (1.0 - (1.0 - a) * (1.0 - b));
}

// phi: the limiter switch's weight, nullptr without a switch (s as it is, to the bit).
template <class T>
T van_albada_increment(const T& dm, const T& dp, double kappa, double eps, const T* phi = nullptr) {
  T s = (2.0 * dm * dp + eps) / (dm * dm + dp * dp + eps);
  if (phi) s = 1.0 - *phi * (1.0 - s);
  return 0.25 * s * ((1.0 - kappa * s) * dm + (1.0 + kappa * s) * dp);
}

// phi: the limiter switch's weight (limiter_weight; 1 without a switch).
template <class T>
void muscl_face(const Prim<T>& w0, const Prim<T>& w1, const Prim<T>& w2, const Prim<T>& w3, const MusclParams& m,
                const Prim<double>& eps, Prim<T>& L, Prim<T>& R, const T& phi = T(1.0)) {
  L = w1;
  R = w2;
  if (m.first_order) return;
  Prim<T> l, r;
  const T* w = m.switch_theta > 0.0 ? &phi : nullptr;
  for (int k = 0; k < 4; ++k) {
    l[k] = w1[k] + van_albada_increment(w1[k] - w0[k], w2[k] - w1[k], m.kappa, eps[k], w);
    r[k] = w2[k] - van_albada_increment(w3[k] - w2[k], w2[k] - w1[k], m.kappa, eps[k], w);
  }
  if (l[0] > 0.0 && l[3] > 0.0) L = l;
  if (r[0] > 0.0 && r[3] > 0.0) R = r;
}

}  // namespace hopf
