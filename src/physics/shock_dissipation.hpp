#pragma once
// Shock dissipation: a second-difference dissipative flux switched on by a smooth pressure sensor, added
// to the upwind (MUSCL + Osher) flux of an interior face, so that a captured shock is spread over
// several cells and its discrete profile moves smoothly with its position in the cells (with the
// limiter alone the shock's linearised response, dCL/dalpha and the flutter speed, jumps each time the
// shock crosses a cell: docs/validation.md s15, "Why the transonic boundary is a sawtooth").
// In the spirit of Jameson, Schmidt & Turkel's second-difference term, with every switch smooth
// (C-infinity), so the exact Jacobian, the Hopf system and the Lyapunov coefficient keep working:
//   r_i   = (p_{i+1} - 2 p_i + p_{i-1}) / (p_{i+1} + 2 p_i + p_{i-1})      (the pressure's second difference)
//   psi_i = r_i^2 / (r_i^2 + theta^2)                                     (about 1 at a shock, ~ (r/theta)^2 in smooth flow)
//   lambda = c + sqrt(q_n^2 + (c / 10)^2)                                   (the face's spectral radius, smoothed)
//   g     = 1 - prod_k 1 / (1 + (M_k / M_on)^40)                         (Mach gate over the 4 stencil cells)
//   F_d   = -k2 g (psi_1 + psi_2) / 2 lambda (w_2 - w_1)                  (per unit face length)
// along the grid direction of the face (stencil p0, p1 | p2, p3 as MUSCL's). The gate keeps the term off in
// subsonic flow, where the pressure sensor would still act at the stagnation point (g = 0.009 / 0.31 / 0.69 / 0.985
// for a cell at M / M_on = 0.89 / 0.98 / 1.02 / 1.11; 1e-7 at 0.67). Off by default (M_on = 0): an experiment,
// docs/validation.md s15. A uniform flow carries none:
// free-stream preservation holds; the flux is antisymmetric in the two cells: conservative.
#include <array>

#include "src/physics/gas.hpp"

namespace hopf {

struct ShockDissipationParams {
  double k2 = 0.0;      // coefficient; 0: none (the paper's scheme)
  double theta = 0.02;  // sensor threshold: psi = 1/2 where the pressure's normalised second difference is theta
  double mach_on = 0.0;  // Mach gate: on where a stencil cell's local Mach number exceeds about this; 0: everywhere
};


// The coefficient (psi_1 + psi_2) / 2 lambda of the face between q1 and q2 (k2 left out).
template <class T, class N>
T shock_dissipation_coefficient(const std::array<Prim<T>, 4>& q, const N& nx, const N& ny, const N& wn, double gamma,
                                double theta, double mach_on = 0.0) {
  using std::sqrt;
  auto psi = [theta](const T& a, const T& b, const T& c) {
    const T r = (c - 2.0 * b + a) / (c + 2.0 * b + a);
    return r * r / (r * r + theta * theta);
  };
  const T s = 0.5 * (psi(q[0][3], q[1][3], q[2][3]) + psi(q[1][3], q[2][3], q[3][3]));
  const T qn = 0.5 * ((q[1][1] + q[2][1]) * nx + (q[1][2] + q[2][2]) * ny) - wn;
  const T c = 0.5 * (sqrt(gamma * q[1][3] / q[1][0]) + sqrt(gamma * q[2][3] / q[2][0]));
  T gate = T(1.0);
  if (mach_on > 0.0) {  // 1 - prod_k 1 / (1 + (M_k / mach_on)^40): on where any stencil cell is near sonic or above
    T off = T(1.0);
    for (const Prim<T>& x : q) {
      const T z = (x[1] * x[1] + x[2] * x[2]) * x[0] / (gamma * x[3] * mach_on * mach_on);  // (M / mach_on)^2
      const T z4 = (z * z) * (z * z), z16 = (z4 * z4) * (z4 * z4);
      off = off / (1.0 + z16 * z4);
    }
    gate = 1.0 - off;
  }
  return gate * s * (c + sqrt(qn * qn + 0.01 * c * c));
}

}  // namespace hopf
