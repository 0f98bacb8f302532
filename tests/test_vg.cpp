// The damping diagram's pieces on problems with known answers: the complex shift-invert Arnoldi
// (with and without the Schur-complement border) on a block-triangular matrix whose eigenvalues are
// known, the crossing interpolation on a cubic (exact), the LO:HI:N parser's refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "blocks/error.hpp"
#include "src/flutter/arnoldi.hpp"
#include "src/flutter/vg.hpp"

using namespace hopf;
using Complex = std::complex<double>;

namespace {

// [[F, C], [0, S]]: F block-diagonal 2x2 [[a, b], [-b, a]] (eigenvalues a +- i b) plus an upper band
// coupling the blocks (block triangular: the eigenvalues stay), C four dense columns, S a 4x4 block
// with eigenvalues -0.3 +- 0.9 i and -0.5 +- 1.7 i.
Eigen::SparseMatrix<double> known_matrix(int pairs, std::vector<Complex>& eig) {
  const int nf = 2 * pairs, n = nf + 4;
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < pairs; ++k) {
    const double a = -0.05 - 0.01 * k, b = 0.2 + 0.037 * k;
    const int i = 2 * k;
    t.emplace_back(i, i, a), t.emplace_back(i, i + 1, b), t.emplace_back(i + 1, i, -b), t.emplace_back(i + 1, i + 1, a);
    if (k + 1 < pairs) t.emplace_back(i, i + 2, 0.3), t.emplace_back(i + 1, i + 3, -0.2);
    eig.push_back({a, b});
    for (int c = 0; c < 4; ++c) t.emplace_back(i, nf + c, 0.1 * (c + 1)), t.emplace_back(i + 1, nf + c, -0.05 * c);
  }
  const double S[4][4] = {{-0.3, 0.9, 0, 0}, {-0.9, -0.3, 0, 0}, {0, 0, -0.5, 1.7}, {0, 0, -1.7, -0.5}};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      if (S[r][c] != 0) t.emplace_back(nf + r, nf + c, S[r][c]);
  eig.push_back({-0.3, 0.9}), eig.push_back({-0.5, 1.7});
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

}  // namespace

TEST(Arnoldi, FindsTheEigenvaluesNearestTheShift) {
  std::vector<Complex> eig;
  const Eigen::SparseMatrix<double> A = known_matrix(100, eig);
  for (Complex sigma : {Complex(0, 0.9), Complex(-0.1, 2.5), Complex(-0.45, 1.6)}) {
    std::vector<Complex> want = eig;  // the three nearest sigma (Im > 0)
    std::sort(want.begin(), want.end(), [&](Complex a, Complex b) { return std::abs(a - sigma) < std::abs(b - sigma); });
    for (int border : {0, 4}) {
      const ShiftInvert op(A, sigma, border);
      ASSERT_TRUE(op.ok());
      const std::vector<ComplexEigenpair> got = eigenpairs_near(A, op, 3);
      ASSERT_EQ(got.size(), 3u) << "sigma " << sigma << ", border " << border;
      for (int k = 0; k < 3; ++k) {
        EXPECT_LT(std::abs(got[size_t(k)].lambda - want[size_t(k)]), 1e-9) << got[size_t(k)].lambda << " vs " << want[size_t(k)];
        EXPECT_LT(got[size_t(k)].residual, 1e-9);
        EXPECT_NEAR(got[size_t(k)].v.norm(), 1.0, 1e-12);
      }
    }
  }
}

TEST(Arnoldi, BorderUpdateEqualsANewFactorisation) {
  std::vector<Complex> eig;
  Eigen::SparseMatrix<double> A = known_matrix(50, eig);
  const Complex sigma(0, 1.0);
  ShiftInvert kept(A, sigma, 4);
  const int n = int(A.rows());
  A.coeffRef(n - 3, n - 4) = -1.2, A.coeffRef(n - 1, n - 2) = -2.1;  // the border changes (as A_ss with Ubar)
  kept.set_border(A);
  const ShiftInvert fresh(A, sigma, 4);
  Eigen::VectorXcd b = Eigen::VectorXcd::LinSpaced(n, Complex(1, 0), Complex(-1, 2));
  EXPECT_LT((kept.solve(b) - fresh.solve(b)).norm(), 1e-12 * fresh.solve(b).norm());
  Eigen::SparseMatrix<Complex> Bc = A.cast<Complex>();
  for (int i = 0; i < n; ++i) Bc.coeffRef(i, i) -= sigma;
  EXPECT_LT((Bc * kept.solve(b) - b).norm(), 1e-11 * b.norm());  // (A - sigma I) x = b
}

TEST(Vg, CrossingsOfACubicAreExact) {
  VgMode rising, falling;
  for (int k = 0; k < 12; ++k) {
    const double u = 1.0 + 0.07 * k;
    VgSample s;
    s.ubar = u;
    s.lambda = {(u - 1.3) * (1 + u) * (2 - u), 2 * u};  // zero at 1.3 (and 2: not reached)
    rising.samples.push_back(s);
    s.lambda = {-(u - 1.55) * (u + 3), 3 - u};
    falling.samples.push_back(s);
  }
  const std::vector<VgCrossing> c = find_crossings({rising, falling});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].ubar, 1.3, 1e-13);
  EXPECT_NEAR(c[0].omega, 2.6, 1e-12);
  EXPECT_TRUE(c[0].destabilising);
  EXPECT_EQ(c[0].mode, 0);
  EXPECT_NEAR(c[1].ubar, 1.55, 1e-13);
  EXPECT_NEAR(c[1].omega, 1.45, 1e-12);
  EXPECT_FALSE(c[1].destabilising);
  EXPECT_EQ(c[1].mode, 1);
}

TEST(Vg, RangeParser) {
  const std::vector<double> u = parse_range("1.5:2:6", "--ubar");
  ASSERT_EQ(u.size(), 6u);
  EXPECT_DOUBLE_EQ(u[0], 1.5);
  EXPECT_DOUBLE_EQ(u[5], 2.0);
  EXPECT_NEAR(u[1], 1.6, 1e-15);
  EXPECT_EQ(parse_range("2:1:3", "--ubar")[1], 1.5);  // decreasing is allowed
  for (const char* bad : {"1:2", "1:2:1", "0:2:3", "1:1:3", "1:inf:3", "a:2:3", "1:2:3:4", "1,2,3"})
    EXPECT_THROW(parse_range(bad, "--ubar"), Error) << bad;
}
