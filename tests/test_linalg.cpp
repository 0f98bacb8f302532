// Block ILU(0) factors against a small case computed by hand, the ILU(0) property (L U = A on the
// pattern) where fill is dropped, and the Krylov solvers on a nonsymmetric block system.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "src/linalg/bilu0.hpp"
#include "src/linalg/krylov.hpp"

using namespace hopf;

namespace {

template <int B>
BlockMatrix<B> from_pattern(const std::vector<std::vector<int>>& cols) {
  std::vector<std::vector<std::pair<size_t, int>>> rc(cols.size());
  std::vector<size_t> slots(cols.size());
  for (size_t r = 0; r < cols.size(); ++r) {
    slots[r] = r;
    for (int c : cols[r]) rc[r].push_back({size_t(c), c});
  }
  return make_pattern<B>(rc, slots);
}

template <int B>
typename BlockMatrix<B>::Block& at(BlockMatrix<B>& A, int r, int c) {
  return A.val[A.find(r, size_t(c))];
}

}  // namespace

TEST(BILU0, FactorsOfABlockTridiagonalMatrixByHand) {
  // 2 x 2 blocks; ILU(0) of a block tridiagonal matrix is its exact block LU.
  BlockMatrix<2> A = from_pattern<2>({{0, 1}, {0, 1, 2}, {1, 2}});
  at(A, 0, 0) << 2, 0, 0, 4;
  at(A, 0, 1) << 1, 0, 1, 1;
  at(A, 1, 0) << 1, 2, 3, 4;
  at(A, 1, 1) << 5, 1, 2, 6;
  at(A, 1, 2) << 0, 1, 1, 0;
  at(A, 2, 1) << 1, 0, 0, 1;
  at(A, 2, 2) << 3, 0, 0, 3;
  BILU0<2> M(A);
  // By hand: D0 = A00, D0^-1 = diag(1/2, 1/4); L10 = A10 D0^-1 = [[0.5, 0.5], [1.5, 1]];
  // D1 = A11 - L10 A01 = [[4, 0.5], [-0.5, 5]], det = 20.25, D1^-1 = [[5, -0.5], [0.5, 4]] / 20.25;
  // L21 = A21 D1^-1 = D1^-1; D2 = A22 - L21 A12 = [[3, 0], [0, 3]] - D1^-1 [[0, 1], [1, 0]]
  //     = [[3 + 0.5/20.25, -5/20.25], [-4/20.25, 3 - 0.5/20.25]].
  Eigen::Matrix2d L10, D1inv, D2;
  L10 << 0.5, 0.5, 1.5, 1.0;
  D1inv << 5, -0.5, 0.5, 4;
  D1inv /= 20.25;
  D2 << 3 + 0.5 / 20.25, -5 / 20.25, -4 / 20.25, 3 - 0.5 / 20.25;
  EXPECT_NEAR((M.block(0, 0) - Eigen::Matrix2d(Eigen::Vector2d(0.5, 0.25).asDiagonal())).norm(), 0, 1e-15);
  EXPECT_NEAR((M.block(1, 0) - L10).norm(), 0, 1e-15);
  EXPECT_NEAR((M.block(1, 1) - D1inv).norm(), 0, 1e-15);
  EXPECT_NEAR((M.block(2, 1) - D1inv).norm(), 0, 1e-15);
  EXPECT_NEAR((M.block(2, 2) - D2.inverse()).norm(), 0, 1e-14);
  // U blocks are A's upper blocks unchanged
  EXPECT_NEAR((M.block(0, 1) - at(A, 0, 1)).norm(), 0, 0);
  // and with no fill dropped, applying it solves A x = b exactly
  Eigen::VectorXd b(6), x(6), y(6);
  b << 1, 2, 3, 4, 5, 6;
  M.apply(b.data(), x.data());
  multiply(A, x.data(), y.data());
  EXPECT_NEAR((y - b).norm(), 0, 1e-13);
}

TEST(BILU0, LTimesUEqualsAOnThePatternWhenFillIsDropped) {
  // 2 x 2 grid of cells, 5-point coupling: fill at (1,2) and (2,1) is dropped by ILU(0).
  const std::vector<std::vector<int>> pat = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  BlockMatrix<4> A = from_pattern<4>(pat);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  for (auto& blk : A.val) blk = BlockMatrix<4>::Block::NullaryExpr([&]() { return U(rng); });
  for (int r = 0; r < 4; ++r) at(A, r, r) += 8.0 * BlockMatrix<4>::Block::Identity();
  BILU0<4> M(A);
  // assemble L (unit diagonal) and U (with D on the diagonal) densely, compare L U with A
  Eigen::MatrixXd L = Eigen::MatrixXd::Identity(16, 16), Uu = Eigen::MatrixXd::Zero(16, 16), Ad = Uu;
  for (int r = 0; r < 4; ++r)
    for (int c : pat[r]) {
      Ad.block<4, 4>(4 * r, 4 * c) = at(A, r, c);
      if (c < r) L.block<4, 4>(4 * r, 4 * c) = M.block(r, c);
      else if (c == r) Uu.block<4, 4>(4 * r, 4 * c) = M.block(r, c).inverse();
      else Uu.block<4, 4>(4 * r, 4 * c) = M.block(r, c);
    }
  const Eigen::MatrixXd LU = L * Uu;
  for (int r = 0; r < 4; ++r)
    for (int c : pat[r]) EXPECT_LT((LU.block<4, 4>(4 * r, 4 * c) - Ad.block<4, 4>(4 * r, 4 * c)).norm(), 1e-12);
  const double fill = LU.block<4, 4>(4, 8).norm();
  EXPECT_GT(fill, 1e-3);  // the dropped fill: L U differs from A = 0 there
}

namespace {

// A nonsymmetric block system: 1D convection-diffusion chain of 4 x 4 blocks with random couplings.
BlockMatrix<4> chain(int n, unsigned seed) {
  std::vector<std::vector<int>> pat(n);
  for (int r = 0; r < n; ++r)
    for (int c = std::max(0, r - 2); c <= std::min(n - 1, r + 2); ++c) pat[r].push_back(c);
  BlockMatrix<4> A = from_pattern<4>(pat);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int r = 0; r < n; ++r)
    for (int c : pat[r]) {
      BlockMatrix<4>::Block B = BlockMatrix<4>::Block::NullaryExpr([&]() { return 0.3 * U(rng); });
      if (c == r) B += 4.0 * BlockMatrix<4>::Block::Identity();
      if (c == r - 1) B -= 2.5 * BlockMatrix<4>::Block::Identity();  // upwind convection
      if (c == r + 1) B -= 0.5 * BlockMatrix<4>::Block::Identity();
      at(A, r, c) = B;
    }
  return A;
}

}  // namespace

// A real-form matrix of 8x8 blocks [[X, Y], [-Y, X]] (random X, Y = omega I on the diagonal blocks and random
// elsewhere): its complex-form BILU(0), that of X - i Y, is the same map as BILU0<8>; a block off that form is
// detected.
TEST(BILU0, TheComplexFormIsTheSameMapAsTheRealForm) {
  const int n = 200;
  const BlockMatrix<4> X = chain(n, 7), Y = chain(n, 8);
  BlockMatrix<8> C = X.same_pattern<8>();
  for (int r = 0; r < n; ++r)
    for (int k = C.row_ptr[r]; k < C.row_ptr[r + 1]; ++k) {
      const BlockMatrix<4>::Block y = k == C.diag[r] ? BlockMatrix<4>::Block(0.7 * BlockMatrix<4>::Block::Identity()) : BlockMatrix<4>::Block(0.2 * Y.val[k]);
      C.val[k] << X.val[k], y, -y, X.val[k];
    }
  ASSERT_TRUE(ComplexFormBILU0::has_complex_form(C));
  const BILU0<8> real_form(C);
  ComplexFormBILU0 complex_form;
  complex_form.factor(C);
  const VectorXd r = VectorXd::LinSpaced(8 * n, -1, 2).array().sin();
  VectorXd zr(8 * n), zc(8 * n);
  real_form.apply(r.data(), zr.data());
  complex_form.apply(r.data(), zc.data());
  EXPECT_LT((zc - zr).lpNorm<Eigen::Infinity>(), 1e-13 * zr.lpNorm<Eigen::Infinity>());
  C.val[C.diag[3]](4, 0) += 1e-9;  // one entry off the form
  EXPECT_FALSE(ComplexFormBILU0::has_complex_form(C));
  // Y = w I on the diagonal only, X shifted by s there: the same from the 4x4 X and d = s + i w
  const double s = 0.3, w = 0.7;
  for (int r = 0; r < n; ++r)
    for (int k = C.row_ptr[r]; k < C.row_ptr[r + 1]; ++k) {
      const bool d = k == C.diag[r];
      const BlockMatrix<4>::Block y = d ? BlockMatrix<4>::Block(w * BlockMatrix<4>::Block::Identity()) : BlockMatrix<4>::Block::Zero();
      const BlockMatrix<4>::Block x = X.val[k] - (d ? s : 0.0) * BlockMatrix<4>::Block::Identity();
      C.val[k] << x, y, -y, x;
    }
  const BILU0<8> shifted_real(C);
  ComplexFormBILU0 shifted;
  shifted.factor(X, {s, w});
  shifted_real.apply(r.data(), zr.data());
  shifted.apply(r.data(), zc.data());
  EXPECT_LT((zc - zr).lpNorm<Eigen::Infinity>(), 1e-13 * zr.lpNorm<Eigen::Infinity>());
}

TEST(Krylov, AllMethodsSolveANonsymmetricBlockSystem) {
  const Comm self(MPI_COMM_SELF);
  const int n = 300;
  const BlockMatrix<4> A = chain(n, 11);
  BILU0<4> ilu(A);
  auto op = [&](const VectorXd& x, VectorXd& y) {
    y.resize(x.size());
    multiply(A, x.data(), y.data());
  };
  auto prec = [&](const VectorXd& r, VectorXd& z) {
    z.resize(r.size());
    ilu.apply(r.data(), z.data());
  };
  auto none = [](const VectorXd& r, VectorXd& z) { z = r; };
  VectorXd xref = VectorXd::LinSpaced(4 * n, -1, 2), b(4 * n);
  op(xref, b);
  for (KrylovMethod which : {KrylovMethod::tfqmr, KrylovMethod::gmres, KrylovMethod::cgs}) {
    const char* method = name(which);
    KrylovParams p;
    p.method = which;
    p.rtol = 1e-10;
    p.max_iterations = 2000;
    VectorXd x = VectorXd::Zero(4 * n);
    KrylovResult r = krylov_solve(op, prec, b, x, p, self);
    EXPECT_TRUE(r.converged) << method << ": " << r.reason;
    EXPECT_LT(r.true_residual, 1e-10) << method;
    EXPECT_LT((x - xref).norm() / xref.norm(), 1e-8) << method;
    VectorXd x2 = VectorXd::Zero(4 * n);
    KrylovResult r2 = krylov_solve(op, none, b, x2, p, self);
    EXPECT_TRUE(r2.converged) << method << " unpreconditioned: " << r2.reason;
    EXPECT_LT(r.iterations, r2.iterations) << method << ": BILU(0) should cut the iterations";
  }
}

TEST(Krylov, GmresKeepsAsManyVectorsAsItsRestartSays) {
  // GMRES(m): a basis kept longer never needs more iterations, and on a system of spread spectrum
  // (eigenvalues 1 .. 1000) a short one needs many more (the restart is honoured); the same solution.
  // A restart past the iterations needed (20000: full GMRES) takes GMRES(400)'s iterations exactly,
  // its Hessenberg matrix grown as used (from 64 columns) instead of 20000 x 20000 allocated.
  const Comm self(MPI_COMM_SELF);
  const int n = 1200;
  const VectorXd d = VectorXd::LinSpaced(n, 1.0, 1000.0);
  auto op = [&](const VectorXd& x, VectorXd& y) { y = d.cwiseProduct(x); };
  auto none = [](const VectorXd& r, VectorXd& z) { z = r; };
  VectorXd xref = VectorXd::LinSpaced(n, -1, 2), b(n);
  op(xref, b);
  std::vector<int> its;
  for (int m : {5, 30, 400, 20000}) {
    KrylovParams p;
    p.method = KrylovMethod::gmres;
    p.rtol = 1e-10;
    p.max_iterations = 20000;
    p.restart = m;
    VectorXd x = VectorXd::Zero(n);
    const KrylovResult r = krylov_solve(op, none, b, x, p, self);
    EXPECT_TRUE(r.converged) << "GMRES(" << m << "): " << r.reason;
    EXPECT_LT((x - xref).norm() / xref.norm(), 1e-6) << "GMRES(" << m << ")";  // condition 1000 x rtol
    its.push_back(r.iterations);
  }
  EXPECT_GT(its[0], 2 * its[2]) << its[0] << " " << its[1] << " " << its[2];
  EXPECT_LE(its[2], its[1]);
  EXPECT_GT(its[2], 128);  // past two growths of the Hessenberg matrix
  EXPECT_LT(its[2], 400);
  EXPECT_EQ(its[3], its[2]);
}
