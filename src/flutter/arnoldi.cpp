#include "src/flutter/arnoldi.hpp"

#include <algorithm>
#include <cmath>

namespace hopf {

using Complex = std::complex<double>;

ShiftInvert::ShiftInvert(const Eigen::SparseMatrix<double>& A, Complex sigma, int border)
    : sigma_(sigma), nf_(A.rows() - border), nb_(border) {
  Eigen::SparseMatrix<Complex> B = A.topLeftCorner(nf_, nf_).cast<Complex>();  // B = A_ff - sigma I
  for (Eigen::Index i = 0; i < nf_; ++i) B.coeffRef(i, i) -= sigma;
  B.makeCompressed();
  lu_.compute(B);
  if (lu_.info() != Eigen::Success) return;
  set_border(A);
}

void ShiftInvert::set_border(const Eigen::SparseMatrix<double>& A) {
  const Eigen::SparseMatrix<Complex> Ac = A.cast<Complex>();
  const Eigen::MatrixXcd Afb = Ac.block(0, nf_, nf_, nb_);
  Abf_ = Ac.block(nf_, 0, nb_, nf_);
  Z_ = lu_.solve(Afb);                                                        // Z = B^-1 A_fb
  Eigen::MatrixXcd S = Eigen::MatrixXcd(Ac.block(nf_, nf_, nb_, nb_)) - sigma_ * Eigen::MatrixXcd::Identity(nb_, nb_);
  S -= Abf_ * Z_;                                                             // S = (A_bb - sigma I) - A_bf Z
  S_.compute(S);
  ok_ = lu_.info() == Eigen::Success && std::isfinite(S.norm());
}

Eigen::VectorXcd ShiftInvert::solve(const Eigen::VectorXcd& b) const {
  Eigen::VectorXcd x(b.size());
  const Eigen::VectorXcd y = lu_.solve(b.head(nf_));         // y = B^-1 b_f
  const Eigen::VectorXcd xb = S_.solve(b.tail(nb_) - Abf_ * y);  // x_b = S^-1 (b_b - A_bf y)
  x.head(nf_) = y - Z_ * xb;                                 // x_f = y - Z x_b
  x.tail(nb_) = xb;
  return x;
}

namespace {

// Swaps the diagonal entries i, i+1 of the upper triangular T by a unitary rotation G (T <- G^H T G,
// Q <- Q G): G's first column is the eigenvector [t_{i,i+1}, t_{i+1,i+1} - t_{ii}] of the 2x2 block.
void swap_schur(Eigen::MatrixXcd& T, Eigen::MatrixXcd& Q, int i) {
  const Complex x0 = T(i, i + 1), x1 = T(i + 1, i + 1) - T(i, i);
  const double r = std::hypot(std::abs(x0), std::abs(x1));
  if (r == 0) return;  // equal entries: nothing to swap
  const Complex c = x0 / r, s = x1 / r;
  Eigen::Matrix2cd G;
  G << c, -std::conj(s), s, std::conj(c);
  T.middleCols(i, 2) = T.middleCols(i, 2) * G;
  T.middleRows(i, 2) = G.adjoint() * T.middleRows(i, 2);
  Q.middleCols(i, 2) = Q.middleCols(i, 2) * G;
  T(i + 1, i) = 0;
}

// y with (T - T(i,i) I) y = 0, y_i = 1, y_j = 0 for j > i: the eigenvector of T for its i-th entry.
Eigen::VectorXcd triangular_eigenvector(const Eigen::MatrixXcd& T, int i) {
  Eigen::VectorXcd y = Eigen::VectorXcd::Zero(T.rows());
  y[i] = 1;
  const Complex theta = T(i, i);
  for (int r = i - 1; r >= 0; --r) {
    Complex d = T(r, r) - theta;
    if (std::abs(d) < 1e-14 * std::abs(theta)) d = 1e-14 * std::abs(theta);  // a repeated entry
    y[r] = -(T.row(r).segment(r + 1, i - r) * y.segment(r + 1, i - r))(0) / d;
  }
  return y;
}

}  // namespace

std::vector<ComplexEigenpair> eigenpairs_near(const Eigen::SparseMatrix<double>& A, const ShiftInvert& op, int nev,
                                              const Eigen::VectorXcd& start, int krylov, int restarts, double tol,
                                              int* passes, double op_tol) {
  const Eigen::Index n = A.rows();
  const int m = int(std::min<Eigen::Index>(krylov, n));  // m = n: the whole space (exact in one pass)
  nev = std::min(nev, m);
  const Complex sigma = op.sigma();
  const Eigen::SparseMatrix<Complex> Ac = A.cast<Complex>();
  std::vector<ComplexEigenpair> out;
  if (passes) *passes = 0;
  if (!op.ok()) return out;
  Eigen::VectorXcd v0 = start;
  if (v0.size() != n) {  // a fixed pseudo-random start (the same on every run)
    v0.resize(n);
    unsigned s = 12345u;
    for (Eigen::Index i = 0; i < n; ++i) {
      s = s * 1103515245u + 12345u;
      v0[i] = Complex(double(s >> 8) / double(1u << 24) - 0.5, 0.25);
    }
  }
  // Krylov-Schur (Stewart 2001): OP V_m = V_m H_m + v_{m+1} b^T with OP = (A - sigma I)^-1. Each pass
  // extends the space to m vectors, brings H_m to Schur form Q T Q^H with the largest |theta| first,
  // and keeps the leading `keep` Schur vectors: V_keep = V_m Q_keep, H = [T_keep; b^T Q_keep].
  const int keep = std::max(1, std::min(m - 1, std::max(nev + 2, m / 2)));
  Eigen::MatrixXcd V(n, m + 1), H = Eigen::MatrixXcd::Zero(m + 1, m);
  V.col(0) = v0.normalized();
  int p = 0;  // vectors kept from the last pass
  for (int pass = 0; pass <= restarts; ++pass) {
    if (passes) *passes = pass + 1;
    for (int k = p; k < m; ++k) {  // w = OP v_k, orthogonalised twice against V (classical Gram-Schmidt)
      Eigen::VectorXcd w = op.solve(V.col(k));
      for (int twice = 0; twice < 2; ++twice) {
        const Eigen::VectorXcd h = V.leftCols(k + 1).adjoint() * w;
        w -= V.leftCols(k + 1) * h;
        H.col(k).head(k + 1) += h;
      }
      H(k + 1, k) = w.norm();
      V.col(k + 1) = H(k + 1, k) != 0.0 ? Eigen::VectorXcd(w / H(k + 1, k)) : Eigen::VectorXcd::Zero(n);
    }
    Eigen::ComplexSchur<Eigen::MatrixXcd> schur(H.topLeftCorner(m, m));
    Eigen::MatrixXcd T = schur.matrixT(), Q = schur.matrixU();
    for (int i = 0; i < keep; ++i) {  // the largest |theta| (lambda nearest sigma) to the front
      int best = i;
      for (int j = i + 1; j < m; ++j)
        if (std::abs(T(j, j)) > std::abs(T(best, best))) best = j;
      for (int j = best; j > i; --j) swap_schur(T, Q, j - 1);
    }
    out.clear();
    for (int i = 0; i < nev; ++i) {
      ComplexEigenpair e;
      e.lambda = sigma + 1.0 / T(i, i);
      const Eigen::VectorXcd qy = Q * triangular_eigenvector(T, i);
      e.v = (V.leftCols(m) * qy).normalized();
      e.residual = (Ac * e.v - e.lambda * e.v).norm();
      // OP u - theta u = v_{m+1} (H_{m+1,:} Q y) for the Ritz vector u = V Q y
      const double op_residual = std::abs((H.row(m).head(m) * qy)(0)) / qy.norm();
      if (e.residual <= tol * (1 + std::abs(e.lambda)) && (op_tol <= 0 || op_residual <= op_tol * std::abs(T(i, i))))
        out.push_back(e);
    }
    if (int(out.size()) == nev) break;
    const Eigen::RowVectorXcd b = H.row(m).head(m) * Q.leftCols(keep);  // restart: keep the leading Schur vectors
    const Eigen::MatrixXcd Vk = V.leftCols(m) * Q.leftCols(keep);
    V.leftCols(keep) = Vk;
    V.col(keep) = V.col(m);
    H.setZero();
    H.topLeftCorner(keep, keep) = T.topLeftCorner(keep, keep);
    H.row(keep).head(keep) = b;
    p = keep;
  }
  return out;
}

}  // namespace hopf
