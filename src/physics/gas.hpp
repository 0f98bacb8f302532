#pragma once
// Ideal-gas state relations, templated on the scalar (double or Dual<N>).
// Non-dimensionalisation: rho_inf = 1, |u_inf| = 1 (so time is U_inf t / c, the time of eq. 8, with no
// conversion at the coupling), p_inf = 1 / (gamma M^2), chord = 1.
#include <array>
#include <cmath>

namespace hopf {

template <class T> using Cons = std::array<T, 4>;  // rho, rho u, rho v, rho E
template <class T> using Prim = std::array<T, 4>;  // rho, u, v, p

template <class T>
Prim<T> to_prim(const Cons<T>& w, double gamma) {
  const T rho = w[0], u = w[1] / rho, v = w[2] / rho;
  return {rho, u, v, (gamma - 1.0) * (w[3] - 0.5 * rho * (u * u + v * v))};
}

template <class T>
Cons<T> to_cons(const Prim<T>& q, double gamma) {
  return {q[0], q[0] * q[1], q[0] * q[2], q[3] / (gamma - 1.0) + 0.5 * q[0] * (q[1] * q[1] + q[2] * q[2])};
}

template <class T>
T sound_speed(const Prim<T>& q, double gamma) {
  using std::sqrt;
  return sqrt(gamma * q[3] / q[0]);
}

// Free stream at Mach M and incidence alpha (radians) in the scales above.
inline Prim<double> freestream(double mach, double alpha, double gamma) {
  return {1.0, std::cos(alpha), std::sin(alpha), 1.0 / (gamma * mach * mach)};
}

}  // namespace hopf
