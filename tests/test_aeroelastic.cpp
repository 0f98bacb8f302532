// The coupled aeroelastic system on the very coarse grid at M = 0.5 (light case): each Jacobian block
// against central differences of the coupled residual, exact against matrix-free products (eq. 23),
// and the Hopf point against the eigenvalues of the dense exact A and against the rank count.
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <random>

#include "blocks/cmesh.hpp"
#include "src/flutter/criticality.hpp"
#include "src/flutter/model.hpp"
#include "src/flutter/start.hpp"
#include "src/hopf/bordered.hpp"
#include "src/hopf/hopf_solver.hpp"
#include "src/discretisation/loads.hpp"
#include "src/solvers/steady.hpp"

using namespace hopf;

namespace {

// The light case at M = 0.5 on the very coarse grid, through the flutter library (steady state to 12
// orders and the binary128 polish, as every Hopf command takes it).
struct Coupled {
  CoupledModel m;
  Euler* E = nullptr;
  Field* w0 = nullptr;
  AeroelasticProblem* pb = nullptr;
};

ModelParams light(double alpha_deg = 0.0) {
  ModelParams p;  // light case, Table 1
  p.flow.mach = 0.5;
  p.flow.alpha_deg = alpha_deg;
  p.hopf.ubar_start = 1.6;  // where a deflected equilibrium is solved
  return p;
}

std::shared_ptr<const Layout> vcoarse(const Comm& comm) {
  return make_layout(coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), 8), comm);
}

Coupled wrap(CoupledModel m) {
  Coupled s;
  s.m = std::move(m);
  s.E = s.m.euler.get(), s.w0 = s.m.w0.get(), s.pb = s.m.problem.get();
  return s;
}

Coupled make(const Comm& comm, Products products = Products::exact, double contact_band = 0.0) {
  ModelParams p = light();
  p.solver.contact_band = contact_band;
  p.hopf.products = products;
  return wrap(build_model(p, vcoarse(comm), comm));
}

// y = A x against (R(w0 + h x) - R(w0 - h x)) / 2h of the coupled residual, fluid and structure rows
void check_direction(Coupled& s, const VectorXd& x, double ubar, double tol_f, double tol_s, const char* what) {
  AeroelasticProblem& pb = *s.pb;
  const Comm& comm = pb.comm();
  VectorXd y;
  pb.apply_A(ubar, x, y);
  const int nf = pb.fluid_size();
  std::vector<double> xs(4, 0.0);
  if (comm.root()) xs = {x[nf], x[nf + 1], x[nf + 2], x[nf + 3]};
  comm.broadcast(xs);
  const double h = 1e-6;
  Field wp = *s.w0, wm = *s.w0, R = s.E->make_field();
  Field dx = s.E->make_field();
  s.E->scatter(x.data(), dx);
  exchange_halo(s.E->halo(), dx);
  for (size_t k = 0; k < wp.slots() * 4; ++k) wp.data()[k] += h * dx.data()[k], wm.data()[k] -= h * dx.data()[k];
  const Eigen::Vector4d ws = h * Eigen::Map<Eigen::Vector4d>(xs.data()), ws0 = pb.equilibrium_structure();
  Eigen::Vector4d rsp, rsm;
  VectorXd rp(nf), rm(nf);
  pb.coupled_residual(wp, ws0 + ws, ubar, R, rsp);
  s.E->gather(R, rp.data());
  pb.coupled_residual(wm, ws0 - ws, ubar, R, rsm);
  s.E->gather(R, rm.data());
  const VectorXd fd = (rp - rm) / (2 * h);
  const double ef = std::sqrt(comm.sum((y.head(nf) - fd).squaredNorm()) / std::max(1e-300, comm.sum(fd.squaredNorm())));
  EXPECT_LT(ef, tol_f) << what << ": fluid rows";
  if (comm.root()) {
    const Eigen::Vector4d fs = (rsp - rsm) / (2 * h);
    EXPECT_LT((y.tail(4) - fs).norm(), tol_s * fs.norm()) << what << ": structure rows";
  }
}

VectorXd direction(const Coupled& s, bool fluid, bool structure) {
  const int nf = s.pb->fluid_size();
  VectorXd x = VectorXd::Zero(s.pb->a_size());
  if (fluid)
    for (int c = 0; c < nf / 4; ++c) {
      std::mt19937 r(1000u + unsigned(s.E->cell_global()[c]));
      std::uniform_real_distribution<double> U(-1, 1);
      for (int v = 0; v < 4; ++v) x[4 * c + v] = 0.01 * U(r) * std::abs(s.w0->data()[s.E->cell_slot()[c] * 4 + v]);
    }
  if (structure && s.pb->comm().root()) x.tail(4) << 0.3, -0.2, 0.5, 0.4;
  return x;
}

}  // namespace

TEST(Aeroelastic, JacobianBlocksMatchTheCoupledResidual) {
  const Comm comm;
  Coupled s = make(comm);
  check_direction(s, direction(s, true, false), 1.6, 1e-6, 1e-6, "A_ff and A_sf");
  check_direction(s, direction(s, false, true), 1.6, 1e-5, 1e-6, "A_fs and A_ss");
  // h does not enter R_f: translating the grid leaves the flow residual unchanged
  const VectorXd& hcol = s.pb->A_fs()[kH];
  const double hn = std::sqrt(comm.sum(hcol.squaredNorm())), an = std::sqrt(comm.sum(s.pb->A_fs()[kAlpha].squaredNorm()));
  EXPECT_LT(hn, 1e-6 * an);
  EXPECT_GT(an, 1e-2);
  // A_mu against finite differences in Ubar of A x
  VectorXd x = direction(s, true, true), ap, am, amu;
  s.pb->apply_A(1.6 + 1e-6, x, ap);
  s.pb->apply_A(1.6 - 1e-6, x, am);
  s.pb->apply_Amu(1.6, x, amu);
  if (comm.root()) {
    EXPECT_LT(((ap - am) / 2e-6 - amu).tail(4).norm(), 1e-7 * amu.tail(4).norm());
  }
}

// The same about a deflected equilibrium (1.5 deg incidence, a cubic pitch spring: the grid pitched and
// raised, the loads about the displaced axis, the spring's tangent), and the static solve's own checks.
TEST(Aeroelastic, JacobianBlocksAtADeflectedEquilibriumMatchTheCoupledResidual) {
  const Comm comm;
  ModelParams p = light(1.5);
  p.structure.k_alpha3 = 20;
  Coupled s = wrap(build_model(p, vcoarse(comm), comm));
  ASSERT_FALSE(s.m.symmetric);
  const Eigen::Vector4d ws0 = s.pb->equilibrium_structure();
  EXPECT_GT(ws0[kAlpha], 0.01);  // nose up by the lift's moment about the axis behind the quarter chord
  EXPECT_GT(ws0[kH], 0.05);      // raised by the lift
  check_direction(s, direction(s, true, false), 1.6, 1e-6, 1e-6, "A_ff and A_sf, deflected");
  check_direction(s, direction(s, false, true), 1.6, 1e-5, 1e-6, "A_fs and A_ss, deflected");
  VectorXd x = direction(s, true, true), ap, am, amu;
  s.pb->apply_A(1.6 + 1e-6, x, ap);
  s.pb->apply_A(1.6 - 1e-6, x, am);
  s.pb->apply_Amu(1.6, x, amu);
  if (comm.root()) {
    EXPECT_LT(((ap - am) / 2e-6 - amu).tail(4).norm(), 1e-7 * amu.tail(4).norm());
  }
}

TEST(Statics, DeflectionSatisfiesTheStructureAndGrowsAsTheAerodynamicStiffnessSays) {
  const Comm comm;
  ModelParams p = light(1.0);
  Coupled s = wrap(build_model(p, vcoarse(comm), comm));
  ASSERT_TRUE(s.m.statics.converged);
  const StaticResult a = s.m.statics;
  // eq. (8) at rest with the loads of the converged flow, recomputed here; the flow itself converged
  const Eigen::Vector4d ws = a.ws;
  const Loads L = compute_loads(*s.E, *s.w0, M_PI / 180, p.structure.x_ea, p.structure.y_ea + ws[kH]);
  const StructureModel S(p.structure);
  const Eigen::Vector4d Rs = S.residual(ws, L.CL, L.CM, 1.6);
  EXPECT_LT(Rs.norm(), 1e-12 * (std::abs(L.CL) + std::abs(L.CM)));
  EXPECT_LT(a.structure_residual, 1e-12);
  const double r2 = p.structure.r_alpha * p.structure.r_alpha, mu = p.structure.mu_s;
  EXPECT_NEAR(ws[kAlpha], 2 * 1.6 * 1.6 * L.CM / (mu * M_PI * r2), 1e-13);
  EXPECT_NEAR(ws[kH], 2 * L.CL * 1.6 * 1.6 / (mu * M_PI * 4 * p.structure.omega_r * p.structure.omega_r), 1e-13);
  Field R = s.E->make_field();
  EXPECT_LT(residual_norm(*s.E, *s.w0, R), 1e-9 * freestream_residual(*s.E));
  // the growth with Ubar: d alpha0 / dUbar from eq. (8) with the aerodynamic stiffness dC_m/dalpha,
  //   (2 r^2 / U^2 - 4 C_m,alpha / (mu pi)) d alpha / dU = 4 r^2 alpha / U^3,
  // against central differences of the static solutions at Ubar -+ 0.01
  const double d = 0.01;
  const double predicted = 4 * r2 * ws[kAlpha] / std::pow(1.6, 3) / (2 * r2 / (1.6 * 1.6) - 4 * a.dcm_dalpha / (mu * M_PI));
  const double up = solve_static(s.m, 1.6 + d).ws[kAlpha], down = solve_static(s.m, 1.6 - d).ws[kAlpha];
  EXPECT_GT(up, ws[kAlpha]);
  EXPECT_NEAR((up - down) / (2 * d), predicted, 2e-3 * predicted);
  // the same flow as the rigid section at the incidence alpha_inf + alpha0 (the grid rotation is a change
  // of frame: exact up to Van Albada's limiter on the velocity components, so that is made weak here)
  ModelParams q = light(1.0);
  q.solver.limiter_k = 100;
  Coupled w = wrap(build_model(q, s.m.layout, comm));
  ModelParams r = light(1.0 + w.m.ws0[kAlpha] * 180 / M_PI);
  r.solver.limiter_k = 100;
  r.hopf.system = HopfSystem::automatic;
  Euler E(*s.m.layout, comm, flow_config(r.flow, r.solver));
  Field f = E.make_field();
  E.fill(f, E.config().inf);
  SteadyParams sp = r.solver;
  sp.residual_drop = 12;
  ASSERT_TRUE(solve_steady(E, f, sp).converged);
  const Loads rigid = compute_loads(E, f, r.flow.alpha_deg * M_PI / 180, p.structure.x_ea, p.structure.y_ea);
  EXPECT_NEAR(w.m.statics.cl, rigid.CL, 1e-3 * rigid.CL);
  EXPECT_NEAR(w.m.statics.cm, rigid.CM, 1e-3 * rigid.CM);
  if (comm.root())
    std::printf("static: alpha0 %.6f deg, d alpha0/dUbar %.8f (predicted %.8f); C_l %.8f vs rigid %.8f, C_m %.8f vs %.8f\n",
                ws[kAlpha] * 180 / M_PI, (up - down) / (2 * d), predicted, w.m.statics.cl, rigid.CL, w.m.statics.cm, rigid.CM);
}

// The static margin against the spectrum: at M 0.7, 1 deg, Ubar 2.2 (past the undeflected section's
// divergence speed, about 2.0 here) Newton from rest without the margin check lands on a nose-down
// equilibrium with margin < 0, and the dense A there has a real eigenvalue > 0; the static solve with
// its check continues from 1.1 to the nose-up equilibrium, margin > 0 and every real eigenvalue < 0.
TEST(Statics, TheMarginsSignIsTheRealEigenvaluesAndTheSolveKeepsTheStableBranch) {
  const Comm comm;
  ModelParams p = light(1.0);
  p.flow.mach = 0.7;
  p.hopf.ubar_start = 1.2;
  Coupled s = wrap(build_model(p, vcoarse(comm), comm));
  auto largest_real = [&] {  // the largest real eigenvalue of the dense exact A (rank 0)
    const Eigen::MatrixXd A = s.m.problem->dense_A(2.2);
    double best = -1e300;
    if (comm.root()) {
      Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
      for (int k = 0; k < A.rows(); ++k)
        if (es.eigenvalues()[k].imag() == 0) best = std::max(best, es.eigenvalues()[k].real());
    }
    return best;
  };
  const Eigen::Vector4d rest = Eigen::Vector4d::Zero();
  s.m.ws0 = rest;
  s.m.euler->fill(*s.m.w0, s.m.euler->config().inf);
  const StaticResult down = solve_static(s.m, 2.2, false, false);  // no margin check
  StaticResult dk;
  aerodynamic_stiffness(s.m, 2.2, dk);
  const double l_down = largest_real();
  const StaticResult up = solve_static(s.m, 2.2);
  const double l_up = largest_real();
  if (comm.root()) {
    std::printf("M 0.7, 1 deg, Ubar 2.2: from rest alpha %.4f deg, margin %.4f, largest real eigenvalue %+.4e; checked: alpha %.4f "
                "deg, margin %.4f, %+.4e\n", down.ws[kAlpha] * 180 / M_PI, dk.margin, l_down, up.ws[kAlpha] * 180 / M_PI, up.margin, l_up);
    EXPECT_LT(down.ws[kAlpha], 0.0);
    EXPECT_LT(dk.margin, 0.0);
    EXPECT_GT(l_down, 0.0);
    EXPECT_GT(up.ws[kAlpha], 0.1);
    EXPECT_GT(up.margin, 0.0);
    EXPECT_LT(l_up, 0.0);
  }
  EXPECT_EQ(s.m.static_margin, up.margin);
}

// The spectral restart's scan below the crossing (Hopf point 1.684 here; the scan from 0.6 x 0.7 up to
// 2 x 0.7, 25 probes) finds no onset and says so with NoOnset (a sweep records it without halving its
// step). The restart that does find the crossing: test_cli (vcoarse sweep at 1 deg, M 0.75). One rank
// (the scan's Arnoldi runs on rank 0 whatever the count).
TEST(Aeroelastic, SpectralRestartReportsNoOnsetBelowItsRange) {
  const Comm comm;
  if (comm.size() > 1) GTEST_SKIP() << "rank 0's Arnoldi: the same on any count";
  Coupled s = make(comm);
  EXPECT_THROW(spectral_start(s.m, 0.7), NoOnset);
}

TEST(Statics, ZeroIncidenceOnASymmetricSectionStaysAtRest) {
  const Comm comm;
  Coupled s = make(comm);
  ASSERT_TRUE(s.m.symmetric);
  const StaticResult a = solve_static(s.m, 1.6);
  EXPECT_LT(a.ws.norm(), 1e-12);
  EXPECT_LT(std::abs(a.cl), 1e-10);
  EXPECT_GT(a.dcm_dalpha, 0.5);  // the axis behind the aerodynamic centre: the moment grows nose-up
  EXPECT_GT(a.divergence_ubar, 1.6);
}

TEST(Aeroelastic, MatrixFreeProductsAgreeWithExactOnes) {
  const Comm comm;
  Coupled a = make(comm, Products::exact), b = make(comm, Products::fd);
  const VectorXd x = direction(a, true, true);
  VectorXd ya, yb;
  a.pb->apply_A(1.6, x, ya);
  b.pb->apply_A(1.6, x, yb);
  EXPECT_LT(std::sqrt(comm.sum((ya - yb).squaredNorm()) / comm.sum(ya.squaredNorm())), 1e-6);
}

TEST(Aeroelastic, AssembledExactProductsEqualTheDualNumberOnes) {
  const Comm comm;
  Coupled a = make(comm, Products::exact), b = make(comm, Products::dual);
  for (bool fluid : {true, false}) {
    const VectorXd x = direction(a, fluid, true);
    VectorXd ya, yb;
    a.pb->apply_A(1.6, x, ya);
    b.pb->apply_A(1.6, x, yb);
    EXPECT_LT(std::sqrt(comm.sum((ya - yb).squaredNorm()) / comm.sum(ya.squaredNorm())), 1e-13);
  }
}

// l1's second and third directional derivatives of the coupled residual (fourth-order differences of
// R, src/flutter/lyapunov.hpp) against central differences of the exact first derivative, the dual-number
// product A(w0 + e v) v, along a fluid direction (the fluid rows; the contact path blended, so that R
// has the derivatives: docs/validation.md s10).
TEST(Aeroelastic, SecondAndThirdDerivativesMatchDifferencesOfExactProducts) {
  const Comm comm;
  Coupled s = make(comm, Products::exact, 0.05);
  Euler& E = *s.E;
  const VectorXd x = direction(s, true, false);  // this rank's cells, max-norm about 0.01
  const std::vector<double> g = s.m.gather(x);
  const VectorXd v = comm.root() ? VectorXd(Eigen::Map<const VectorXd>(g.data(), Eigen::Index(g.size()))) : VectorXd();
  const auto F = airfoil_nonlinearity(s.m, 1.6);
  const DirectionalDerivatives D = directional_derivatives(*F, v, 1e-3);
  // A(w0 + t v) v at t = -e, 0, e (exact), gathered
  Field dv = E.make_field(), w = E.make_field(), Av = E.make_field();
  E.scatter(x.data(), dv);
  exchange_halo(E.halo(), dv);
  const double e = 0.01;  // e |v| about 1e-4: the differences of A v err by about 1e-5
  std::vector<VectorXd> jv;
  for (double t : {-e, 0.0, e}) {
    for (size_t k = 0; k < w.slots() * 4; ++k) w.data()[k] = s.w0->data()[k] + t * dv.data()[k];
    E.fill_halo(w);
    E.fill_halo(dv);
    E.jvp(w, dv, Av);
    VectorXd local = VectorXd::Zero(s.pb->a_size());
    E.gather(Av, local.data());
    const std::vector<double> all = s.m.gather(local);
    if (comm.root()) jv.push_back(Eigen::Map<const VectorXd>(all.data(), Eigen::Index(all.size())));
  }
  if (!comm.root()) return;
  const Eigen::Index nf = v.size() - 4;
  const VectorXd d2 = (jv[2] - jv[0]) / (2 * e), d3 = (jv[2] - 2 * jv[1] + jv[0]) / (e * e);
  EXPECT_GT(d2.head(nf).norm(), 1e-3 * jv[1].head(nf).norm());  // the residual is not linear along v
  EXPECT_LT((D.d2 - d2).head(nf).norm(), 1e-4 * d2.head(nf).norm());
  EXPECT_LT((D.d3 - d3).head(nf).norm(), 1e-4 * d3.head(nf).norm());
  std::printf("  D2: %.3e relative, D3: %.3e relative\n", (D.d2 - d2).head(nf).norm() / d2.head(nf).norm(),
              (D.d3 - d3).head(nf).norm() / d3.head(nf).norm());
}

TEST(Aeroelastic, HopfPointMatchesTheSpectrumAndThePaper) {
  const Comm comm;
  Coupled s = make(comm);
  HopfParams p;
  HopfState st;
  st.mu = 1.6311;
  st.omega = inverse_power(*s.pb, 1.0, st, p).im;
  const HopfState start = st;
  const HopfResult r = solve_hopf(*s.pb, st, p);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_LE(r.residual_final, 1e-8 * r.residual_initial);
  // inexact Newton (hopf.forcing, the default) against every step to hopf.linear_tolerance: the same
  // point, fewer Krylov iterations
  HopfParams fixed = p;
  fixed.forcing = false;
  HopfState sf = start;
  const HopfResult rf = solve_hopf(*s.pb, sf, fixed);
  ASSERT_TRUE(rf.converged) << rf.reason;
  if (comm.root())
    std::printf("forcing: %d Newton steps, %lld Krylov iterations; every step to 1e-3: %d, %lld; Ubar %.3e apart\n", r.iterations,
                r.linear_iterations, rf.iterations, rf.linear_iterations, std::abs(st.mu - sf.mu) / sf.mu);
  EXPECT_NEAR(st.mu, sf.mu, 1e-12 * sf.mu);
  EXPECT_NEAR(st.omega, sf.omega, 1e-12 * sf.omega);
  EXPECT_LT(r.linear_iterations, rf.linear_iterations);
  // the paper's very coarse value 1.6311; measured 1.6840 (1.6991 with the kappa = 0 defaults before
  // 2026-12-15). This grid (32 x 8 cells to 15 chords) is far from the grid limit (~1.616 at M = 0.5 from
  // medium and fine: README "The flow solver"); the earlier scheme (fixed limiter eps, mirrored wall
  // ghosts) gave 1.6236 here but 1.6765 on coarse: error cancellation
  EXPECT_NEAR(st.mu, 1.6311, 0.05 * 1.6311);
  // the eigenvalues of the dense exact A: the critical one on the axis at Ubar*, crossing with Ubar
  auto critical = [&](double ubar) {
    const Eigen::MatrixXd A = s.pb->dense_A(ubar);
    std::complex<double> best(-1e9, 0);
    if (comm.root()) {
      Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
      double dist = 1e9;
      for (int k = 0; k < A.rows(); ++k) {
        const auto l = es.eigenvalues()[k];
        const double d = std::abs(l - std::complex<double>(0.0, st.omega));
        if (d < dist) dist = d, best = l;
      }
    }
    return best;
  };
  const auto at = critical(st.mu), below = critical(0.99 * st.mu), above = critical(1.01 * st.mu);
  if (comm.root()) {
    std::printf("Ubar* %.8f omega %.8f; critical eigenvalue at 0.99 / 1 / 1.01 Ubar*: %+.3e / %+.3e / %+.3e (imag at Ubar* %.8f)\n",
                st.mu, st.omega, below.real(), at.real(), above.real(), at.imag());
    EXPECT_NEAR(at.imag(), st.omega, 1e-6 * st.omega);
    EXPECT_LT(std::abs(at.real()), 1e-8);
    EXPECT_LT(below.real(), 0.0);
    EXPECT_GT(above.real(), 0.0);
  }
  // the same point on one rank (a serial solve beside the distributed one)
  if (comm.size() > 1) {
    const Comm self(MPI_COMM_SELF);
    Coupled one = make(self);
    HopfState s1;
    s1.mu = 1.6311;
    s1.omega = inverse_power(*one.pb, 1.0, s1, p).im;
    ASSERT_TRUE(solve_hopf(*one.pb, s1, p).converged);
    EXPECT_NEAR(st.mu, s1.mu, 1e-8 * s1.mu);
    EXPECT_NEAR(st.omega, s1.omega, 1e-8 * s1.omega);
  }
}


namespace {

// The coupled problem without its fluid block on its own (has_A_ff false): the bordered systems then
// apply A through apply_A, one broadcast and one sum each, as a problem that cannot split A does. With
// abar, its "A" is Abar (eq. 28), applied that way: the reference for the systems on Abar.
class WithoutAff : public HopfProblem {
 public:
  WithoutAff(AeroelasticProblem& pb, bool abar) : pb_(pb), abar_(abar) {}
  const Comm& comm() const override { return pb_.comm(); }
  int fluid_size() const override { return pb_.fluid_size(); }
  int border_size() const override { return pb_.border_size(); }
  int normalisation_index() const override { return pb_.normalisation_index(); }
  void apply_A(double mu, const VectorXd& x, VectorXd& y) override {
    if (!abar_) return pb_.apply_A(mu, x, y);
    const int nf = fluid_size();
    std::vector<double> xs(4, 0.0), s(4);
    if (comm().root())
      for (int k = 0; k < 4; ++k) xs[k] = x[nf + k];
    comm().broadcast(xs);
    y.resize(x.size());
    pb_.apply_Abar_ff(x.data(), y.data());
    for (int k = 0; k < 4; ++k) y.head(nf) += xs[k] * A_fs()[k], s[k] = A_sf()[k].dot(x.head(nf));
    comm().sum(s);
    if (comm().root()) y.tail(4) = Eigen::Map<Eigen::Vector4d>(s.data()) + A_ss(mu) * Eigen::Map<Eigen::Vector4d>(xs.data());
  }
  void apply_Amu(double mu, const VectorXd& x, VectorXd& y) override { pb_.apply_Amu(mu, x, y); }
  const BlockMatrix<4>& Abar_ff() const override { return pb_.Abar_ff(); }
  const std::vector<VectorXd>& A_fs() const override { return pb_.A_fs(); }
  const std::vector<VectorXd>& A_sf() const override { return pb_.A_sf(); }
  Eigen::MatrixXd A_ss(double mu) const override { return pb_.A_ss(mu); }
  void apply_Abar_ff(const double* xf, double* yf) const override { pb_.apply_Abar_ff(xf, yf); }
  Cells cells() const override { return pb_.cells(); }

 private:
  AeroelasticProblem& pb_;
  bool abar_;
};

double relative(const Comm& comm, const VectorXd& a, const VectorXd& b) {
  return std::sqrt(comm.sum((a - b).squaredNorm()) / comm.sum(b.squaredNorm()));
}

}  // namespace

// The bordered systems' fused reductions (src/hopf/bordered.hpp): the operator apply with the border and
// the structural sums in one reduction equals the apply through apply_A (a broadcast and a sum per A);
// the operator on the preconditioner's output, with no reduction of its own, equals the two apart; and
// a TFQMR solve makes at most two reductions per iteration (its dot products, the Schur complement's
// sum), against nine through apply_A; an apply exchanges halos once (both halves of the real-form pair). Exact A (Newton, eq. 20) and Abar (27), with and without the border
// parameters, BILU(0) and the multilevel cycle.
TEST(Bordered, FusedReductionsGiveTheSameOperatorWithOneReductionPerApply) {
  const Comm comm;
  Coupled a = make(comm);
  const VectorXd P1 = direction(a, true, true), P2 = P1.array().sin().matrix() + 0.3 * direction(a, true, false);
  for (bool exact : {true, false})
    for (bool parameters : {true, false})
      for (Preconditioner prec : {Preconditioner::bilu0, Preconditioner::multilevel}) {
        BorderedOptions o;
        o.exact_A = exact, o.with_parameters = parameters, o.preconditioner = prec;
        WithoutAff plain_pb(*a.pb, !exact);
        BorderedOptions o_plain = o;
        o_plain.exact_A = true;  // its apply_A: A, or Abar the old way
        const BorderedSystem fused(*a.pb, 1.6, 0.75, P1, P2, o), plain(plain_pb, 1.6, 0.75, P1, P2, o_plain);
        const std::string what = std::string(exact ? "A" : "Abar") + (parameters ? ", bordered" : ", power") + ", " +
                                 kPreconditionerNames[int(prec)];
        const VectorXd z = fused.join(direction(a, true, true), 0.5 * P1, 0.7, -0.4);
        VectorXd y1, y2, q1, q2, y3;
        long long n0 = mpi_stats().reductions, e0 = mpi_stats().halo_exchanges;
        fused.apply(z, y1);
        EXPECT_EQ(mpi_stats().reductions - n0, 1) << what;
        EXPECT_EQ(mpi_stats().halo_exchanges - e0, 1) << what << ": both halves of the pair in one halo exchange";
        n0 = mpi_stats().reductions;
        plain.apply(z, y2);
        EXPECT_GE(mpi_stats().reductions - n0, 5) << what << ": the apply through apply_A";
        EXPECT_LT(relative(comm, y1, y2), 1e-13) << what;
        fused.precondition(z, q2);
        plain.apply(q2, y2);
        n0 = mpi_stats().reductions;
        fused.apply_preconditioned(z, q1, y3);
        EXPECT_EQ(mpi_stats().reductions - n0, 1) << what;
        EXPECT_LT(relative(comm, q1, q2), 1e-15) << what;
        EXPECT_LT(relative(comm, y3, y2), 1e-12) << what;
        KrylovParams kp;
        kp.rtol = 1e-6, kp.max_iterations = 400;
        VectorXd x;
        n0 = mpi_stats().reductions;
        const long long h0 = mpi_stats().halo_exchanges;
        const KrylovResult kr = solve_bordered(fused, y1, x, kp, comm);
        const long long used = mpi_stats().reductions - n0, halos = mpi_stats().halo_exchanges - h0;
        const double error = relative(comm, x, z);
        if (comm.root())
          std::printf("%s: TFQMR %d iterations, %lld reductions (%.2f per iteration), %.2f halo exchanges per "
                      "iteration, |x - z| / |z| %.1e\n",
                      what.c_str(), kr.iterations, used, double(used) / kr.iterations, double(halos) / kr.iterations, error);
        EXPECT_TRUE(kr.converged) << what << ": " << kr.reason;
        EXPECT_LE(used, 2 * kr.iterations + 8) << what;
        if (prec == Preconditioner::bilu0) {
          EXPECT_LE(halos, kr.iterations + 8) << what;  // one operator apply an iteration, one exchange each
        }
        EXPECT_LT(error, 1e-3) << what;
      }
}
