#include "src/flutter/lyapunov.hpp"

#include <cmath>

#include "blocks/error.hpp"
#include "src/flutter/arnoldi.hpp"

namespace hopf {
namespace {

using Complex = std::complex<double>;
using Eigen::VectorXcd;
using Eigen::VectorXd;

// D2 F(v) = d^2/dt^2 F(w* + t v) and, with third, D3 F(v), on rank 0: central differences along
// u = v / |v|_inf with the step h of the system (fourth order),
//   D2 = [-F(2h) + 16 F(h) - 30 F(0) + 16 F(-h) - F(-2h)] / (12 h^2),
//   D3 = [-F(3h) + 8 F(2h) - 13 F(h) + 13 F(-h) - 8 F(-2h) + F(-3h)] / (8 h^3),
// scaled back by |v|^2 and |v|^3. Collective (v given on rank 0).
struct Along {
  VectorXd d2, d3;
};
Along along(HopfNonlinearity& s, const VectorXd& v, bool third, double h) {
  const Comm& comm = s.comm();
  std::vector<double> scale{comm.root() ? v.lpNorm<Eigen::Infinity>() : 0.0};
  comm.broadcast(scale);
  Along r;
  if (comm.root()) r.d2 = r.d3 = VectorXd::Zero(v.size());
  if (scale[0] == 0) return r;
  const double c = scale[0];
  std::vector<double> t = {h, -h, 2 * h, -2 * h, 0.0};
  if (third) t.insert(t.end(), {3 * h, -3 * h});
  const std::vector<VectorXd> F = s.residual_along(comm.root() ? VectorXd(v / c) : VectorXd(), t);
  if (!comm.root()) return r;
  r.d2 = (-F[2] + 16 * F[0] - 30 * F[4] + 16 * F[1] - F[3]) / (12 * h * h) * (c * c);
  if (third) r.d3 = (-F[5] + 8 * F[2] - 13 * F[0] + 13 * F[1] - 8 * F[3] + F[6]) / (8 * h * h * h) * (c * c * c);
  return r;
}

// B(x, y) for real x, y: [D2(x' + y') - D2(x' - y')] / 4 |x| |y| with x', y' scaled to unit max-norm
// (the polarisation of the symmetric form, its two directions of one size). Collective.
VectorXd B_real(HopfNonlinearity& s, const VectorXd& x, const VectorXd& y, double h) {
  const Comm& comm = s.comm();
  std::vector<double> n{0.0, 0.0};
  if (comm.root()) n = {x.lpNorm<Eigen::Infinity>(), y.lpNorm<Eigen::Infinity>()};
  comm.broadcast(n);
  if (n[0] == 0 || n[1] == 0) return comm.root() ? VectorXd::Zero(x.size()) : VectorXd();
  VectorXd sum, diff;
  if (comm.root()) sum = x / n[0] + y / n[1], diff = x / n[0] - y / n[1];
  const Along p = along(s, sum, false, h), m = along(s, diff, false, h);
  if (!comm.root()) return VectorXd();
  return (p.d2 - m.d2) / 4 * (n[0] * n[1]);
}

// B(x, y) for complex x, y by bilinearity. Collective.
VectorXcd B_complex(HopfNonlinearity& s, const VectorXcd& x, const VectorXcd& y, double h) {
  const bool root = s.comm().root();
  const VectorXd xr = root ? VectorXd(x.real()) : VectorXd(), xi = root ? VectorXd(x.imag()) : VectorXd();
  const VectorXd yr = root ? VectorXd(y.real()) : VectorXd(), yi = root ? VectorXd(y.imag()) : VectorXd();
  const VectorXd rr = B_real(s, xr, yr, h), ii = B_real(s, xi, yi, h), ri = B_real(s, xr, yi, h), ir = B_real(s, xi, yr, h);
  if (!root) return VectorXcd();
  VectorXcd out(rr.size());
  out.real() = rr - ii;
  out.imag() = ri + ir;
  return out;
}

// B(q, qbar), B(q, q) and C(q, q, qbar) at the difference step h from the directions a, b, a + b,
// a - b (q = a + i b), on rank 0. Collective.
struct Forms {
  VectorXd Bqqbar;
  VectorXcd Bqq, Cqqq;
};
Forms forms(HopfNonlinearity& s, const VectorXcd& q, double h) {
  const bool root = s.comm().root();
  const VectorXd a = root ? VectorXd(q.real()) : VectorXd(), b = root ? VectorXd(q.imag()) : VectorXd();
  VectorXd apb, amb;
  if (root) apb = a + b, amb = a - b;
  const Along Da = along(s, a, true, h), Db = along(s, b, true, h), Dp = along(s, apb, true, h), Dm = along(s, amb, true, h);
  Forms f;
  if (!root) return f;
  f.Bqqbar = Da.d2 + Db.d2;
  f.Bqq = VectorXcd(a.size()), f.Cqqq = VectorXcd(a.size());
  f.Bqq.real() = Da.d2 - Db.d2, f.Bqq.imag() = (Dp.d2 - Dm.d2) / 2;  // 2 B(a, b)
  const VectorXd Cabb = (Dp.d3 + Dm.d3 - 2 * Da.d3) / 6, Caab = (Dp.d3 - Dm.d3 - 2 * Db.d3) / 6;
  f.Cqqq.real() = Da.d3 + Cabb, f.Cqqq.imag() = Caab + Db.d3;
  return f;
}

}  // namespace

DirectionalDerivatives directional_derivatives(HopfNonlinearity& s, const Eigen::VectorXd& v, double h) {
  const Along a = along(s, v, true, h);
  return {a.d2, a.d3};
}

std::string criticality_of(double l1, double step_sensitivity) {
  if (!(step_sensitivity <= kLyapunovStepTolerance) || !std::isfinite(l1)) return "undetermined";
  return l1 < 0 ? "supercritical" : "subcritical";
}

Lyapunov first_lyapunov(HopfNonlinearity& s, double omega_guess) {
  const Comm& comm = s.comm();
  const bool root = comm.root();
  const Eigen::SparseMatrix<double> A = s.jacobian();
  Lyapunov L;
  VectorXcd q, p;
  Complex lambda;
  std::string err;
  if (root) {  // the right and left eigenvectors: A q = lambda q, A^T p = conj(lambda) p, <q,q> = 1, <p,q> = 1
    const double off = 1e-7 * omega_guess;  // the shifts just off the eigenvalue (a singular LU otherwise)
    const ShiftInvert opq(A, Complex(off, omega_guess), s.border());
    const std::vector<ComplexEigenpair> right = eigenpairs_near(A, opq, 1);
    if (right.empty()) {
      err = "first Lyapunov coefficient: no eigenvalue converged near " + std::to_string(omega_guess) + " i";
    } else {
      lambda = right[0].lambda, q = right[0].v, L.residual_q = right[0].residual;
      const Eigen::SparseMatrix<double> At = A.transpose();
      const ShiftInvert opp(At, std::conj(lambda) + off, s.border());
      const std::vector<ComplexEigenpair> left = eigenpairs_near(At, opp, 1);
      if (left.empty() || std::abs(left[0].lambda - std::conj(lambda)) > 1e-6 * std::abs(lambda))
        err = "first Lyapunov coefficient: the left eigenvector of A did not converge";
      else
        p = left[0].v / std::conj(left[0].v.dot(q)), L.residual_p = left[0].residual;  // p^H q = 1
    }
  }
  if (comm.any(!err.empty())) throw SolveError(root ? err : "first Lyapunov coefficient failed on rank 0");
  // l1 at the step h and at 3 h (the check): the forms at both steps, then the solves with A and with
  // 2 i omega I - A for both (one factorisation held at a time), then the outer B's
  const double steps[2] = {s.step(), 3 * s.step()};
  Forms f[2] = {forms(s, q, steps[0]), forms(s, q, steps[1])};
  VectorXcd y[2], z[2];
  if (root) {
    const ShiftInvert A0(A, 0.0, s.border());
    for (int k = 0; k < 2; ++k) y[k] = A0.solve(f[k].Bqqbar.cast<Complex>()).real().cast<Complex>();  // A^-1 B(q, qbar)
  }
  if (root) {
    const ShiftInvert A2(A, Complex(0, 2 * lambda.imag()), s.border());
    for (int k = 0; k < 2; ++k) z[k] = -A2.solve(f[k].Bqq);  // (2 i omega I - A)^-1 B(q, q)
  }
  const VectorXcd qbar = root ? VectorXcd(q.conjugate()) : VectorXcd();
  Complex term[2][3];  // <p, C(q,q,qbar)>, -2 <p, B(q, A^-1 B(q,qbar))>, <p, B(qbar, (2 i omega - A)^-1 B(q,q))>
  for (int k = 0; k < 2; ++k) {
    const VectorXcd B1 = B_complex(s, q, y[k], steps[k]), B2 = B_complex(s, qbar, z[k], steps[k]);
    if (root) term[k][0] = p.dot(f[k].Cqqq), term[k][1] = -2.0 * p.dot(B1), term[k][2] = p.dot(B2);
  }
  std::vector<double> out(12, 0.0);
  if (root) {
    L.term_c = term[0][0], L.term_b0 = term[0][1], L.term_b2 = term[0][2];
    const double omega = lambda.imag();
    L.l1 = (term[0][0] + term[0][1] + term[0][2]).real() / (2 * omega);
    L.l1_check = (term[1][0] + term[1][1] + term[1][2]).real() / (2 * omega);
    L.dlambda_dubar = p.dot(s.dA_dubar(q));  // <p, (dA/dUbar) q>
    out = {omega, lambda.real(), L.l1, L.dlambda_dubar.real(), L.dlambda_dubar.imag(), L.residual_q, L.residual_p,
           L.term_c.real(), L.term_c.imag(), L.term_b0.real(), L.term_b2.real(), L.l1_check};
    const double k = std::sqrt(std::abs(L.dlambda_dubar.real() / (omega * L.l1)));
    L.amplitude_coefficient = 2 * k * q.cwiseAbs();
  }
  comm.broadcast(out);
  L.omega = out[0], L.critical_real = out[1], L.l1 = out[2], L.dlambda_dubar = {out[3], out[4]};
  L.residual_q = out[5], L.residual_p = out[6];
  L.term_c = {out[7], out[8]};
  if (!root) L.term_b0 = out[9], L.term_b2 = out[10];
  L.l1_check = out[11];
  L.step = s.step();
  L.step_sensitivity = std::abs(L.l1_check - L.l1) / std::abs(L.l1);
  L.criticality = criticality_of(L.l1, L.step_sensitivity);
  return L;
}

}  // namespace hopf
