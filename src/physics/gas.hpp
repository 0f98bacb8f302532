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

// A state of the flow at Mach m_from in the scales of Mach m_to (p_inf = 1 / (gamma M^2) changes, rho_inf
// and |u_inf| do not): the pressure shifted by p_inf's change (the pressure coefficient kept), the
// velocity kept, the density such that the entropy relative to the free stream's is kept; the free
// stream goes to the free stream. Where the shift would leave under a tenth of the pressure, the
// pressure is scaled by p_inf's ratio instead (the density then kept). The start of a steady solve from
// a solution at a nearby Mach number: taken as it is, that solution carries the old p_inf everywhere,
// an O(1) mismatch with the far field that pseudo-time marching removes slowly.
inline Cons<double> rebase_mach(const Cons<double>& w, double m_from, double m_to, double gamma) {
  const double pinf_from = 1.0 / (gamma * m_from * m_from), pinf_to = 1.0 / (gamma * m_to * m_to);
  Prim<double> q = to_prim(w, gamma);
  const double p = q[3], shifted = p + (pinf_to - pinf_from);
  if (shifted >= 0.1 * p) {
    q[0] *= std::pow((shifted / p) * (pinf_from / pinf_to), 1.0 / gamma);
    q[3] = shifted;
  } else {
    q[3] = p * (pinf_to / pinf_from);
  }
  return to_cons(q, gamma);
}

}  // namespace hopf
