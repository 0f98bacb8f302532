#pragma once
// Krylov solvers behind one interface, templated on the operator and the preconditioner so the same
// code serves the 4x4 flow systems and the 8x8 bordered Hopf systems. Vectors are this rank's part
// (Eigen::VectorXd); dot products reduce over the communicator. Right preconditioning: A M^-1 u = b,
// x = M^-1 u, so the residual monitored is that of the unpreconditioned system.
//   Op:   void(const VectorXd& x, VectorXd& y)   y = A x
//   Prec: void(const VectorXd& r, VectorXd& z)   z = M^-1 r
//   OpPrec (optional): void(const VectorXd& v, VectorXd& z, VectorXd& y)   z = M^-1 v, y = A z in one call,
//         for a system that can do both with fewer reductions than apart (the bordered Hopf systems:
//         their preconditioner's border solve already holds the operator's border sums).
// Reductions: TFQMR makes one per iteration (its dot products and norm fused), GMRES k + 2 at its
// k-th iteration (modified Gram-Schmidt, then the norm), CGS three.
#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "mpi/comm.hpp"

namespace hopf {

using Eigen::VectorXd;

// The Krylov methods behind krylov_solve, in the order of their names.
enum class KrylovMethod { tfqmr, gmres, cgs };
inline constexpr const char* kKrylovNames[] = {"tfqmr", "gmres", "cgs"};
inline const char* name(KrylovMethod m) { return kKrylovNames[int(m)]; }

struct KrylovParams {
  KrylovMethod method = KrylovMethod::tfqmr;
  double rtol = 0.1;             // relative to |b|
  int max_iterations = 200;
  int restart = 30;              // GMRES(m)
};

struct KrylovResult {
  int iterations = 0;            // matrix-vector products with A
  double true_residual = 0.0;    // |b - A x| / |b|, computed at the end
  bool converged = false;
  std::string reason;            // "converged", "max_iterations", "breakdown: ..."
};

namespace krylov_detail {
inline double dot(const Comm& c, const VectorXd& a, const VectorXd& b) { return c.sum(a.dot(b)); }
inline double norm(const Comm& c, const VectorXd& a) { return std::sqrt(dot(c, a, a)); }
// The shadow residual r*: r0 plus a small deterministic perturbation. r* = r0 alone breaks down
// (rho = 0) when r0 lives on a few unknowns the preconditioner resolves exactly, as in a bordered
// system whose right-hand side is only in the border.
inline VectorXd shadow(const Comm& c, const VectorXd& r) {
  const double scale = 1e-2 * norm(c, r) / std::sqrt(std::max(1.0, c.sum(double(r.size()))));
  VectorXd s = r;
  for (long k = 0; k < s.size(); ++k) s[k] += scale * std::sin(0.7 * double(k) + 1.3 * c.rank() + 0.1);
  return s;
}
// The default OpPrec: M then A.
template <class Op, class Prec>
struct Composed {
  const Op& A;
  const Prec& M;
  void operator()(const VectorXd& v, VectorXd& z, VectorXd& y) const { M(v, z), A(z, y); }
};
// b = 0: x = 0 solves it; reports whether that was the case.
inline bool zero_rhs(double bnorm, VectorXd& x, KrylovResult& res) {
  if (bnorm != 0.0) return false;
  x.setZero();
  res.converged = true, res.reason = "converged";
  return true;
}
// The true residual |b - A x| / |b| at the end (TFQMR's and CGS's recursive residuals are only estimates).
template <class Op>
void finish(const Op& A, const VectorXd& b, const VectorXd& x, double bnorm, const KrylovParams& p, const Comm& comm,
            KrylovResult& res) {
  VectorXd t(b.size());
  A(x, t);
  res.true_residual = norm(comm, b - t) / bnorm;
  res.converged = res.true_residual <= p.rtol * (1 + 1e-9);
  if (res.reason == "converged" && !res.converged) res.reason = "bound met but the true residual is above rtol";
}
}  // namespace krylov_detail

// Transpose-free QMR (Freund 1993), as Saad's Algorithm 7.8 on A' = A M^-1. Its residual estimate
// tau sqrt(m + 1) is only an upper bound: the true residual is checked at the end.
// One reduction per iteration: at even m, sigma = (v, r*) with (w, A'u) and (A'u, A'u), from which
// |w - alpha A'u|^2 = |w|^2 - 2 alpha (w, A'u) + alpha^2 |A'u|^2 (|w|^2 kept from the step before); at
// odd m, |w|^2 and rho = (w, r*) together. Where the expansion cancels (|w|^2 falls by over 1e6 in one
// step, or comes out negative) the norm is taken again directly.
template <class Op, class Prec, class OpPrec>
KrylovResult tfqmr(const Op& A, const Prec& M, const OpPrec& AM, const VectorXd& b, VectorXd& x, const KrylovParams& p,
                   const Comm& comm) {
  using namespace krylov_detail;
  KrylovResult res;
  const long n = b.size();
  VectorXd t(n), z(n);
  auto Ap = [&](const VectorXd& v, VectorXd& out) { AM(v, z, out), ++res.iterations; };  // A M^-1
  A(x, t);
  VectorXd r = b - t;
  std::vector<double> red = {b.squaredNorm(), r.squaredNorm()};
  comm.sum(red);
  const double bnorm = std::sqrt(red[0]);
  if (zero_rhs(bnorm, x, res)) return res;
  VectorXd w = r, u = r, Au(n), v(n), d = VectorXd::Zero(n), xp = VectorXd::Zero(n), rstar = shadow(comm, r);
  Ap(u, Au);
  v = Au;
  double ww = red[1], tau = std::sqrt(ww), theta = 0.0, eta = 0.0, rho = dot(comm, rstar, r), alpha = 0.0;
  res.reason = "max_iterations";
  for (int m = 0; res.iterations < p.max_iterations; ++m) {
    double ww_new = 0.0, rho_new = 0.0;
    if (m % 2 == 0) {
      red = {v.dot(rstar), w.dot(Au), Au.squaredNorm()};
      comm.sum(red);
      const double sigma = red[0];
      if (sigma == 0.0 || !std::isfinite(sigma)) {
        res.reason = "breakdown: (v, r*) = 0";
        break;
      }
      alpha = rho / sigma;  // alpha_m = alpha_{m+1}
      ww_new = ww - 2.0 * alpha * red[1] + alpha * alpha * red[2];
      w -= alpha * Au;                          // w_{m+1} = w_m - alpha A' u_m
      if (!(ww_new > 1e-6 * ww)) ww_new = comm.sum(w.squaredNorm());
    } else {
      w -= alpha * Au;
      red = {w.squaredNorm(), w.dot(rstar)};
      comm.sum(red);
      ww_new = red[0], rho_new = red[1];
    }
    d = u + (theta * theta * eta / alpha) * d;  // d_{m+1} = u_m + (theta_m^2 eta_m / alpha) d_m
    theta = std::sqrt(ww_new) / tau;            // theta_{m+1} = |w_{m+1}| / tau_m
    ww = ww_new;
    const double c = 1.0 / std::sqrt(1.0 + theta * theta);
    tau *= theta * c;                           // tau_{m+1} = tau_m theta_{m+1} c_{m+1}
    eta = c * c * alpha;                        // eta_{m+1} = c^2 alpha
    xp += eta * d;                              // x_{m+1} = x_m + eta d_{m+1}
    if (tau * std::sqrt(m + 2.0) <= p.rtol * bnorm) {
      res.reason = "converged";
      break;
    }
    if (m % 2 == 0) {
      u -= alpha * v;                           // u_{m+1} = u_m - alpha v_m
      Ap(u, Au);
    } else {
      if (rho_new == 0.0 || !std::isfinite(rho_new)) {
        res.reason = "breakdown: rho = 0";
        break;
      }
      const double beta = rho_new / rho;        // beta = rho_{m+1} / rho_{m-1}
      rho = rho_new;
      VectorXd Au_old = Au;
      u = w + beta * u;                         // u_{m+1} = w_{m+1} + beta u_m
      Ap(u, Au);
      v = Au + beta * (Au_old + beta * v);      // v_{m+1} = A'u_{m+1} + beta (A'u_m + beta v_{m-1})
    }
  }
  M(xp, z);
  x += z;
  finish(A, b, x, bnorm, p, comm, res);
  return res;
}

// Restarted GMRES(m) with modified Gram-Schmidt and Givens rotations.
template <class Op, class Prec, class OpPrec>
KrylovResult gmres(const Op& A, const Prec& M, const OpPrec& AM, const VectorXd& b, VectorXd& x, const KrylovParams& p,
                   const Comm& comm) {
  using namespace krylov_detail;
  KrylovResult res;
  const long n = b.size();
  const int m = std::max(1, p.restart);
  const double bnorm = norm(comm, b);
  if (zero_rhs(bnorm, x, res)) return res;
  VectorXd t(n), z(n);
  std::vector<VectorXd> V(1, VectorXd(n));  // the basis grows as used (m + 1 vectors at most)
  int cap = std::min(m, 64);                 // and the Hessenberg matrix with it (m large: full GMRES)
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(cap + 1, cap);
  Eigen::VectorXd cs(cap), sn(cap), g(cap + 1);
  res.reason = "max_iterations";
  while (res.iterations < p.max_iterations) {
    A(x, t);
    V[0] = b - t;
    double beta = norm(comm, V[0]);
    if (beta <= p.rtol * bnorm) {
      res.reason = "converged";
      break;
    }
    V[0] /= beta;
    g.setZero();
    g(0) = beta;
    int k = 0;
    for (; k < m && res.iterations < p.max_iterations; ++k) {
      if (int(V.size()) < k + 2) V.emplace_back(n);
      if (k == cap) {
        const int grown = std::min(m, 2 * cap);
        H.conservativeResize(grown + 1, grown);
        H.bottomRows(grown - cap).setZero(), H.rightCols(grown - cap).setZero();
        cs.conservativeResize(grown), sn.conservativeResize(grown), g.conservativeResize(grown + 1);
        g.tail(grown - cap).setZero();
        cap = grown;
      }
      AM(V[k], z, V[k + 1]);
      ++res.iterations;
      for (int i = 0; i <= k; ++i) {  // modified Gram-Schmidt
        H(i, k) = dot(comm, V[k + 1], V[i]);
        V[k + 1] -= H(i, k) * V[i];
      }
      H(k + 1, k) = norm(comm, V[k + 1]);
      if (H(k + 1, k) > 0) V[k + 1] /= H(k + 1, k);
      for (int i = 0; i < k; ++i) {  // apply the earlier rotations to the new column
        const double h = cs(i) * H(i, k) + sn(i) * H(i + 1, k);
        H(i + 1, k) = -sn(i) * H(i, k) + cs(i) * H(i + 1, k);
        H(i, k) = h;
      }
      const double r = std::hypot(H(k, k), H(k + 1, k));
      cs(k) = H(k, k) / r, sn(k) = H(k + 1, k) / r;
      H(k, k) = r, H(k + 1, k) = 0.0;
      g(k + 1) = -sn(k) * g(k);
      g(k) = cs(k) * g(k);
      if (std::abs(g(k + 1)) <= p.rtol * bnorm) {
        ++k;
        break;
      }
    }
    // x += M^-1 V y, with H y = g (upper triangular k x k)
    const Eigen::VectorXd y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
    VectorXd s = VectorXd::Zero(n);
    for (int i = 0; i < k; ++i) s += y(i) * V[i];
    M(s, z);
    x += z;
    if (std::abs(g(k)) <= p.rtol * bnorm) {
      res.reason = "converged";
      break;
    }
  }
  finish(A, b, x, bnorm, p, comm, res);
  return res;
}

// Conjugate gradient squared (Sonneveld 1989) on A M^-1.
template <class Op, class Prec, class OpPrec>
KrylovResult cgs(const Op& A, const Prec& M, const OpPrec& AM, const VectorXd& b, VectorXd& x, const KrylovParams& p,
                 const Comm& comm) {
  using namespace krylov_detail;
  KrylovResult res;
  const long n = b.size();
  VectorXd t(n), z(n);
  auto Ap = [&](const VectorXd& v, VectorXd& out) { AM(v, z, out), ++res.iterations; };
  A(x, t);
  VectorXd r = b - t, rstar = shadow(comm, r), u = r, pv = r, q(n), v(n), xp = VectorXd::Zero(n), uq(n), Auq(n);
  const double bnorm = norm(comm, b);
  if (zero_rhs(bnorm, x, res)) return res;
  double rho = dot(comm, rstar, r);
  res.reason = "max_iterations";
  while (res.iterations < p.max_iterations) {
    if (rho == 0.0 || !std::isfinite(rho)) {
      res.reason = "breakdown: rho = 0";
      break;
    }
    Ap(pv, v);                                   // v = A' p
    const double sigma = dot(comm, v, rstar);
    if (sigma == 0.0 || !std::isfinite(sigma)) {
      res.reason = "breakdown: (v, r*) = 0";
      break;
    }
    const double alpha = rho / sigma;
    q = u - alpha * v;                            // q = u - alpha v
    uq = u + q;
    xp += alpha * uq;                             // x += alpha (u + q)
    Ap(uq, Auq);
    r -= alpha * Auq;                             // r -= alpha A'(u + q)
    if (norm(comm, r) <= p.rtol * bnorm) {
      res.reason = "converged";
      break;
    }
    const double rho_new = dot(comm, rstar, r), beta = rho_new / rho;
    rho = rho_new;
    u = r + beta * q;                             // u = r + beta q
    pv = u + beta * (q + beta * pv);              // p = u + beta (q + beta p)
  }
  M(xp, z);
  x += z;
  finish(A, b, x, bnorm, p, comm, res);
  return res;
}

template <class Op, class Prec, class OpPrec>
KrylovResult krylov_solve(const Op& A, const Prec& M, const OpPrec& AM, const VectorXd& b, VectorXd& x,
                          const KrylovParams& p, const Comm& comm) {
  switch (p.method) {
    case KrylovMethod::gmres: return gmres(A, M, AM, b, x, p, comm);
    case KrylovMethod::cgs: return cgs(A, M, AM, b, x, p, comm);
    case KrylovMethod::tfqmr: break;
  }
  return tfqmr(A, M, AM, b, x, p, comm);
}

template <class Op, class Prec>
KrylovResult krylov_solve(const Op& A, const Prec& M, const VectorXd& b, VectorXd& x, const KrylovParams& p,
                          const Comm& comm) {
  return krylov_solve(A, M, krylov_detail::Composed<Op, Prec>{A, M}, b, x, p, comm);
}

}  // namespace hopf
