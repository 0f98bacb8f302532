#pragma once
// Osher's approximate Riemann solver in the physical (P-) ordering of the sub-paths (Osher & Solomon
// 1982; Osher & Chakravarthy 1983), written once for a face with unit normal n moving with normal
// speed wn (ALE). The 1D problem is solved in the frame of the face, in the normal velocity
// q = u.n - wn and the tangential velocity r = u.t (t = (-ny, nx)); the flux is then returned to the
// inertial frame: F.n - wn w, whose energy component carries p (u.n) (DESIGN.md s3).
#include "src/physics/gas.hpp"

namespace hopf {

namespace osher_detail {

// 1D flux of (rho, q, r, p): mass, normal momentum, tangential momentum, energy.
template <class T>
std::array<T, 4> flux1d(const T& rho, const T& q, const T& r, const T& p, double g) {
  const T m = rho * q;
  return {m, m * q + p, m * r, q * (p / (g - 1.0) + 0.5 * rho * (q * q + r * r) + p)};
}

template <class T>
void add(std::array<T, 4>& f, const std::array<T, 4>& a, const std::array<T, 4>& b) {  // f += a - b
  for (int k = 0; k < 4; ++k) f[k] += a[k] - b[k];
}

// Sonic band. Along an acoustic path (an isentrope with one Riemann invariant fixed) the flux is a function
// F(mu) of the path's eigenvalue mu, and the path from eigenvalue la to lb contributes
// int_la^lb H(-mu) dF = Phi(lb) - Phi(la), H the step. The band replaces H(-mu) by the weight
// w(mu) = 1 - S(u), u = (mu / eps + 1) / 2, S = 6u^5 - 15u^4 + 10u^3 (1 below -eps, 0 above +eps, C2 at both
// ends), and then, integrating by parts from -eps,
//   Phi(la) = F(la)                                    la <= -eps
//           = w(b) F(b) - int_{-eps}^{b} w'(mu) F(mu) dmu,   b = min(la, eps), otherwise
// (five-point Gauss-Legendre; w' F is smooth), C3 in la where Osher's is C1. f_end: F at la itself.
template <class T, class Fn>
std::array<T, 4> sonic_primitive(const T& la, const T& eps, const std::array<T, 4>& f_end, Fn&& F) {
  if (la <= -eps) return f_end;
  static constexpr double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static constexpr double W[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                  0.2369268850561891};
  const bool inside = la < eps;
  const T b = inside ? la : eps, half = 0.5 * (b + eps);
  std::array<T, 4> out{};
  if (inside) {
    const T u = 0.5 * (b / eps + 1.0), S = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
    for (int k = 0; k < 4; ++k) out[k] = (1.0 - S) * f_end[k];
  }
  for (int i = 0; i < 5; ++i) {
    const T mu = -eps + half * (1.0 + x[i]), u = 0.5 * (mu / eps + 1.0), v = u * (1.0 - u);
    const T dw = -15.0 * v * v / eps;  // w'(mu) = -S'(u) / (2 eps), S' = 30 u^2 (1 - u)^2
    const std::array<T, 4> f = F(mu);
    for (int k = 0; k < 4; ++k) out[k] -= W[i] * half * dw * f[k];
  }
  return out;
}

}  // namespace osher_detail

// Flux through a face per unit length (multiply by the face length): mass, x-momentum,
// y-momentum, energy. L is on the side n points away from. contact_band > 0: the contact path's
// upwinding on the sign of q* is blended over |q*| < contact_band (aL + aR) / 2 by a C1 cubic step
// instead of switched (an experiment: the switch makes the flux C1 but not C2 where q* = 0 at rest;
// docs/validation.md s10); 0, the default, is the switch. N: the face geometry's number type (double;
// Dual<N> for derivatives with respect to the face's normal and speed, Euler::geometry_jvp).
// sonic_band > 0: the acoustic paths' sonic switches smoothed as well (docs/validation.md s15): the
// upwinding step H(-lambda) of a path blended over |lambda| < sonic_band (aL + aR) / 2 (sonic_primitive),
// so that the flux is C3 through a sonic point instead of C1. It is Osher's flux wherever no path's end
// has |lambda| within the band, and consistent (L = R: nothing is added).
template <class T, class N = double>
Cons<T> osher_flux(const Prim<T>& L, const Prim<T>& R, const N& nx, const N& ny, const N& wn, double g,
                   double contact_band = 0.0, double sonic_band = 0.0) {
  using namespace osher_detail;
  using std::pow;
  using std::sqrt;
  const T qL = L[1] * nx + L[2] * ny - wn, rL = -L[1] * ny + L[2] * nx;
  const T qR = R[1] * nx + R[2] * ny - wn, rR = -R[1] * ny + R[2] * nx;
  const T aL = sqrt(g * L[3] / L[0]), aR = sqrt(g * R[3] / R[0]);
  const double z = (g - 1.0) / (2.0 * g), g1 = 2.0 / (g - 1.0);

  // Intermediate states U13, U23: equal pressure and normal velocity (the contact), entropy and the
  // Riemann invariant q + 2a/(g-1) of L carried along the first path, q - 2a/(g-1) of R along the last.
  T num = 0.5 * (g - 1.0) * (qL - qR) + aL + aR;
  if (num < 1e-12) num = T(1e-12);  // vacuum would form: keep the states defined
  const T pz = num / (aL * pow(L[3], -z) + aR * pow(R[3], -z));
  const T ps = pow(pz, 1.0 / z);
  const T a13 = aL * pz * pow(L[3], -z), a23 = aR * pz * pow(R[3], -z);
  const T qs = qL + g1 * (aL - a13);
  const T rho13 = g * ps / (a13 * a13), rho23 = g * ps / (a23 * a23);

  const auto fL = flux1d(L[0], qL, rL, L[3], g), fR = flux1d(R[0], qR, rR, R[3], g);
  const auto f13 = flux1d(rho13, qs, rL, ps, g), f23 = flux1d(rho23, qs, rR, ps, g);
  auto f = fL;  // F = F(L) + integral of A^- dU along L -> U13 -> U23 -> R

  const T band = sonic_band * 0.5 * (aL + aR);
  // path 1, eigenvalue q - a
  const T l1a = qL - aL, l1b = qs - a13;
  if (sonic_band > 0.0) {
    // the state on L's isentrope with q + g1 a = qL + g1 aL and eigenvalue q - a = m
    const T J = qL + g1 * aL;
    auto F1 = [&](const T& m) {
      const T a = (J - m) / (g1 + 1.0), p = L[3] * pow(a / aL, 1.0 / z);
      return flux1d(g * p / (a * a), m + a, rL, p, g);
    };
    if (l1a < band || l1b < band)  // both ends above the band: nothing (Phi(la) = Phi(lb))
      add(f, sonic_primitive(l1b, band, f13, F1), sonic_primitive(l1a, band, fL, F1));
  } else if (l1a <= 0.0 && l1b <= 0.0) add(f, f13, fL);
  else if (l1a < 0.0 || l1b < 0.0) {  // sonic point: q = a with L's invariant and entropy
    const T as = (qL + g1 * aL) / (g1 + 1.0);
    const T pss = L[3] * pow(as / aL, 1.0 / z);
    const auto fs = flux1d(g * pss / (as * as), as, rL, pss, g);
    if (l1a < 0.0) add(f, fs, fL);
    else add(f, f13, fs);
  }
  // path 2, eigenvalue q* (contact)
  if (contact_band > 0.0) {
    const T x = qs / (0.5 * contact_band * (aL + aR));  // weight of the path: 1 for q* < -band, 0 above +band
    const T w = x >= 1.0 ? T(0.0) : x <= -1.0 ? T(1.0) : 0.5 - 0.75 * x + 0.25 * x * x * x;
    for (int k = 0; k < 4; ++k) f[k] += w * (f23[k] - f13[k]);
  } else if (qs < 0.0) {
    add(f, f23, f13);
  }
  // path 3, eigenvalue q + a
  const T l3a = qs + a23, l3b = qR + aR;
  if (sonic_band > 0.0) {
    // the state on R's isentrope with q - g1 a = qR - g1 aR and eigenvalue q + a = m
    const T K = qR - g1 * aR;
    auto F3 = [&](const T& m) {
      const T a = (m - K) / (g1 + 1.0), p = R[3] * pow(a / aR, 1.0 / z);
      return flux1d(g * p / (a * a), m - a, rR, p, g);
    };
    if (l3a < band || l3b < band) add(f, sonic_primitive(l3b, band, fR, F3), sonic_primitive(l3a, band, f23, F3));
  } else if (l3a <= 0.0 && l3b <= 0.0) add(f, fR, f23);
  else if (l3a < 0.0 || l3b < 0.0) {  // sonic point: q = -a with R's invariant and entropy
    const T as = -(qR - g1 * aR) / (g1 + 1.0);
    const T pss = R[3] * pow(as / aR, 1.0 / z);
    const auto fs = flux1d(g * pss / (as * as), -as, rR, pss, g);
    if (l3a < 0.0) add(f, fs, f23);
    else add(f, fR, fs);
  }
  // back to the inertial frame: normal momentum + wn * mass, energy + wn * normal momentum + wn^2/2 mass
  const T Mn = f[1] + wn * f[0];
  const T E = f[3] + wn * f[1] + 0.5 * wn * wn * f[0];
  return {f[0], Mn * nx - f[2] * ny, Mn * ny + f[2] * nx, E};
}

// The exact (physical) flux F(w).n - wn w through the same face, for consistency tests.
template <class T>
Cons<T> physical_flux(const Prim<T>& q, double nx, double ny, double wn, double g) {
  const T un = q[1] * nx + q[2] * ny, qr = un - wn;
  const T rhoE = q[3] / (g - 1.0) + 0.5 * q[0] * (q[1] * q[1] + q[2] * q[2]);
  return {q[0] * qr, q[0] * q[1] * qr + q[3] * nx, q[0] * q[2] * qr + q[3] * ny, rhoE * qr + q[3] * un};
}

}  // namespace hopf
