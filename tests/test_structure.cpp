// The structural model eq. (8) and the grid motion eq. (9)-(10): wind-off eigenvalues on the imaginary
// axis at the natural frequencies, A_mu against finite differences, the sign conventions of DESIGN.md s1.
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/cmesh.hpp"
#include "src/flutter/linear_theory.hpp"
#include "src/structure/grid_motion.hpp"
#include "src/structure/structure_model.hpp"

using namespace hopf;

TEST(Structure, WindOffEigenvaluesArePurelyImaginary) {
  StructureParams p;  // Table 1
  const StructureModel S(p);
  for (double ubar : {0.5, 1.6, 4.0}) {
    Eigen::EigenSolver<Eigen::Matrix4d> es(S.A_ss_structural(ubar));
    std::vector<double> w;
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(es.eigenvalues()[k].real(), 0.0, 1e-12);
      if (es.eigenvalues()[k].imag() > 0) w.push_back(es.eigenvalues()[k].imag());
    }
    ASSERT_EQ(w.size(), 2u);
    // with x_alpha = 0 the frequencies would be 2 w_r / Ubar (plunge) and 2 / Ubar (pitch); the coupling
    // x_alpha spreads them apart: below and above
    std::sort(w.begin(), w.end());
    EXPECT_LT(w[0], 2 * p.omega_r / ubar);
    EXPECT_GT(w[1], 2.0 / ubar);
  }
  p.x_alpha = 0.0;
  const StructureModel S0(p);
  Eigen::EigenSolver<Eigen::Matrix4d> es(S0.A_ss_structural(2.0));
  double wmin = 1e9, wmax = 0;
  for (int k = 0; k < 4; ++k) wmin = std::min(wmin, std::abs(es.eigenvalues()[k].imag())), wmax = std::max(wmax, std::abs(es.eigenvalues()[k].imag()));
  EXPECT_NEAR(wmin, 2 * p.omega_r / 2.0, 1e-12);  // omega / omega_alpha = omega Ubar / 2
  EXPECT_NEAR(wmax, 1.0, 1e-12);
}

TEST(Structure, LiftPushesUpAndAmuMatchesFiniteDifferences) {
  const StructureModel S(StructureParams{});
  const Eigen::Vector4d r = S.residual(Eigen::Vector4d::Zero(), 0.1, 0.0, 2.0);
  EXPECT_GT(r[kHdot], 0.0);  // positive lift accelerates h (positive up)
  const double u = 1.7, h = 1e-6;
  const Eigen::Matrix4d fd = (S.A_ss_structural(u + h) - S.A_ss_structural(u - h)) / (2 * h);
  EXPECT_LT((fd - S.A_mu(u)).norm(), 1e-8 * fd.norm());
}

TEST(Structure, CubicPitchSpringAndItsTangent) {
  StructureParams p;
  const StructureModel linear(p);
  p.k_alpha3 = 40.0;  // hardening
  const StructureModel cubic(p);
  const double ubar = 1.7, CL = 0.03, CM = -0.01;
  const Eigen::Vector4d ws(0.01, -0.02, 0.15, 0.05);
  // the residual: the linear one plus M^-1 times the extra spring moment -K_32 k alpha^3 in the last row
  const Eigen::Vector4d extra = cubic.residual(ws, CL, CM, ubar) - linear.residual(ws, CL, CM, ubar);
  const Eigen::Vector4d moment = cubic.mass() * extra;
  EXPECT_NEAR(moment[3], -cubic.stiffness(ubar)(3, 2) * 40.0 * std::pow(0.15, 3), 1e-15);
  EXPECT_NEAR(moment.head(3).norm(), 0.0, 1e-15);
  // the tangent against central differences of the residual
  const Eigen::Matrix4d A = cubic.A_ss_structural(ubar, ws);
  for (int j = 0; j < 4; ++j) {
    const double h = 1e-6;
    Eigen::Vector4d a = ws, b = ws;
    a[j] += h, b[j] -= h;
    const Eigen::Vector4d fd = (cubic.residual(a, CL, CM, ubar) - cubic.residual(b, CL, CM, ubar)) / (2 * h);
    EXPECT_LT((fd - A.col(j)).norm(), 1e-8) << "column " << j;
  }
  // about alpha = 0 nothing changes: the Hopf point does not see the cubic spring
  EXPECT_EQ(cubic.A_ss_structural(ubar, Eigen::Vector4d::Zero()), linear.A_ss_structural(ubar));
  EXPECT_EQ(linear.A_ss_structural(ubar, ws), linear.A_ss_structural(ubar));
}

TEST(GridMotion, PitchRaisesTheLeadingEdgeAndSpeedsAreTheTimeDerivative) {
  const auto g = coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), 8);
  const double xea = 0.4, yea = 0.0;
  Eigen::Vector4d ws(0.02, 0.3, 0.05, -0.7);  // h, hdot, alpha, alphadot
  const GridState m = moved_grid(g, ws, xea, yea);
  const Block& a = m.points[1];
  const int le = (a.ni - 1) / 2;
  EXPECT_GT(a.Y(le, 0), 0.02);          // alpha > 0 raises the leading edge above h
  EXPECT_LT(a.Y(0, 0), 0.02);           // and lowers the trailing edge
  // positions advanced by dt with the state's rates: finite differences give the stored speeds
  const double dt = 1e-6;
  Eigen::Vector4d wp = ws, wm = ws;
  wp[kH] += dt * ws[kHdot], wp[kAlpha] += dt * ws[kAlphadot];
  wm[kH] -= dt * ws[kHdot], wm[kAlpha] -= dt * ws[kAlphadot];
  const GridState p = moved_grid(g, wp, xea, yea), q = moved_grid(g, wm, xea, yea);
  for (size_t b = 0; b < g.size(); ++b)
    for (size_t k = 0; k < g[b].x.size(); k += 7) {
      EXPECT_NEAR((p.points[b].x[k] - q.points[b].x[k]) / (2 * dt), m.xdot[b][k], 1e-6);
      EXPECT_NEAR((p.points[b].y[k] - q.points[b].y[k]) / (2 * dt), m.ydot[b][k], 1e-6);
    }
}

TEST(LinearTheory, QuasiSteadyEstimateIsAHopfPoint) {
  const StructureModel S(StructureParams{});
  const LinearEstimate e = linear_flutter_estimate(S, 0.5);
  ASSERT_TRUE(e.found);
  Eigen::EigenSolver<Eigen::Matrix4d> es(quasi_steady_A(S, 0.5, e.ubar));
  double best = 1e9;
  for (int k = 0; k < 4; ++k)
    best = std::min(best, std::abs(es.eigenvalues()[k] - std::complex<double>(0.0, e.omega)));
  EXPECT_LT(best, 1e-8);
}
