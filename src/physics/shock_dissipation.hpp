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
// subsonic flow, where the pressure sensor would still act at the stagnation point (sensor.hpp). Off by default (M_on = 0): an experiment,
// docs/validation.md s15. A uniform flow carries none:
// free-stream preservation holds; the flux is antisymmetric in the two cells: conservative.
#include <array>

#include "src/physics/sensor.hpp"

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
  const T s = 0.5 * (pressure_sensor(q[0][3], q[1][3], q[2][3], theta) + pressure_sensor(q[1][3], q[2][3], q[3][3], theta));
  const T qn = 0.5 * ((q[1][1] + q[2][1]) * nx + (q[1][2] + q[2][2]) * ny) - wn;
  const T c = 0.5 * (sqrt(gamma * q[1][3] / q[1][0]) + sqrt(gamma * q[2][3] / q[2][0]));
  const T gate = mach_gate(q, gamma, mach_on);
  return gate * s * (c + sqrt(qn * qn + 0.01 * c * c));
}

}  // namespace hopf
