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
  double kappa = 0.0;  // 0: Fromm; 1/3: third-order upwind-biased
  double eps = 1e-6;   // Van Albada's smoothing constant
  bool first_order = false;
};

template <class T>
T van_albada_increment(const T& dm, const T& dp, const MusclParams& m) {
  const T s = (2.0 * dm * dp + m.eps) / (dm * dm + dp * dp + m.eps);
  return 0.25 * s * ((1.0 - m.kappa * s) * dm + (1.0 + m.kappa * s) * dp);
}

template <class T>
void muscl_face(const Prim<T>& w0, const Prim<T>& w1, const Prim<T>& w2, const Prim<T>& w3, const MusclParams& m,
                Prim<T>& L, Prim<T>& R) {
  L = w1;
  R = w2;
  if (m.first_order) return;
  Prim<T> l, r;
  for (int k = 0; k < 4; ++k) {
    l[k] = w1[k] + van_albada_increment(w1[k] - w0[k], w2[k] - w1[k], m);
    r[k] = w2[k] - van_albada_increment(w3[k] - w2[k], w2[k] - w1[k], m);
  }
  if (l[0] > 0.0 && l[3] > 0.0) L = l;
  if (r[0] > 0.0 && r[3] > 0.0) R = r;
}

}  // namespace hopf
