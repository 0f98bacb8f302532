#pragma once
// The smooth switches shared by the shock dissipation (shock_dissipation.hpp) and the limiter switch
// (muscl.hpp), each C-infinity so that the exact Jacobian, the Hopf system and l1 keep their derivatives:
//   psi(p_a, p_b, p_c) = r^2 / (r^2 + theta^2),  r = (p_c - 2 p_b + p_a) / (p_c + 2 p_b + p_a)
//     (the pressure's normalised second difference: about 1 at a shock, ~ (r / theta)^2 in smooth flow)
//   g = 1 - prod_k 1 / (1 + (M_k / M_on)^40)   (Mach gate over the stencil cells; 1 when M_on = 0)
//     (g = 0.009 / 0.31 / 0.69 / 0.985 for a cell at M / M_on = 0.89 / 0.98 / 1.02 / 1.11; 1e-7 at 0.67)
#include <array>
#include <cmath>

#include "src/physics/gas.hpp"

namespace hopf {

template <class T>
T pressure_sensor(const T& a, const T& b, const T& c, double theta) {
  const T r = (c - 2.0 * b + a) / (c + 2.0 * b + a);
  return r * r / (r * r + theta * theta);
}

template <class T>
T mach_gate(const std::array<Prim<T>, 4>& q, double gamma, double mach_on) {
  if (mach_on <= 0.0) return T(1.0);
  T off = T(1.0);
  for (const Prim<T>& x : q) {
    const T z = (x[1] * x[1] + x[2] * x[2]) * x[0] / (gamma * x[3] * mach_on * mach_on);  // (M / mach_on)^2
    const T z4 = (z * z) * (z * z), z16 = (z4 * z4) * (z4 * z4);
    off = off / (1.0 + z16 * z4);
  }
  return 1.0 - off;
}

}  // namespace hopf
