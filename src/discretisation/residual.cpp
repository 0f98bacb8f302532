// The residual R(w) (eq. 6: dw/dt = R), the far-field vortex correction and the local time steps.
#include "src/discretisation/face_kernel.hpp"

#include <cmath>
#include <stdexcept>

namespace hopf {

template double Euler::wall_pressure(const WallFace&, const Cons<double>&, const Cons<double>&) const;
template Dual<8> Euler::wall_pressure(const WallFace&, const Cons<Dual<8>>&, const Cons<Dual<8>>&) const;

void Euler::set_farfield_circulation(double CL) {
  const Prim<double>& inf = cfg_.inf;
  const double U = std::hypot(inf[1], inf[2]), alpha = std::atan2(inf[2], inf[1]), g = cfg_.gamma;
  const double a2inf = g * inf[3] / inf[0], M2 = U * U / a2inf, beta = std::sqrt(1.0 - M2);
  const double Gamma = 0.5 * U * CL;  // Kutta-Joukowski: C_l = 2 Gamma / (U c)
  for (size_t n = 0; n < faces_.size(); ++n) {
    const Face& f = faces_[n];
    const double dx = f.mx - cfg_.vortex_x, dy = f.my - cfg_.vortex_y, r = std::hypot(dx, dy), th = std::atan2(dy, dx);
    const double s = std::sin(th - alpha), k = Gamma * beta / (2.0 * M_PI * r * (1.0 - M2 * s * s));
    const double u = inf[1] + k * std::sin(th), v = inf[2] - k * std::cos(th);
    // same total enthalpy and entropy as the free stream
    const double a2 = a2inf + 0.5 * (g - 1.0) * (U * U - u * u - v * v), ratio = a2 / a2inf;
    face_inf_[n] = {inf[0] * std::pow(ratio, 1.0 / (g - 1.0)), u, v, inf[3] * std::pow(ratio, g / (g - 1.0))};
  }
}

namespace {
double to_double(double x) { return x; }
double to_double(const Quad& x) { return x.to_double(); }
}  // namespace

// T = double, or Quad for the extended-precision residual of the final Newton polish.
template <class T>
void Euler::residual_as(const Field& w, Field& R) const {
  std::fill(R.data(), R.data() + R.slots() * 4, 0.0);
  const double* W = w.data();
  std::vector<Cons<T>> F(faces_.size());
  for (size_t n = 0; n < faces_.size(); ++n) {
    const Face& f = faces_[n];
    if (f.left < 0 && f.right < 0) continue;
    std::array<Cons<T>, 4> st;
    for (int p = 0; p < 4; ++p)
      for (int v = 0; v < 4; ++v) st[p][v] = W[f.slot[p] * 4 + v];
    F[n] = face_flux(f, st);
  }
  // dw/dt = -(1/vol) sum of outward fluxes; the low faces' normals point into the cell
  for (size_t c = 0; c < cell_faces_.size(); ++c) {
    const auto& cf = cell_faces_[c];
    double* r = R.data() + cell_slot_[c] * 4;
    for (int v = 0; v < 4; ++v) r[v] = to_double(((F[cf[0]][v] - F[cf[1]][v]) + (F[cf[2]][v] - F[cf[3]][v])) / T(volume_[c]));
  }
}

void Euler::residual(const Field& w, Field& R, bool extended) const {
  if (extended) residual_as<Quad>(w, R);
  else residual_as<double>(w, R);
  // the test hook (FaultInjection): a NaN from the call-th residual on, or an exception at it
  if (fault_.rank == comm_.rank() && ++residual_calls_ >= fault_.call && !cell_slot_.empty()) {
    if (fault_.throw_instead) throw std::runtime_error("injected fault in the residual (HOPF_INJECT_THROW)");
    R.data()[cell_slot_[0] * 4] = std::nan("");
  }
}

void Euler::local_timestep(const Field& w, double cfl, std::vector<double>& dt) const {
  std::vector<double> lam(cell_slot_.size(), 0.0);
  const double* W = w.data();
  for (const Face& f : faces_)
    for (int c : {f.left, f.right}) {
      if (c < 0) continue;
      Cons<double> u;
      for (int v = 0; v < 4; ++v) u[v] = W[cell_slot_[c] * 4 + v];
      const Prim<double> q = to_prim(u, cfg_.gamma);
      lam[c] += (std::abs(q[1] * f.nx + q[2] * f.ny - f.wn) + sound_speed(q, cfg_.gamma)) * f.S;
    }
  dt.resize(cell_slot_.size());
  for (size_t c = 0; c < dt.size(); ++c) dt[c] = cfl * volume_[c] / lam[c];
}

}  // namespace hopf
