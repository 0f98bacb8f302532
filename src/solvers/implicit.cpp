#include "src/solvers/implicit.hpp"

#include "src/linalg/bilu0.hpp"
#include "src/linalg/operator.hpp"

#include <cstdio>
#include <memory>

namespace hopf {

ImplicitSystem::ImplicitSystem(const Euler& E, const SteadyParams& p)
    : newton_krylov_(p.newton_krylov), M_(E.pattern_modified()), prec_(p.preconditioner) {
  mlp_.levels = p.multilevel_levels;
  mlp_.overlap = p.multilevel_overlap;
  if (newton_krylov_) A_ = E.pattern_exact();
  kp_.method = p.krylov;
  kp_.restart = p.gmres_restart;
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
  std::unique_ptr<BILU0<4>> ilu;
  int bad_row = -1, bad_level = -1;
  if (use_multilevel(prec_, E.layout().cells()) && !ml_) {
    agg_ = std::make_unique<Agglomeration>(E.layout(), mlp_.levels);
    ml_ = std::make_unique<Multilevel<4>>(M_, E.cell_global(), E.slot_global(), E.volume(), *agg_, E.comm(), mlp_);
  }
  try {
    if (ml_) ml_->update(M_);
    else ilu = std::make_unique<BILU0<4>>(M_);
  } catch (const SingularPivot& e) {
    if (e.row >= 0) bad_row = e.row;
    else bad_level = -e.row - 1;
  }
  if (E.comm().any(bad_row >= 0)) {  // every rank returns the same failure, naming the cell
    std::vector<double> mine{1e300, 0, 0, 0, 0};
    if (bad_row >= 0) {
      const auto [blk, i, j] = E.cell_block_ij(bad_row);
      mine = {double(E.cell_global()[bad_row]), double(E.comm().rank()), double(blk), double(i), double(j)};
    }
    const std::vector<double> all = E.comm().gather_all(mine);
    size_t k = 0;
    for (size_t m = 0; m < all.size(); m += 5)
      if (all[m] < all[k]) k = m;
    char where[160];
    std::snprintf(where, sizeof where, "rank %d, block %d, cell (%d, %d)", int(all[k + 1]), int(all[k + 2]), int(all[k + 3]),
                  int(all[k + 4]));
    KrylovResult r;
    r.reason = std::string("breakdown: BILU(0) pivot block singular at ") + where;
    r.true_residual = 1;
    x.setZero(b.size());
    return r;
  }
  // a coarse level's (or a ghost row's of the overlap, on any level), the same on every rank
  if (const int level = ml_ ? int(E.comm().max(double(bad_level))) : -1; level >= 0) {
    KrylovResult r;
    r.reason = "breakdown: BILU(0) pivot block singular on multilevel level " + std::to_string(level);
    r.true_residual = 1;
    x.setZero(b.size());
    return r;
  }
  if (newton_krylov_) {
    E.fill_halo(w);
    E.jacobian_exact(w, A_);
    negate_add_diagonal(A_, D);
  }
  MatrixOperator<4> op(newton_krylov_ ? A_ : M_, E.halo(), E.cell_slot(), E.make_field());
  auto prec = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) {
    z.resize(r.size());
    if (ml_) ml_->apply(r.data(), z.data());
    else ilu->apply(r.data(), z.data());
  };
  x.setZero(b.size());
  return krylov_solve(op, prec, b, x, kp_, E.comm());
}

}  // namespace hopf
