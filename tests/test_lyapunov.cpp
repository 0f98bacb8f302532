// The first Lyapunov coefficient (src/flutter/lyapunov.hpp) on systems whose l1 is known in closed form:
// the Hopf normal form (cubic terms only), a planar system with quadratic and cubic terms (the
// Guckenheimer-Holmes formula, eq. 3.4.11), and the pitch-plunge section of eq. (8) with linear
// quasi-steady aerodynamics and the cubic pitch spring (B = 0: l1 from C and the dense eigenvectors).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "src/flutter/linear_theory.hpp"
#include "src/flutter/lyapunov.hpp"
#include "src/structure/structure_model.hpp"

using namespace hopf;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// dw/dt = F(w, u) about the equilibrium w = 0, everything on rank 0.
class DenseSystem : public HopfNonlinearity {
 public:
  DenseSystem(std::function<VectorXd(const VectorXd&)> F, MatrixXd A, MatrixXd A_u)
      : F_(std::move(F)), A_(std::move(A)), Au_(std::move(A_u)) {}
  const Comm& comm() const override { return comm_; }
  Eigen::SparseMatrix<double> jacobian() override { return A_.sparseView(); }
  Eigen::VectorXcd dA_dubar(const Eigen::VectorXcd& x) const override { return Au_.cast<std::complex<double>>() * x; }
  std::vector<VectorXd> residual_along(const VectorXd& v, const std::vector<double>& t) override {
    std::vector<VectorXd> out;
    for (double tk : t) out.push_back(F_(tk * v));
    return out;
  }

 private:
  std::function<VectorXd(const VectorXd&)> F_;
  MatrixXd A_, Au_;
  Comm comm_;
};

}  // namespace

TEST(Lyapunov, HopfNormalForm) {
  // z' = (beta + i w) z + c z |z|^2, z = x + i y, at beta = 0: with <q, q> = 1 (q = (1, -i) / sqrt 2, z = sqrt 2 z_q)
  // l1 = 2 Re(c) / w; the limit cycle r^2 = -beta / Re(c) has x amplitude sqrt(beta / -Re c)
  for (double cr : {-0.7, 0.45}) {
    const double w = 1.3, ci = 0.25;
    auto F = [&](const VectorXd& s) {
      const double x = s[0], y = s[1], r2 = x * x + y * y;
      VectorXd f(2);
      f << -w * y + (cr * x - ci * y) * r2, w * x + (ci * x + cr * y) * r2;
      return f;
    };
    MatrixXd A(2, 2);
    A << 0, -w, w, 0;
    DenseSystem s(F, A, MatrixXd::Identity(2, 2));
    const Lyapunov L = first_lyapunov(s, w);
    EXPECT_NEAR(L.omega, w, 1e-12);
    EXPECT_NEAR(L.l1, 2 * cr / w, 1e-8 * std::abs(2 * cr / w));
    EXPECT_EQ(L.criticality, cr < 0 ? "supercritical" : "subcritical");
    EXPECT_NEAR(L.dlambda_dubar.real(), 1.0, 1e-12);
    EXPECT_NEAR(L.dlambda_dubar.imag(), 0.0, 1e-12);
    EXPECT_NEAR(L.amplitude_coefficient[0], 1 / std::sqrt(std::abs(cr)), 1e-8);
  }
}

TEST(Lyapunov, PlanarSystemWithQuadraticTermsMatchesGuckenheimerHolmes) {
  // x' = -w y + f(x, y), y' = w x + g(x, y): 16 a = f_xxx + f_xyy + g_xxy + g_yyy
  //   + [f_xy (f_xx + f_yy) - g_xy (g_xx + g_yy) - f_xx g_xx + f_yy g_yy] / w,  and l1 = 2 a / w (<q, q> = 1)
  const double w = 0.8;
  const double f20 = 0.6, f11 = -0.5, f02 = 0.35, f30 = 0.3, f12 = -0.2;  // f = f20 x^2 + f11 xy + f02 y^2 + f30 x^3 + f12 x y^2
  const double g20 = -0.4, g11 = 0.7, g02 = 0.9, g21 = -0.25, g03 = 0.15;  // g = ... + g21 x^2 y + g03 y^3
  auto F = [&](const VectorXd& s) {
    const double x = s[0], y = s[1];
    VectorXd r(2);
    r << -w * y + f20 * x * x + f11 * x * y + f02 * y * y + f30 * x * x * x + f12 * x * y * y,
        w * x + g20 * x * x + g11 * x * y + g02 * y * y + g21 * x * x * y + g03 * y * y * y;
    return r;
  };
  const double fxx = 2 * f20, fxy = f11, fyy = 2 * f02, fxxx = 6 * f30, fxyy = 2 * f12;
  const double gxx = 2 * g20, gxy = g11, gyy = 2 * g02, gxxy = 2 * g21, gyyy = 6 * g03;
  const double a = (fxxx + fxyy + gxxy + gyyy + (fxy * (fxx + fyy) - gxy * (gxx + gyy) - fxx * gxx + fyy * gyy) / w) / 16;
  MatrixXd A(2, 2);
  A << 0, -w, w, 0;
  DenseSystem s(F, A, MatrixXd::Identity(2, 2));
  const Lyapunov L = first_lyapunov(s, w);
  EXPECT_NEAR(L.l1, 2 * a / w, 1e-8 * std::abs(2 * a / w)) << "a = " << a;
}

TEST(Lyapunov, PitchPlungeWithCubicSpringAndQuasiSteadyAerodynamics) {
  StructureParams p;
  p.mu_s = 10;
  const double mach = 0.5;
  for (double k3 : {40.0, -15.0}) {  // hardening: supercritical; softening: subcritical
    p.k_alpha3 = k3;
    const StructureModel S(p);
    const LinearEstimate e = linear_flutter_estimate(S, mach);
    ASSERT_TRUE(e.found);
    const double u = e.ubar;
    const Eigen::Matrix4d A = quasi_steady_A(S, mach, u);
    const double a = 2.0 * M_PI / std::sqrt(1.0 - mach * mach);
    const Eigen::Vector4d dCl(0.0, -a, a, 0.0), dCm = (p.x_ea - 0.25) * dCl;
    auto F = [&](const VectorXd& w) {  // eq. (8) with the cubic spring, the quasi-steady loads
      const Eigen::Vector4d ws = w;
      return VectorXd(S.residual(ws, dCl.dot(ws), dCm.dot(ws), u));
    };
    DenseSystem s(F, A, S.A_mu(u));
    const Lyapunov L = first_lyapunov(s, e.omega);
    // closed form: N(w) = n alpha^3, n = -K_32 k3 M^-1 e_3, so B = 0 and C(q, q, qbar) = 6 n |q_a|^2 q_a:
    // l1 = 3 |q_a|^2 Re(q_a p^H n) / omega, q and p from the dense eigenvectors
    Eigen::EigenSolver<Eigen::Matrix4d> right(A), left(A.transpose());
    int i = 0, j = 0;
    for (int k = 0; k < 4; ++k) {
      if (std::abs(right.eigenvalues()[k] - std::complex<double>(0, e.omega)) < 1e-6) i = k;
      if (std::abs(left.eigenvalues()[k] - std::complex<double>(0, -e.omega)) < 1e-6) j = k;
    }
    const Eigen::Vector4cd q = right.eigenvectors().col(i).normalized();
    Eigen::Vector4cd pl = left.eigenvectors().col(j);
    pl /= std::conj(pl.dot(q));  // p^H q = 1
    const Eigen::Vector4d n = -S.stiffness(u)(3, 2) * k3 * S.mass().lu().solve(Eigen::Vector4d(0, 0, 0, 1));
    const double l1 = 3 * std::norm(q[kAlpha]) * (q[kAlpha] * pl.dot(n.cast<std::complex<double>>())).real() / e.omega;
    EXPECT_NEAR(L.l1, l1, 1e-6 * std::abs(l1)) << "k_alpha3 = " << k3;
    EXPECT_EQ(L.criticality, k3 > 0 ? "supercritical" : "subcritical");
    // the transversality against central differences of the dense eigenvalue in Ubar
    auto lam = [&](double uu) {
      Eigen::EigenSolver<Eigen::Matrix4d> es(quasi_steady_A(S, mach, uu));
      std::complex<double> best = es.eigenvalues()[0];
      for (int k = 1; k < 4; ++k)
        if (std::abs(es.eigenvalues()[k] - std::complex<double>(0, e.omega)) < std::abs(best - std::complex<double>(0, e.omega)))
          best = es.eigenvalues()[k];
      return best;
    };
    const std::complex<double> d = (lam(u * (1 + 1e-6)) - lam(u * (1 - 1e-6))) / (2e-6 * u);
    EXPECT_NEAR(L.dlambda_dubar.real(), d.real(), 1e-6 * std::abs(d));
    EXPECT_NEAR(L.dlambda_dubar.imag(), d.imag(), 1e-6 * std::abs(d));
    EXPECT_GT(L.dlambda_dubar.real(), 0);  // the mode goes unstable as Ubar grows
  }
}
