// The Hopf solver's code path (bordered 8x8 system, BILU(0) + Schur preconditioner, Newton on R_A,
// inverse power start) on problems whose Hopf point is known: the Brusselator's Jacobian
//   A_ss(b) = [[b - 1, a^2], [-b, -a^2]]   (Hopf at b = 1 + a^2, omega = a)
// as the border, beside a distributed, damped "fluid" (no grid: a chain of 256 cells of 4 unknowns
// split over the ranks), first uncoupled (the closed-form point to 1e-10), then coupled (R_A to
// round-off, on 1, 2 and 3 ranks).
#include <gtest/gtest.h>

#include <cmath>

#include "src/hopf/hopf_solver.hpp"
#include "tests/toy_chain.hpp"

using namespace hopf;

namespace {

const double a = 1.5;
const int kCells = 256;

class Toy : public HopfProblem {
 public:
  Toy(const Comm& comm, double coupling, double mismatch) : comm_(comm) {
    int first = 0;
    Abar_ = toy_chain(comm, kCells, &first);  // tests/toy_chain.hpp
    A_ = Abar_;
    // the "exact" A differs from Abar by `mismatch` on the off-diagonal blocks
    for (int r = 0; r < A_.rows; ++r)
      for (int k = A_.row_ptr[r]; k < A_.row_ptr[r + 1]; ++k)
        if (k != A_.diag[r]) A_.val[k](0, 1) += mismatch;
    const int nf = fluid_size();
    fs_.assign(2, VectorXd::Zero(nf));
    sf_.assign(2, VectorXd::Zero(nf));
    for (int c = 0; c < nf / 4; ++c) {
      const double g = first + c;
      fs_[0][4 * c] = coupling * std::sin(0.1 * g), fs_[1][4 * c + 2] = coupling * std::cos(0.07 * g);
      sf_[0][4 * c] = coupling * std::cos(0.13 * g) / 16, sf_[1][4 * c + 2] = coupling * std::sin(0.05 * g) / 16;
    }
  }
  const Comm& comm() const override { return comm_; }
  int fluid_size() const override { return 4 * Abar_.rows; }
  int border_size() const override { return 2; }
  int normalisation_index() const override { return 0; }
  void apply_A(double mu, const VectorXd& x, VectorXd& y) override { apply(A_, mu, x, y); }
  void apply_Amu(double, const VectorXd& x, VectorXd& y) override {
    y = VectorXd::Zero(x.size());
    if (comm_.root()) y[fluid_size()] = x[fluid_size()], y[fluid_size() + 1] = -x[fluid_size()];
  }
  const BlockMatrix<4>& Abar_ff() const override { return Abar_; }
  const std::vector<VectorXd>& A_fs() const override { return fs_; }
  const std::vector<VectorXd>& A_sf() const override { return sf_; }
  Eigen::MatrixXd A_ss(double b) const override {
    Eigen::MatrixXd m(2, 2);
    m << b - 1, a * a, -b, -a * a;
    return m;
  }
  void apply_Abar_ff(const double* xf, double* yf) const override { multiply(Abar_, xf, yf); }  // no halo
  // The diagonal block of this rank's local row r set to v I (in Abar and A)
  void set_diagonal(int r, double v) {
    Abar_.val[Abar_.diag[r]] = v * BlockMatrix<4>::Block::Identity();
    A_.val[A_.diag[r]] = v * BlockMatrix<4>::Block::Identity();
  }

 private:
  void apply(const BlockMatrix<4>& M, double mu, const VectorXd& x, VectorXd& y) {
    const int nf = fluid_size();
    std::vector<double> xs(2, 0.0);
    if (comm_.root()) xs = {x[nf], x[nf + 1]};
    comm_.broadcast(xs);
    y.resize(x.size());
    multiply(M, x.data(), y.data());
    y.head(nf) += xs[0] * fs_[0] + xs[1] * fs_[1];
    std::vector<double> s = {sf_[0].dot(x.head(nf)), sf_[1].dot(x.head(nf))};
    comm_.sum(s);
    if (comm_.root()) y.tail(2) = Eigen::Vector2d(s[0], s[1]) + A_ss(mu) * Eigen::Vector2d(xs[0], xs[1]);
  }
  Comm comm_;
  BlockMatrix<4> Abar_, A_;
  std::vector<VectorXd> fs_, sf_;
};

}  // namespace

TEST(HopfToy, BrusselatorPointInClosedForm) {
  const Comm comm;
  Toy pb(comm, 0.0, 0.0);
  HopfParams p;
  p.residual_drop = 12;
  p.power_tolerance = 1e-9;  // the eigenvalue itself is checked here, not just a Newton start:
  p.power_iterations = 30;   // tight solves, and on until the direction settles
  HopfState s;
  s.mu = 3.0;  // Hopf at 3.25
  const PowerResult pw = inverse_power(pb, 1.4, s, p);
  // at b = 3: trace b - 1 - a^2 = -0.25, determinant a^2 = 2.25: eigenvalues -0.125 +- i sqrt(2.25 - 0.125^2)
  EXPECT_NEAR(pw.re, -0.125, 1e-6);
  EXPECT_NEAR(pw.im, std::sqrt(2.25 - 0.125 * 0.125), 1e-6);
  s.omega = pw.im;
  const HopfResult r = solve_hopf(pb, s, p);
  EXPECT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(s.mu, 1 + a * a, 1e-10);
  EXPECT_NEAR(s.omega, a, 1e-10);
  EXPECT_LT(r.iterations, 10);
}

TEST(HopfToy, CoupledPointSatisfiesTheHopfEquationsWithEitherLeftHandSide) {
  const Comm comm;
  double mu_mod = 0, mu_ex = 0;
  for (HopfLhs which : {HopfLhs::exact, HopfLhs::modified}) {
    const std::string lhs = name(which);
    Toy pb(comm, 0.3, 0.02);
    HopfParams p;
    p.lhs = which;
    p.residual_drop = 11;
    p.max_iterations = 60;
    HopfState s;
    s.mu = 3.0;
    const PowerResult pw = inverse_power(pb, 1.4, s, p);
    s.omega = pw.im;
    const HopfResult r = solve_hopf(pb, s, p);
    EXPECT_TRUE(r.converged) << lhs << ": " << r.reason;
    EXPECT_LT(r.residual_final, 1e-10 * r.residual_initial) << lhs;
    EXPECT_GT(std::abs(s.mu - 3.25), 1e-4) << "the coupling should move the point";
    (which == HopfLhs::exact ? mu_ex : mu_mod) = s.mu;
    if (which == HopfLhs::exact) {
      EXPECT_LT(r.iterations, 8) << "Newton with the exact A converges fast";
    }
  }
  EXPECT_NEAR(mu_mod, mu_ex, 1e-9 * mu_ex);  // same point, whatever drives the iteration
}

// The coupled toy of the test above, for the tests of the solver's fault handling.
class CoupledToy : public ::testing::Test {
 protected:
  CoupledToy() : pb(comm, 0.3, 0.02) { p.residual_drop = 11; }
  // the eigenvector by inverse power about i shift at Ubar = mu; omega as given (or the estimate)
  HopfState start(double mu, double shift, double omega = 0.0) {
    HopfState s;
    s.mu = mu;
    const double im = inverse_power(pb, shift, s, p).im;
    s.omega = omega != 0.0 ? omega : im;
    return s;
  }
  Comm comm;
  Toy pb;
  HopfParams p;
};

TEST_F(CoupledToy, AFailedNewtonRunIsRetriedWithHalfTheRelaxation) {
  p.max_iterations = 8;
  p.relaxation = 0.3;  // too little to converge in 8 steps, as is half of it: two attempts, both reported
  HopfState s = start(3.0, 1.4);
  std::vector<int> attempts;
  const HopfResult r = solve_hopf(pb, s, p, [&](const HopfStep& h) { attempts.push_back(h.attempt); });
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.attempts, 2);
  EXPECT_EQ(attempts.front(), 1);
  EXPECT_EQ(attempts.back(), 2);
  EXPECT_NE(r.reason.find("after a retry with relaxation 0.15"), std::string::npos) << r.reason;
  // relaxation 1 converges at the first attempt
  p.relaxation = 1.0;
  s = start(3.0, 1.4);
  const HopfResult ok = solve_hopf(pb, s, p);
  EXPECT_TRUE(ok.converged) << ok.reason;
  EXPECT_EQ(ok.attempts, 1);
}

TEST_F(CoupledToy, TheConjugateIsMappedToPositiveOmegaAndAStaticDivergenceIsRefused) {
  p.max_iterations = 30;
  double mu_ref = 0;
  for (double w0 : {3.0, -3.0}) {  // the same start but for the sign of omega
    HopfState s = start(1.5, std::abs(w0), w0);
    if (w0 < 0) s.P1 = -s.P1;  // the conjugate start -(P1 - i P2) at -omega, normalised to S^T P = i
    double newton_omega = 0;  // the last Newton iterate's omega, before the mapping
    const HopfResult r = solve_hopf(pb, s, p, [&](const HopfStep& h) { newton_omega = h.omega; });
    ASSERT_TRUE(r.converged) << r.reason;
    EXPECT_GT(newton_omega * w0, 1.0) << "Newton itself ends on the start's side";
    EXPECT_GT(s.omega, 1.0);
    EXPECT_LT(hopf_residual(pb, s), 1e-9) << "the mapped state solves eq. (19), S^T P = i included";
    if (mu_ref == 0) mu_ref = s.mu;
    EXPECT_NEAR(s.mu, mu_ref, 1e-9 * mu_ref);
  }
  // from Ubar 12, omega 0.1 Newton finds the real eigenvalue crossing at Ubar ~50 (omega 0): refused
  HopfState s = start(12.0, 0.1, 0.1);
  const HopfResult r = solve_hopf(pb, s, p);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.reason.find("static divergence"), std::string::npos) << r.reason;
}


// A Brusselator whose parameter barely acts (b' = 1 + 1e-6 (b - 1)): its Hopf point lies at b = 1 + 2.25e6. Newton
// from b = 3 heads there and is stopped once Ubar passes kNewtonRunaway times its start, naming where it was.
class FlatToy : public Toy {
 public:
  explicit FlatToy(const Comm& comm) : Toy(comm, 0.0, 0.0) {}
  Eigen::MatrixXd A_ss(double b) const override { return Toy::A_ss(1 + 1e-6 * (b - 1)); }
  void apply_Amu(double mu, const VectorXd& x, VectorXd& y) override {
    Toy::apply_Amu(mu, x, y);
    y *= 1e-6;
  }
};

TEST(HopfToy, ANewtonRunThatRunsAwayIsStoppedThere) {
  const Comm comm;
  FlatToy pb(comm);
  HopfParams p;
  p.max_iterations = 40;
  HopfState s;
  s.mu = 3.0;
  s.omega = inverse_power(pb, 1.4, s, p).im;
  std::vector<std::vector<double>> ubar(2);  // each attempt's (psi 1, then the retry's 0.5)
  const HopfResult r = solve_hopf(pb, s, p, [&](const HopfStep& h) { ubar.at(size_t(h.attempt - 1)).push_back(h.mu); });
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.attempts, 2);
  EXPECT_NE(r.reason.find("Newton ran away: Ubar "), std::string::npos) << r.reason;
  for (const std::vector<double>& u : ubar) {
    ASSERT_FALSE(u.empty());
    EXPECT_GT(u.back(), kNewtonRunaway * 3.0);
    for (size_t k = 0; k + 1 < u.size(); ++k) EXPECT_LE(std::abs(u[k]), kNewtonRunaway * 3.0) << "stopped late";
  }
}

// A singular BILU(0) pivot block on the last rank only (its first diagonal block -1 I, the preconditioner
// shifted by -1; every other pivot -1 I and better): every rank throws the same Error naming the rank and the
// row, before the Schur complement's collective solves, where the other ranks used to wait (the command line's
// watchdog then aborting the job; a library caller's ranks waiting for ever).
TEST(HopfToy, ASingularPivotOnOneRankIsReportedOnEveryRank) {
  const Comm comm;
  Toy pb(comm, 0.5, 0.0);
  if (comm.rank() == comm.size() - 1) pb.set_diagonal(0, -1.0);
  BorderedOptions o;
  o.with_parameters = false;
  o.preconditioner_shift = -1.0;
  const VectorXd P = VectorXd::Zero(pb.a_size());
  std::string what;
  try {
    const BorderedSystem sys(pb, 3.0, 0.0, P, P, o);
  } catch (const Error& e) {
    what = e.what();
  }
  EXPECT_EQ(what, "bordered Hopf system: BILU(0) pivot block singular on rank " + std::to_string(comm.size() - 1) +
                      ", its local row 0");
}
