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

}  // namespace osher_detail

// Flux through a face per unit length (multiply by the face length): mass, x-momentum,
// y-momentum, energy. L is on the side n points away from. contact_band > 0: the contact path's
// upwinding on the sign of q* is blended over |q*| < contact_band (aL + aR) / 2 by a C1 cubic step
// instead of switched (an experiment: the switch makes the flux C1 but not C2 where q* = 0 at rest;
// docs/validation.md s10); 0, the default, is the switch. N: the face geometry's number type (double;
// Dual<N> for derivatives with respect to the face's normal and speed, Euler::geometry_jvp).
template <class T, class N = double>
Cons<T> osher_flux(const Prim<T>& L, const Prim<T>& R, const N& nx, const N& ny, const N& wn, double g,
                   double contact_band = 0.0) {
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

  // path 1, eigenvalue q - a
  const T l1a = qL - aL, l1b = qs - a13;
  if (l1a <= 0.0 && l1b <= 0.0) add(f, f13, fL);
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
  if (l3a <= 0.0 && l3b <= 0.0) add(f, fR, f23);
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
