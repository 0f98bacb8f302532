#pragma once
// Eigenpairs of a real sparse matrix A nearest a complex shift sigma: Arnoldi on (A - sigma I)^-1 in
// complex arithmetic with Krylov-Schur restarts (the wanted Schur vectors kept). A Ritz pair (theta, V y) of
// the shift-inverted operator gives lambda = sigma + 1 / theta; it counts as converged when
// |A u - lambda u| <= tol (1 + |lambda|) for the unit vector u. Unlike shift-invert on
// Re{(A - sigma I)^-1} (Spectra's complex shift for real matrices), conj(sigma) does not attract, so
// the pairs nearest sigma come first and converge in one or two passes from a good start vector.
#include <complex>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>

namespace hopf {

// x = (A - sigma I)^-1 b. The last `border` unknowns (whose columns may be dense: the structure) are
// eliminated by their Schur complement, so only the sparse leading block B = A_ff - sigma I is
// factorised (sparse LU, COLAMD: here far less fill than AMD or METIS orderings):
//   Z = B^-1 A_fb,  S = (A_bb - sigma I) - A_bf Z,
//   x_b = S^-1 (b_b - A_bf B^-1 b_f),  x_f = B^-1 b_f - Z x_b.
// set_border() takes a new A whose leading block is unchanged (A(Ubar): only the structure's rows
// and columns depend on Ubar) without a new factorisation.
class ShiftInvert {
 public:
  ShiftInvert(const Eigen::SparseMatrix<double>& A, std::complex<double> sigma, int border);
  void set_border(const Eigen::SparseMatrix<double>& A);
  bool ok() const { return ok_; }
  std::complex<double> sigma() const { return sigma_; }
  Eigen::VectorXcd solve(const Eigen::VectorXcd& b) const;

 private:
  std::complex<double> sigma_;
  Eigen::Index nf_, nb_;
  Eigen::SparseLU<Eigen::SparseMatrix<std::complex<double>>> lu_;
  Eigen::MatrixXcd Z_;
  Eigen::SparseMatrix<std::complex<double>> Abf_;
  Eigen::PartialPivLU<Eigen::MatrixXcd> S_;
  bool ok_ = false;
};

struct ComplexEigenpair {
  std::complex<double> lambda;
  Eigen::VectorXcd v;  // unit 2-norm
  double residual = 0; // |A v - lambda v|
};

// The nev eigenpairs of A nearest op.sigma(), nearest first; start: a start vector (e.g. the
// eigenvector at the last parameter value; empty: a fixed pseudo-random one). Fewer than nev when
// they do not converge in `restarts` passes of a Krylov space of dimension `krylov` (those that did
// are returned). passes: set to the passes made. op_tol > 0: a pair also needs its residual in the
// shift-inverted operator |OP u - theta u| <= op_tol |theta| (lambda then to about op_tol |lambda - sigma|
// times its condition number, below what |A u - lambda u| can show where |A| is large: fine cells).
std::vector<ComplexEigenpair> eigenpairs_near(const Eigen::SparseMatrix<double>& A, const ShiftInvert& op, int nev,
                                              const Eigen::VectorXcd& start = {}, int krylov = 30, int restarts = 20,
                                              double tol = 1e-10, int* passes = nullptr, double op_tol = 0);

}  // namespace hopf
