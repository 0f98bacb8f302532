#include "src/flutter/equilibrium.hpp"

#include <chrono>

#include "blocks/error.hpp"

namespace hopf {
namespace {

// The structure part of an A-layout vector on every rank.
Eigen::Vector4d structure_of(const Comm& comm, const VectorXd& v, int nf) {
  std::vector<double> s(4, 0.0);
  if (comm.root())
    for (int k = 0; k < 4; ++k) s[k] = v[nf + k];
  comm.broadcast(s);
  return Eigen::Map<Eigen::Vector4d>(s.data());
}

double max_norm(const Comm& comm, const VectorXd& v) { return comm.max(v.size() ? v.lpNorm<Eigen::Infinity>() : 0.0); }

}  // namespace

MovingEquilibrium::MovingEquilibrium(CoupledModel& m) : m_(m) {
  w0_.resize(pb().a_size());
  m_.euler->gather(*m_.w0, w0_.data());
  if (comm().root()) w0_.tail(4) = m_.ws0;
}

void MovingEquilibrium::set_equilibrium(const VectorXd& w0) {
  const auto t0 = std::chrono::steady_clock::now();
  w0_ = w0;
  m_.euler->scatter(w0.data(), *m_.w0);
  m_.ws0 = structure_of(comm(), w0, pb().fluid_size());
  rebuild_problem(m_);
  rebuild_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool MovingEquilibrium::settle(double mu) {
  const auto t0 = std::chrono::steady_clock::now();
  bool ok = true;
  try {
    m_.statics = solve_static(m_, mu, false, false);
    m_.euler->gather(*m_.w0, w0_.data());
    if (comm().root()) w0_.tail(4) = m_.ws0;
  } catch (const SolveError&) {  // every rank throws alike (the static solve's tests are collective)
    ok = false;
  }
  rebuild_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return ok;
}

VectorXd MovingEquilibrium::residual_at(double mu, const VectorXd& d, double t) {
  Euler& E = *m_.euler;
  const int nf = pb().fluid_size();
  Field wf = E.make_field(), Rf = E.make_field();
  const VectorXd w = w0_ + t * d;
  E.scatter(w.data(), wf);
  Eigen::Vector4d Rs;
  pb().coupled_residual(wf, structure_of(comm(), w, nf), mu, Rf, Rs);
  VectorXd r(pb().a_size());
  E.gather(Rf, r.data());
  if (comm().root()) r.tail(4) = Rs;
  return r;
}

void MovingEquilibrium::set_nu(double mach) {
  if (m_.params.flow.farfield_vortex)
    throw InputError("flow.farfield_vortex = true: the far-field vortex is not followed in Mach (hopf trace needs it off)");
  m_.params.flow.mach = mach;
  m_.euler->set_freestream(flow_config(m_.params.flow, m_.params.solver).inf);
}

VectorXd MovingEquilibrium::residual_at_mach(double mu, const VectorXd& d, double t, double mach) {
  const double here = nu();
  set_nu(mach);
  VectorXd r = residual_at(mu, d, t);
  set_nu(here);
  return r;
}

void MovingEquilibrium::apply_Rnu(double mu, VectorXd& y) {
  const double M = nu(), h = kMachStep;
  const VectorXd zero = VectorXd::Zero(w0_.size());
  y = (residual_at_mach(mu, zero, 0.0, M + h) - residual_at_mach(mu, zero, 0.0, M - h)) / (2 * h);
}

void MovingEquilibrium::apply_Anu(double mu, const VectorXd& x, VectorXd& y) {
  const double nx = max_norm(comm(), x);
  if (nx == 0) {
    y = VectorXd::Zero(x.size());
    return;
  }
  const double M = nu(), h = kMachStep, e = kMachStateStep;
  const VectorXd u = x / nx;
  y = (residual_at_mach(mu, u, e, M + h) - residual_at_mach(mu, u, -e, M + h) - residual_at_mach(mu, u, e, M - h) +
       residual_at_mach(mu, u, -e, M - h)) * (nx / (4 * e * h));
}

void MovingEquilibrium::residual(double mu, VectorXd& r) { r = residual_at(mu, VectorXd::Zero(w0_.size()), 0.0); }

void MovingEquilibrium::apply_Rmu(double mu, VectorXd& y) {
  y = VectorXd::Zero(pb().a_size());  // Ubar enters the structure's equations only (eq. 8)
  if (comm().root()) y.tail(4) = pb().structure().dR_dubar(m_.ws0, mu);
}

void MovingEquilibrium::second_derivative(double mu, const VectorXd& x, const VectorXd& y, VectorXd& out) {
  const double nx = max_norm(comm(), x), ny = max_norm(comm(), y);
  if (nx == 0 || ny == 0) {
    out = VectorXd::Zero(x.size());
    return;
  }
  const double h = kSecondDerivativeStep;
  const VectorXd u = x / nx + y / ny, v = x / nx - y / ny;
  out = (residual_at(mu, u, h) + residual_at(mu, u, -h) - residual_at(mu, v, h) - residual_at(mu, v, -h)) * (nx * ny / (4 * h * h));
}

}  // namespace hopf
