// Pseudo-arclength continuation of a Hopf curve (src/hopf/continuation.hpp) on a problem whose curve is
// known in closed form and turns back on itself. The equilibrium moves with both parameters, so the
// general system's every piece is used (R_mu, R_nu, the second derivative B):
//   fluid: a distributed, damped chain of 256 cells of 4 unknowns (as test_hopf_toy.cpp) in which one
//          unknown z (cell 0) obeys dz/dt = -2 z - z^3 + H(mu, nu), H = nu - F(mu), F(mu) = x^3 - 0.75 x,
//          x = mu - 2, and the others dx/dt = L x + A_fs y;
//   border: dy/dt = (z I + omega(mu) J) y, y = (y1, y2), J = [[0, -1], [1, 0]], omega(mu) = omega0
//           exp(slope (mu - 2)) (slope 0 but in the test of omega in the arclength).
// The equilibrium is z0 with z0^3 + 2 z0 = H, the rest 0; the border's eigenvalues are z0 +- i omega(mu),
// so the Hopf curve is z0 = 0: nu = F(mu), omega = omega(mu). As a function of nu it is multivalued on
// (-0.25, 0.25) with folds at mu = 1.5 (nu = 0.25, largest) and mu = 2.5 (nu = -0.25, smallest).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "src/hopf/continuation.hpp"
#include "tests/toy_chain.hpp"

using namespace hopf;

namespace {

const int kCells = 256;
const double kOmega0 = 0.8;
double F(double mu) { return std::pow(mu - 2, 3) - 0.75 * (mu - 2); }
double dF(double mu) { return 3 * std::pow(mu - 2, 2) - 0.75; }

const double kRadius = 0.5;
// The spur's curves: the curve mu = m(nu) = 2 - 1.5 (sqrt(nu^2 + e^2) - nu), rising with slope 3 to a
// bend at nu = 0 (width e) and flat at mu = 2 after it, and below it the ellipse E(mu, nu) = 0,
// E = ((nu - nu_c) / a)^2 + ((mu - mu_c) / b)^2 - 1, whose top lies just below the flat part and whose bottom
// below mu = 0 (no Hopf point with mu <= 0 is taken: its arc above mu = 0 has a dead end at either side).
const double kBend = 0.02, kEllNu = 0.1, kEllA = 0.15, kEllMu = 0.9, kEllB = 1.07;
double m_spur(double nu) { return 2 - 1.5 * (std::sqrt(nu * nu + kBend * kBend) - nu); }
double dm_spur(double nu) { return 1.5 * (1 - nu / std::sqrt(nu * nu + kBend * kBend)); }
double E_spur(double mu, double nu) { return std::pow((nu - kEllNu) / kEllA, 2) + std::pow((mu - kEllMu) / kEllB, 2) - 1; }
// The sharp peak's curve mu = p(nu): slope 350 up to a top at nu = 0 (mu = 2, rounded over a width of 1e-7,
// far below the trace's min_step), slope -1800 down to nu = 0.0005 (rounded over 5e-5), then flat at mu = 1.1:
// the medium light boundary's spike at M 0.8989097 in the trace's scaled plane (Ubar / 10 rising by 3.5e-4 and
// falling by 1.8e-3 per 1e-6 in Mach), p = 2 + a nu + b (sqrt(nu^2 + e0^2) - e0) + c (sqrt((nu - n1)^2 + e1^2) -
// sqrt(n1^2 + e1^2)) with a - b - c = 350, a + b - c = -1800, a + b + c = 0.
const double kPeakA = 175, kPeakB = -1075, kPeakC = 900, kPeakE0 = 1e-7, kPeakN1 = 5e-4, kPeakE1 = 5e-5;
double m_peak(double nu) {
  return 2 + kPeakA * nu + kPeakB * (std::hypot(nu, kPeakE0) - kPeakE0) +
         kPeakC * (std::hypot(nu - kPeakN1, kPeakE1) - std::hypot(kPeakN1, kPeakE1));
}
double dm_peak(double nu) { return kPeakA + kPeakB * nu / std::hypot(nu, kPeakE0) + kPeakC * (nu - kPeakN1) / std::hypot(nu - kPeakN1, kPeakE1); }
// The Hopf curve H(mu, nu) = 0: the S-curve nu = F(mu), the circle nu^2 + (mu - 2)^2 = kRadius^2 (a
// closed curve, folds at (-0.5, 2) and (0.5, 2)), the curve with a spur, (mu - m(nu)) E(mu, nu) = 0, or
// the sharp peak mu = p(nu).
// The valley's curve mu = v(nu) = 2 + a (sqrt(nu^2 + e^2) - e) + c nu: slope a + c = 20 up from a bottom at
// nu = -c e / sqrt(a^2 - c^2) (rounded over e = 1e-4), slope c - a = -40 down to it: steeper coming down than
// going up, as the medium light boundary's valley at M 0.89868.
const double kValA = 30, kValC = -10, kValE = 1e-4;
double m_valley(double nu) { return 2 + kValA * (std::hypot(nu, kValE) - kValE) + kValC * nu; }
double dm_valley(double nu) { return kValA * nu / std::hypot(nu, kValE) + kValC; }
enum class Shape { S, Circle, Spur, Peak, Valley };

class FoldToy : public EquilibriumProblem {
 public:
  explicit FoldToy(const Comm& comm, Shape shape = Shape::S, double omega_slope = 0.0)
      : comm_(comm), shape_(shape), omega_slope_(omega_slope) {
    A_ = toy_chain(comm, kCells, &first_);  // tests/toy_chain.hpp
    if (z_here())  // z couples to no other cell: its row and column off the diagonal are zero
      for (int r = 0; r < A_.rows; ++r)
        for (int k = A_.row_ptr[r]; k < A_.row_ptr[r + 1]; ++k)
          if (k != A_.diag[r] && (r == 0 || A_.col_local[k] == 0)) A_.val[k].row(0).setZero(), A_.val[k].col(0).setZero();
    const int nf = fluid_size();
    fs_.assign(2, VectorXd::Zero(nf));
    sf_.assign(2, VectorXd::Zero(nf));
    for (int c = 0; c < nf / 4; ++c) {
      const double g = first_ + c;
      fs_[0][4 * c + 1] = 0.3 * std::sin(0.1 * g), fs_[1][4 * c + 2] = 0.3 * std::cos(0.07 * g);
    }
    w0_ = VectorXd::Zero(a_size());
    set_equilibrium(w0_);
  }
  bool z_here() const { return first_ == 0; }  // cell 0 is rank 0's
  const Comm& comm() const override { return comm_; }
  int fluid_size() const override { return 4 * A_.rows; }
  int border_size() const override { return 2; }
  int normalisation_index() const override { return 0; }
  void apply_A(double mu, const VectorXd& x, VectorXd& y) override {
    const int nf = fluid_size();
    std::vector<double> xs(3, 0.0);  // the border's x and x_z, on every rank
    if (comm_.root()) xs = {x[nf], x[nf + 1], x[0]};
    comm_.broadcast(xs);
    y.resize(x.size());
    multiply(A_, x.data(), y.data());
    y.head(nf) += xs[0] * fs_[0] + xs[1] * fs_[1];
    if (comm_.root()) y.tail(2) = A_ss(mu) * Eigen::Vector2d(xs[0], xs[1]) + xs[2] * y0_;
  }
  void apply_Amu(double mu, const VectorXd& x, VectorXd& y) override {  // the border's omega'(mu) J
    std::vector<double> xs(2, 0.0);
    if (comm_.root()) xs = {x[fluid_size()], x[fluid_size() + 1]};
    comm_.broadcast(xs);
    y = VectorXd::Zero(x.size());
    if (comm_.root()) y.tail(2) = omega_slope_ * omega_at(mu) * Eigen::Vector2d(-xs[1], xs[0]);
  }
  double omega_at(double mu) const { return kOmega0 * std::exp(omega_slope_ * (mu - 2)); }
  const BlockMatrix<4>& Abar_ff() const override { return A_; }
  const std::vector<VectorXd>& A_fs() const override { return fs_; }
  const std::vector<VectorXd>& A_sf() const override { return sf_; }
  Eigen::MatrixXd A_ss(double mu) const override {
    Eigen::MatrixXd m(2, 2);
    const double w = omega_at(mu);
    m << z0_, -w, w, z0_;
    return m;
  }
  void apply_Abar_ff(const double* xf, double* yf) const override { multiply(A_, xf, yf); }

  const VectorXd& equilibrium() const override { return w0_; }
  void set_equilibrium(const VectorXd& w0) override {
    w0_ = w0;
    std::vector<double> v(3, 0.0);
    if (comm_.root()) v = {w0[0], w0[fluid_size()], w0[fluid_size() + 1]};
    comm_.broadcast(v);
    z0_ = v[0], y0_ = Eigen::Vector2d(v[1], v[2]);
    if (z_here()) {
      A_.val[A_.diag[0]](0, 0) = -2.0 - 3 * z0_ * z0_;
      sf_[0][0] = y0_[0], sf_[1][0] = y0_[1];
    }
  }
  void residual(double mu, VectorXd& r) override {
    apply_A(mu, w0_, r);  // the linear part; z's row: -2 z - z^3 + H, the border (z I + omega0 J) y
    if (z_here()) r[0] = -2 * z0_ - z0_ * z0_ * z0_ + H(mu);
    if (comm_.root()) r.tail(2) = A_ss(mu) * y0_;
  }
  void apply_Rmu(double mu, VectorXd& y) override {
    y = VectorXd::Zero(a_size());
    if (z_here()) y[0] = H_mu(mu);
    if (comm_.root()) y.tail(2) = omega_slope_ * omega_at(mu) * Eigen::Vector2d(-y0_[1], y0_[0]);
  }
  void second_derivative(double, const VectorXd& x, const VectorXd& y, VectorXd& out) override {
    out = VectorXd::Zero(x.size());
    const int nf = fluid_size();
    if (!comm_.root()) return;  // z and the border are rank 0's
    out[0] = -6 * z0_ * x[0] * y[0];
    out.tail(2) = x[0] * y.tail(2) + y[0] * x.tail(2);
    (void)nf;
  }
  bool settle(double mu) override {  // the exact equilibrium at (mu, nu)
    double z = 0;
    for (int k = 0; k < 60; ++k) z -= (z * z * z + 2 * z - H(mu)) / (3 * z * z + 2);
    VectorXd w = VectorXd::Zero(a_size());
    if (z_here()) w[0] = z;
    set_equilibrium(w);
    ++settles;
    return true;
  }
  bool has_nu() const override { return true; }
  double nu() const override { return nu_; }
  void set_nu(double nu) override { nu_ = nu; }
  void apply_Rnu(double mu, VectorXd& y) override {
    y = VectorXd::Zero(a_size());
    if (z_here()) y[0] = H_nu(mu);
  }
  double H(double mu) const {
    switch (shape_) {
      case Shape::S: return nu_ - F(mu);
      case Shape::Circle: return nu_ * nu_ + (mu - 2) * (mu - 2) - kRadius * kRadius;
      case Shape::Spur: break;
      case Shape::Peak: return mu - m_peak(nu_);
      case Shape::Valley: return mu - m_valley(nu_);
    }
    return (mu - m_spur(nu_)) * E_spur(mu, nu_);
  }
  double H_mu(double mu) const {
    switch (shape_) {
      case Shape::S: return -dF(mu);
      case Shape::Circle: return 2 * (mu - 2);
      case Shape::Spur: break;
      case Shape::Peak:
      case Shape::Valley: return 1.0;
    }
    return E_spur(mu, nu_) + (mu - m_spur(nu_)) * 2 * (mu - kEllMu) / (kEllB * kEllB);
  }
  double H_nu(double mu) const {
    switch (shape_) {
      case Shape::S: return 1.0;
      case Shape::Circle: return 2 * nu_;
      case Shape::Spur: break;
      case Shape::Peak: return -dm_peak(nu_);
      case Shape::Valley: return -dm_valley(nu_);
    }
    return -dm_spur(nu_) * E_spur(mu, nu_) + (mu - m_spur(nu_)) * 2 * (nu_ - kEllNu) / (kEllA * kEllA);
  }
  int settles = 0;

 private:
  Comm comm_;
  Shape shape_;
  double omega_slope_;
  int first_ = 0;
  BlockMatrix<4> A_;
  std::vector<VectorXd> fs_, sf_;
  VectorXd w0_;
  double z0_ = 0, nu_ = 0;
  Eigen::Vector2d y0_ = Eigen::Vector2d::Zero();
};

double mu_on_curve(double nu, double mu) {  // F(mu) = nu by Newton from mu
  for (int k = 0; k < 60; ++k) mu -= (F(mu) - nu) / dF(mu);
  return mu;
}

// The first point: the Hopf point at nu = -1 from a start off it (the eigenvector (i, 1) of the border).
CurvePoint first_point(FoldToy& pb, const HopfParams& hp, double nu = -1.0, double mu = 0.8, double omega = 0.7) {
  CurvePoint c;
  pb.set_nu(nu);
  pb.settle(mu);
  HopfState& s = c.state;
  s.nu = nu, s.mu = mu, s.omega = omega;
  s.P1 = VectorXd::Zero(pb.a_size()), s.P2 = VectorXd::Zero(pb.a_size());
  if (pb.comm().root()) s.P2[pb.fluid_size()] = 1.0, s.P1[pb.fluid_size() + 1] = -1.0;
  c.newton = solve_hopf_on_line(pb, s, ParameterLine{nu, mu, 0.0, 1.0}, hp);
  c.w0 = pb.equilibrium();
  return c;
}

// Every point of a trace along mu = m(nu) converged, Mach rising from point to point; the largest |mu - m(nu)|.
template <class Curve>
double offset_from_rising_curve(const TraceResult& t, Curve m) {
  double worst = 0;
  for (size_t k = 0; k < t.points.size(); ++k) {
    const CurvePoint& p = t.points[k];
    EXPECT_TRUE(p.newton.converged) << "point " << k << ": " << p.newton.reason;
    worst = std::max(worst, std::abs(p.state.mu - m(p.state.nu)));
    if (k > 0) {
      EXPECT_GT(p.state.nu, t.points[k - 1].state.nu) << "point " << k;
    }
  }
  return worst;
}

}  // namespace

TEST(TraceToy, ParabolaVertex) {
  const double mu[3] = {1.0, 1.3, 2.0};
  double nu[3];
  for (int i = 0; i < 3; ++i) nu[i] = 0.7 - 2.0 * (mu[i] - 1.45) * (mu[i] - 1.45);
  EXPECT_NEAR(parabola_vertex(mu, nu), 1.45, 1e-13);
  const double line[3] = {1.0, 2.0, 3.0}, x[3] = {1.0, 2.0, 3.0};
  EXPECT_TRUE(std::isnan(parabola_vertex(x, line)));
}

// A fixed-nu solve is the closed-form point; the trace from nu = -1 to 1 passes both folds without a
// jump (mu grows along the whole curve, no step longer than max_step), every point on nu = F(mu) to
// round-off, the folds located to 1e-6 of (0.25, 1.5) and (-0.25, 2.5), the end at nu = 1 exactly.
TEST(TraceToy, TheTracePassesBothFoldsOfAnSCurveAndLocatesThem) {
  const Comm comm;
  FoldToy pb(comm);
  HopfParams hp;
  hp.residual_drop = 10;
  CurvePoint c0 = first_point(pb, hp);
  ASSERT_TRUE(c0.newton.converged) << c0.newton.reason;
  EXPECT_NEAR(c0.state.mu, mu_on_curve(-1.0, 0.8), 1e-10);
  EXPECT_NEAR(c0.state.omega, kOmega0, 1e-10);
  TraceParams tp;
  tp.mu_scale = 1.0;
  tp.step = 0.05;
  tp.max_step = 0.2;
  tp.fold_tolerance = 1e-8;
  std::vector<CurveFold> folds;
  TraceEvents ev;
  ev.on_fold = [&](const CurveFold& f) { folds.push_back(f); };
  ev.say = [&](const std::string& s) {
    if (comm.root()) std::printf("%s\n", s.c_str());
  };
  const TraceResult t = trace_hopf_curve(pb, {c0}, 1.0, hp, tp, ev);
  ASSERT_TRUE(t.reached_end) << t.reason;
  ASSERT_GE(t.points.size(), 10u);
  double worst = 0;
  for (size_t k = 0; k < t.points.size(); ++k) {
    const CurvePoint& p = t.points[k];
    EXPECT_TRUE(p.newton.converged) << "point " << k << ": " << p.newton.reason;
    worst = std::max(worst, std::abs(p.state.nu - F(p.state.mu)));
    EXPECT_NEAR(p.state.omega, kOmega0, 1e-9) << "point " << k;
    if (k > 0) {
      const CurvePoint& q = t.points[k - 1];
      EXPECT_GT(p.state.mu, q.state.mu) << "point " << k << ": the trace went back along the curve";
      EXPECT_LE(std::hypot(p.state.nu - q.state.nu, p.state.mu - q.state.mu), 1.25 * tp.max_step) << "a jump at point " << k;
    }
  }
  if (comm.root()) std::printf("%zu points, largest |nu - F(mu)| %.3e\n", t.points.size(), worst);
  EXPECT_LT(worst, 1e-10);
  EXPECT_NEAR(t.points.back().state.nu, 1.0, 1e-14);
  EXPECT_NEAR(t.points.back().state.mu, mu_on_curve(1.0, 3.1), 1e-10);
  ASSERT_EQ(t.folds.size(), 2u);
  ASSERT_EQ(folds.size(), 2u);
  const double want_mu[2] = {1.5, 2.5}, want_nu[2] = {0.25, -0.25};
  for (int i = 0; i < 2; ++i) {
    const CurveFold& f = t.folds[i];
    if (comm.root())
      std::printf("fold %d: nu %.12f mu %.12f omega %.12f, %d solves, %s\n", i + 1, f.nu, f.mu, f.omega, f.solves, f.reason.c_str());
    EXPECT_TRUE(f.located) << f.reason;
    EXPECT_EQ(f.maximum, i == 0);
    EXPECT_NEAR(f.mu, want_mu[i], 1e-6);
    EXPECT_NEAR(f.nu, want_nu[i], 1e-6);
    EXPECT_NEAR(f.omega, kOmega0, 1e-9);
  }
}

TraceParams circle_params() {
  TraceParams tp;
  tp.mu_scale = 1.0;
  tp.step = 0.05;
  tp.max_step = 0.1;
  tp.fold_tolerance = 1e-8;
  return tp;
}

TraceEvents printing(const Comm& comm) {
  TraceEvents ev;
  ev.say = [&comm](const std::string& s) {
    if (comm.root()) std::printf("%s\n", s.c_str());
  };
  return ev;
}

// With omega in the arclength (trace.omega_scale; the corrector on a plane through (nu, mu, omega)) on a
// curve whose frequency changes with mu, omega(mu) = 0.8 exp(1.5 (mu - 2)): the same S-curve traced,
// every point on nu = F(mu) and at omega(mu) to round-off in at most 6 Newton steps, both folds located to
// 1e-6 (the first, omega' = 0.57, at fixed mu; the second, omega' = 2.5, at fixed omega), the arclength
// the length of the points' polyline in (nu, mu, omega); on 1, 2 and 3 ranks.
TEST(TraceToy, WithOmegaInTheArclengthTheTraceFollowsACurveWhoseFrequencyChanges) {
  const Comm comm;
  const double slope = 1.5;
  FoldToy pb(comm, Shape::S, slope);
  HopfParams hp;
  hp.residual_drop = 10;
  CurvePoint c0 = first_point(pb, hp, -1.0, 0.8, 0.12);
  ASSERT_TRUE(c0.newton.converged) << c0.newton.reason;
  EXPECT_NEAR(c0.state.omega, pb.omega_at(c0.state.mu), 1e-10);
  TraceParams tp;
  tp.mu_scale = 1.0;
  tp.omega_scale = 1.0;
  tp.step = 0.05;
  tp.max_step = 0.2;
  tp.fold_tolerance = 1e-8;
  const TraceResult t = trace_hopf_curve(pb, {c0}, 1.0, hp, tp, printing(comm));
  ASSERT_TRUE(t.reached_end) << t.reason;
  ASSERT_GE(t.points.size(), 10u);
  double worst = 0, worst_w = 0, length = 0;
  int most = 0;  // Newton steps of a point
  for (size_t k = 0; k < t.points.size(); ++k) {
    const HopfState& p = t.points[k].state;
    EXPECT_TRUE(t.points[k].newton.converged) << "point " << k << ": " << t.points[k].newton.reason;
    worst = std::max(worst, std::abs(p.nu - F(p.mu)));
    worst_w = std::max(worst_w, std::abs(p.omega - pb.omega_at(p.mu)));
    most = std::max(most, t.points[k].newton.iterations);
    if (k > 0) {
      const HopfState& q = t.points[k - 1].state;
      EXPECT_GT(p.mu, q.mu) << "point " << k << ": the trace went back along the curve";
      length += std::hypot(p.nu - q.nu, p.mu - q.mu, p.omega - q.omega);
    }
  }
  if (comm.root())
    std::printf("%zu points, largest |nu - F(mu)| %.3e, |omega - omega(mu)| %.3e, arclength %.6f, Newton steps at most %d\n",
                t.points.size(), worst, worst_w, t.points.back().arclength, most);
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(worst_w, 1e-10);
  EXPECT_LE(most, 6);  // Newton converges quadratically on the plane (its tau column exact): 3e-3, 3e-6, 2e-12
  EXPECT_NEAR(t.points.back().arclength, length, 1e-12 * length);
  EXPECT_NEAR(t.points.back().state.nu, 1.0, 1e-14);
  ASSERT_EQ(t.folds.size(), 2u);
  const double want_mu[2] = {1.5, 2.5}, want_nu[2] = {0.25, -0.25};
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(t.folds[i].located) << t.folds[i].reason;
    EXPECT_NEAR(t.folds[i].mu, want_mu[i], 1e-6);
    EXPECT_NEAR(t.folds[i].nu, want_nu[i], 1e-6);
    EXPECT_NEAR(t.folds[i].omega, pb.omega_at(want_mu[i]), 1e-6);
  }
}

// A closed Hopf curve (the circle) inside the range: the trace goes round once, locates both folds, and
// stops where it locates the first again (a trace that ran on would go round until max_points).
TEST(TraceToy, TheTraceStopsWhereItComesBackToAFoldOfAClosedCurve) {
  const Comm comm;
  FoldToy pb(comm, Shape::Circle);
  HopfParams hp;
  hp.residual_drop = 10;
  CurvePoint c0 = first_point(pb, hp, 0.0, 2.45);
  ASSERT_TRUE(c0.newton.converged) << c0.newton.reason;
  EXPECT_NEAR(c0.state.mu, 2.5, 1e-10);
  const TraceParams tp = circle_params();
  const TraceResult t = trace_hopf_curve(pb, {c0}, 1.0, hp, tp, printing(comm), -1.0);
  EXPECT_FALSE(t.reached_end);
  EXPECT_NE(t.reason.find("came back to fold 1"), std::string::npos) << t.reason;
  ASSERT_EQ(t.folds.size(), 3u);
  const double want_nu[3] = {kRadius, -kRadius, kRadius};
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(t.folds[i].located) << t.folds[i].reason;
    EXPECT_NEAR(t.folds[i].nu, want_nu[i], 1e-6);
    EXPECT_NEAR(t.folds[i].mu, 2.0, 1e-6);
  }
  double worst = 0;
  for (const CurvePoint& p : t.points) {
    EXPECT_TRUE(p.newton.converged) << p.newton.reason;
    worst = std::max(worst, std::abs(std::hypot(p.state.nu, p.state.mu - 2) - kRadius));
  }
  EXPECT_LT(worst, 1e-10);
  // once round and on to the first fold again: about 1.25 circumferences
  const double length = t.points.back().arclength;
  if (comm.root()) std::printf("%zu points, arclength %.4f, largest distance from the circle %.3e\n", t.points.size(), length, worst);
  EXPECT_GT(length, 2 * M_PI * kRadius);
  EXPECT_LT(length, 1.5 * 2 * M_PI * kRadius);
}

// From a point next to a fold, towards the side where the curve does not go: no Hopf point at the next nu,
// so the second point is a fixed-mu step; the trace then turns at the fold and leaves the range.
TEST(TraceToy, ASecondPointPastAFoldIsTakenAtFixedMu) {
  const Comm comm;
  FoldToy pb(comm, Shape::Circle);
  HopfParams hp;
  hp.residual_drop = 10;
  const double nu0 = -0.49;
  CurvePoint c0 = first_point(pb, hp, nu0, 2.1);
  ASSERT_TRUE(c0.newton.converged) << c0.newton.reason;
  EXPECT_NEAR(c0.state.mu, 2 + std::sqrt(kRadius * kRadius - nu0 * nu0), 1e-10);
  const TraceResult t = trace_hopf_curve(pb, {c0}, -1.0, hp, circle_params(), printing(comm));
  ASSERT_GE(t.points.size(), 3u) << t.reason;
  EXPECT_LT(t.points[1].state.nu, nu0);  // towards nu_end
  EXPECT_LT(t.points[1].state.mu, c0.state.mu);
  EXPECT_NE(t.reason.find("left the range"), std::string::npos) << t.reason;
  ASSERT_EQ(t.folds.size(), 1u);
  EXPECT_TRUE(t.folds[0].located) << t.folds[0].reason;
  EXPECT_FALSE(t.folds[0].maximum);
  EXPECT_NEAR(t.folds[0].nu, -kRadius, 1e-6);
  EXPECT_NEAR(t.folds[0].mu, 2.0, 1e-6);
  for (const CurvePoint& p : t.points) EXPECT_NEAR(std::hypot(p.state.nu, p.state.mu - 2), kRadius, 1e-10);
}

// A trace stopped after its first fold and restarted from its last three points with what it knew
// (TraceHistory: the fold, the curve before them) ends as the uninterrupted trace does: the same points,
// stopped at the first fold's second location (without the history it would go round again).
TEST(TraceToy, ARestartedTraceKnowsItsEarlierFoldsAndCurve) {
  const Comm comm;
  FoldToy pb(comm, Shape::Circle);
  HopfParams hp;
  hp.residual_drop = 10;
  const CurvePoint c0 = first_point(pb, hp, 0.0, 2.45);
  ASSERT_TRUE(c0.newton.converged) << c0.newton.reason;
  TraceParams tp = circle_params();
  const TraceResult whole = trace_hopf_curve(pb, {c0}, 1.0, hp, tp, {}, -1.0);
  ASSERT_EQ(whole.folds.size(), 3u);
  // the first part: up to a few points past the first fold
  tp.max_points = int(whole.folds[0].near_point) + 5;
  pb.set_nu(c0.state.nu);
  pb.set_equilibrium(c0.w0);
  const TraceResult first = trace_hopf_curve(pb, {c0}, 1.0, hp, tp, {}, -1.0);
  ASSERT_EQ(first.reason, "max_points reached");
  ASSERT_EQ(first.folds.size(), 1u);
  const size_t n = first.points.size();
  std::vector<CurvePoint> start(first.points.end() - 3, first.points.end());
  TraceHistory earlier;
  earlier.folds = first.folds;
  for (size_t k = 0; k + 3 < n; ++k) earlier.curve.push_back({first.points[k].state.nu, first.points[k].state.mu, first.points[k].state.omega});
  tp.max_points = circle_params().max_points;
  pb.set_nu(start.back().state.nu);
  pb.set_equilibrium(start.back().w0);
  const TraceResult rest = trace_hopf_curve(pb, start, 1.0, hp, tp, {}, -1.0, earlier);
  EXPECT_EQ(rest.reason, whole.reason);
  ASSERT_EQ(rest.folds.size(), 2u);  // this run's: the second fold and the first again
  ASSERT_EQ(rest.points.size() + n - 3, whole.points.size());
  for (size_t k = 0; k < rest.points.size(); ++k) {
    EXPECT_NEAR(rest.points[k].state.nu, whole.points[n - 3 + k].state.nu, 1e-12) << "point " << n - 3 + k;
    EXPECT_NEAR(rest.points[k].state.mu, whole.points[n - 3 + k].state.mu, 1e-12) << "point " << n - 3 + k;
  }
}

// A natural step that lands on a spur: the curve rises steeply to a bend and goes on flat; at the bend
// the arclength step fails, the natural step (fixed nu) from the steep side's mu converges on the ellipse
// below the curve, and the trace follows the ellipse round its fold (nu = 0.25) until its mu falls to 0,
// where no step converges. Each such dead end is taken again from where the last natural step left the
// curve (twice here: the second back to the bend); the trace then goes round the bend on the curve and
// reaches the end, every point on mu = m(nu) (without the rule it stops on the ellipse near mu = 0).
TEST(TraceToy, ADeadEndAfterANaturalStepIsTakenAgainFromWhereTheStepLeftTheCurve) {
  const Comm comm;
  FoldToy pb(comm, Shape::Spur);
  HopfParams hp;
  hp.residual_drop = 10;
  const double nu0 = -0.25;
  CurvePoint c0 = first_point(pb, hp, nu0, m_spur(nu0) + 0.01);
  ASSERT_TRUE(c0.newton.converged) << c0.newton.reason;
  EXPECT_NEAR(c0.state.mu, m_spur(nu0), 1e-10);
  TraceParams tp;
  tp.mu_scale = 1.0;
  tp.step = 0.05;
  tp.max_step = 0.2;
  tp.min_step = 1e-4;
  int natural = 0, dead_ends = 0;
  TraceEvents ev;
  ev.say = [&](const std::string& s) {
    if (s.find("a natural step") != std::string::npos) ++natural;
    if (s.find("a dead end after a natural step") != std::string::npos) ++dead_ends;
    if (comm.root()) std::printf("%s\n", s.c_str());
  };
  const TraceResult t = trace_hopf_curve(pb, {c0}, 1.0, hp, tp, ev);
  if (comm.root()) std::printf("%zu points, %d natural steps, %d dead ends: %s\n", t.points.size(), natural, dead_ends, t.reason.c_str());
  ASSERT_TRUE(t.reached_end) << t.reason;
  EXPECT_GE(natural, 1);
  EXPECT_GE(dead_ends, 1);
  EXPECT_TRUE(t.folds.empty()) << "the ellipse's fold (nu = 0.25) is dropped with its points";
  const double worst = offset_from_rising_curve(t, m_spur);
  if (comm.root()) std::printf("largest |mu - m(nu)| %.3e\n", worst);
  EXPECT_LT(worst, 1e-10);
  EXPECT_NEAR(t.points.back().state.nu, 1.0, 1e-14);
}

TEST(TraceToy, TheTracePassesTheTopOfAPeakSharperThanItsSmallestStep) {
  // The top turns by nearly pi within 1e-7 in nu: no arclength step of at least min_step follows it, and the
  // falling side is so steep that a natural step kTraceCornerSteps min_step on lands 0.29 below the top (0.072,
  // 0.018 at a quarter, a sixteenth of it); the last resort's shrinking offset (kTraceCornerShrink) lands
  // within kTraceCornerReach at 2.5e-6 and the trace goes on down the falling side.
  const Comm comm;
  FoldToy pb(comm, Shape::Peak);
  HopfParams hp;
  hp.residual_drop = 10;
  const double nu0 = -0.003;
  CurvePoint c0 = first_point(pb, hp, nu0, m_peak(nu0) + 0.01);
  ASSERT_TRUE(c0.newton.converged) << c0.newton.reason;
  EXPECT_NEAR(c0.state.mu, m_peak(nu0), 1e-10);
  TraceParams tp;
  tp.mu_scale = 1.0;
  tp.step = 0.02;
  tp.max_step = 0.1;
  tp.min_step = 1e-5;  // the default
  int corners = 0;
  TraceEvents ev;
  ev.say = [&](const std::string& s) {
    if (s.find("a V-shaped corner") != std::string::npos) ++corners;
    if (comm.root()) std::printf("%s\n", s.c_str());
  };
  const TraceResult t = trace_hopf_curve(pb, {c0}, 0.005, hp, tp, ev);
  if (comm.root()) std::printf("%zu points, %d V-shaped corners: %s\n", t.points.size(), corners, t.reason.c_str());
  ASSERT_TRUE(t.reached_end) << t.reason;
  EXPECT_GE(corners, 1);
  EXPECT_TRUE(t.folds.empty());
  const double worst = offset_from_rising_curve(t, m_peak);
  double top = 0;
  for (const CurvePoint& p : t.points) top = std::max(top, p.state.mu);
  if (comm.root()) std::printf("largest |mu - p(nu)| %.3e, highest point mu = %.6f\n", worst, top);
  EXPECT_LT(worst, 1e-10);
  EXPECT_GT(top, 2 - 0.01) << "the trace came within kTraceCornerReach of the top";
  EXPECT_NEAR(t.points.back().state.nu, 0.005, 1e-14);
  EXPECT_NEAR(t.points.back().state.mu, m_peak(0.005), 1e-10);
}

// Past the bottom of a valley narrower than the step: a natural step from the steep side coming down lands on
// the far side below its start, the secant points down, and the next corrector lands on the far side between
// the bottom and that point, back inside the natural step's nu range. Before the stepped-over test the trace
// ran back over the bottom from there: a false fold (nu largest) reported near nu = 0.0025, then a loop
// dropped. Now that point is refused (a fixed-nu solve from the chord lands on it) and a natural step goes on.
TEST(TraceToy, TheTraceDoesNotRunBackOverAValleyBottomThatANaturalStepSteppedOver) {
  const Comm comm;
  FoldToy pb(comm, Shape::Valley);
  HopfParams hp;
  hp.residual_drop = 8;  // the NACA0012 traces' hopf.residual_drop
  const double nu0 = -0.05;
  CurvePoint c0 = first_point(pb, hp, nu0, m_valley(nu0) + 0.01);
  ASSERT_TRUE(c0.newton.converged) << c0.newton.reason;
  TraceParams tp;
  tp.mu_scale = 1.0;
  tp.step = 0.02;
  tp.max_step = 0.1;
  int stepped_over = 0, fold_tests = 0, folds = 0;
  TraceEvents ev;
  ev.say = [&](const std::string& s) {
    if (s.find("past a natural step's chord") != std::string::npos) ++stepped_over;
    if (s.find("a fold near") != std::string::npos) ++fold_tests;
    if (comm.root()) std::printf("%s\n", s.c_str());
  };
  ev.on_fold = [&](const CurveFold&) { ++folds; };
  const TraceResult t = trace_hopf_curve(pb, {c0}, 0.05, hp, tp, ev);
  if (comm.root()) std::printf("%zu points, %d folds, %d stepped over: %s\n", t.points.size(), folds, stepped_over, t.reason.c_str());
  ASSERT_TRUE(t.reached_end) << t.reason;
  EXPECT_GE(stepped_over, 1);
  EXPECT_EQ(fold_tests, 0);
  EXPECT_EQ(folds, 0);
  EXPECT_TRUE(t.folds.empty());
  const double worst = offset_from_rising_curve(t, m_valley);
  if (comm.root()) std::printf("largest |mu - v(nu)| %.3e\n", worst);
  EXPECT_LT(worst, 1e-10);
  EXPECT_NEAR(t.points.back().state.nu, 0.05, 1e-14);
}
