#include "src/solvers/implicit.hpp"

#include "src/linalg/bilu0.hpp"
#include "src/linalg/operator.hpp"

namespace hopf {

ImplicitSystem::ImplicitSystem(const Euler& E, const SteadyParams& p)
    : newton_krylov_(p.newton_krylov), M_(E.pattern_modified()) {
  if (newton_krylov_) A_ = E.pattern_exact();
  kp_.method = p.krylov;
  kp_.rtol = p.linear_tolerance;
  kp_.max_iterations = p.max_linear_iterations;
}

namespace {

// A <- D - A
void negate_add_diagonal(BlockMatrix<4>& A, const std::vector<double>& D) {
  for (int r = 0; r < A.rows; ++r) {
    for (int k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k) A.val[k] *= -1.0;
    A.val[A.diag[r]].diagonal().array() += D[r];
  }
}

}  // namespace

KrylovResult ImplicitSystem::solve(const Euler& E, Field& w, const std::vector<double>& D, const Eigen::VectorXd& b,
                                   Eigen::VectorXd& x) {
  E.fill_halo(w);
  E.jacobian_modified(w, M_);
  negate_add_diagonal(M_, D);
  BILU0<4> ilu(M_);
  if (newton_krylov_) {
    E.fill_halo(w);
    E.jacobian_exact(w, A_);
    negate_add_diagonal(A_, D);
  }
  MatrixOperator<4> op(newton_krylov_ ? A_ : M_, E.halo(), E.cell_slot(), E.make_field());
  auto prec = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) {
    z.resize(r.size());
    ilu.apply(r.data(), z.data());
  };
  x.setZero(b.size());
  return krylov_solve(op, prec, b, x, kp_, E.comm());
}

}  // namespace hopf
