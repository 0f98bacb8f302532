// The general Hopf system (an equilibrium that moves with Ubar, flutter at mean incidence): its second
// derivative block against differences of exact Jacobian-vector products, the zero-incidence point
// against the symmetric solver's, and the point at incidence against the crossing found independently
// (static equilibria at a series of Ubar, the critical eigenvalue of each, a secant on its real part).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "blocks/cmesh.hpp"
#include "src/flutter/equilibrium.hpp"
#include "src/flutter/point.hpp"
#include "src/flutter/response.hpp"
#include "src/flutter/spectrum.hpp"

using namespace hopf;

namespace {

ModelParams light(double alpha_deg, double mach = 0.5) {
  ModelParams p;  // light case, Table 1
  p.flow.mach = mach;
  p.flow.alpha_deg = alpha_deg;
  p.hopf.ubar_start = 1.6311;
  p.hopf.omega_start = 0.75;
  return p;
}

std::shared_ptr<const Layout> grid(const Comm& comm, int stride) {
  return make_layout(coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), stride), comm);
}

double max_norm(const Comm& comm, const VectorXd& v) { return comm.max(v.lpNorm<Eigen::Infinity>()); }

}  // namespace

// B(P, v) = d/de A(w0 + e v) P: the polarised second differences of the coupled residual against
// central differences of the exact products of the linearisations rebuilt at w0 -+ e v (grid moved),
// along the inverse-power mode P and a direction v with fluid and structure parts.
TEST(GeneralHopf, SecondDerivativeBlockMatchesDifferencesOfExactProducts) {
  const Comm comm;
  ModelParams p = light(1.0);
  p.solver.contact_band = 0.05;  // the flux smooth enough for second derivatives (docs/validation.md s10)
  CoupledModel m = build_model(p, grid(comm, 8), comm);
  ASSERT_FALSE(m.symmetric);
  HopfParams hp = p.hopf;
  HopfState st;
  st.mu = 1.6311;
  inverse_power(*m.problem, 0.75, st, hp);
  MovingEquilibrium eq(m);
  const VectorXd w0 = eq.equilibrium();
  VectorXd v = VectorXd::Zero(w0.size());
  for (int c = 0; c < eq.fluid_size(); ++c) v[c] = 1e-2 * std::sin(0.37 * c + comm.rank()) * std::abs(w0[c]);
  if (comm.root()) v.tail(4) << 0.02, 0.0, 0.03, 0.0;
  for (const VectorXd* P : {&st.P1, &st.P2}) {
    VectorXd B;
    eq.second_derivative(1.6311, *P, v, B);
    const double e = 1e-5;
    VectorXd yp, ym;
    eq.set_equilibrium(w0 + e * v);
    eq.apply_A(1.6311, *P, yp);
    eq.set_equilibrium(w0 - e * v);
    eq.apply_A(1.6311, *P, ym);
    eq.set_equilibrium(w0);
    const VectorXd fd = (yp - ym) / (2 * e);
    const double err = max_norm(comm, B - fd) / max_norm(comm, fd);
    if (comm.root()) std::printf("B(P, v): %.3e relative (max norm) against the differences of exact products\n", err);
    EXPECT_LT(err, 1e-4);
    EXPECT_GT(max_norm(comm, fd), 1e-3);
  }
}

// Zero incidence: the general system (hopf.system = general) reproduces the symmetric solver's point.
TEST(GeneralHopf, ZeroIncidenceReproducesTheSymmetricPoint) {
  const Comm comm;
  for (double mu_s : {10.0, 100.0}) {
    ModelParams p = light(0.0);
    p.structure.mu_s = mu_s;
    if (mu_s == 100.0) p.hopf.ubar_start = 4.6, p.hopf.omega_start = 0.25;  // heavy case start
    CoupledModel a = build_model(p, grid(comm, 4), comm);
    ASSERT_TRUE(a.symmetric);
    const HopfPoint pa = solve_point(a, false);
    p.hopf.system = HopfSystem::general;
    CoupledModel b = build_model(p, grid(comm, 4), comm);
    ASSERT_FALSE(b.symmetric);
    const HopfPoint pb = solve_point(b, false);
    ASSERT_TRUE(pa.converged() && pb.converged()) << pa.newton.reason << " / " << pb.newton.reason;
    if (comm.root())
      std::printf("mu_s %g: Ubar %.15f (symmetric) %.15f (general), omega %.15f %.15f\n", mu_s, pa.state.mu, pb.state.mu,
                  pa.state.omega, pb.state.omega);
    EXPECT_NEAR(pb.state.mu, pa.state.mu, 1e-10 * pa.state.mu);
    EXPECT_NEAR(pb.state.omega, pa.state.omega, 1e-10 * pa.state.omega);
    EXPECT_LT(b.ws0.norm(), 1e-12);
  }
}

// At 1 deg incidence the Hopf point is the crossing of the critical eigenvalue of A at the static
// equilibrium of each Ubar (secant on its real part), Ubar and omega to 1e-6; the equilibrium there
// deflected nose-up, and the point far from the symmetric one's.
TEST(GeneralHopf, PointAtIncidenceIsTheSpectrumsCrossing) {
  const Comm comm;
  ModelParams p = light(1.0);
  CoupledModel m = build_model(p, grid(comm, 8), comm);
  ASSERT_FALSE(m.symmetric);
  const HopfPoint pt = solve_point(m, false);
  ASSERT_TRUE(pt.converged()) << pt.newton.reason;
  EXPECT_GT(m.ws0[kAlpha], 0.01);
  const double ubar = pt.state.mu, omega = pt.state.omega;
  auto critical = [&](double u, double* im) {
    set_equilibrium_ubar(m, u);
    const std::vector<Eigenvalue> e = eigen_near(m, u, omega, 4);
    Eigenvalue best = e.at(0);
    for (const Eigenvalue& x : e)
      if (std::hypot(x.first, x.second - omega) < std::hypot(best.first, best.second - omega)) best = x;
    *im = best.second;
    return best.first;
  };
  double u0 = 0.98 * ubar, u1 = 1.02 * ubar, im0, im1;
  double r0 = critical(u0, &im0), r1 = critical(u1, &im1);
  EXPECT_LT(r0, 0.0);
  EXPECT_GT(r1, 0.0);
  for (int k = 0; k < 12 && std::abs(u1 - u0) > 1e-13 * ubar; ++k) {
    const double u2 = u1 - r1 * (u1 - u0) / (r1 - r0);
    u0 = u1, r0 = r1, im0 = im1;
    u1 = u2, r1 = critical(u1, &im1);
  }
  if (comm.root())
    std::printf("alpha 1 deg: Hopf Ubar %.12f omega %.12f; crossing Ubar %.12f omega %.12f; alpha0 %.6f deg\n", ubar, omega, u1,
                im1, m.ws0[kAlpha] * 180 / M_PI);
  EXPECT_NEAR(u1, ubar, 1e-6 * ubar);
  EXPECT_NEAR(im1, omega, 1e-6 * omega);
}

// Time marching from the deflected equilibrium at the run's Ubar (plus the pitch disturbance): the motion
// stays about the equilibrium (no static transient), decays at 0.98 Ubar* and grows at 1.02 Ubar*.
TEST(GeneralHopf, MarchingFromTheDeflectedEquilibriumDecaysBelowAndGrowsAbove) {
  const Comm comm;
  CoupledModel m = build_model(light(1.0), grid(comm, 8), comm);
  const HopfPoint pt = solve_point(m, false);
  ASSERT_TRUE(pt.converged()) << pt.newton.reason;
  MarchParams mp;
  const int per_cycle = steps_per_cycle(mp, pt.state.omega);
  for (double f : {0.98, 1.02}) {
    const Response r = respond(m, mp, f * pt.state.mu, per_cycle, 6, false);
    ASSERT_TRUE(r.ok()) << r.fit.reason;
    double dev = 0;
    for (const MarchSample& s : r.run.history) dev = std::max(dev, std::abs(s.alpha - m.ws0[kAlpha]));
    if (comm.root())
      std::printf("march at %.2f Ubar*: growth rate %+.4e, frequency %.5f, largest |alpha - alpha0| %.3e deg (alpha0 %.4f deg)\n", f,
                  r.fit.growth_rate, r.fit.frequency, dev * 180 / M_PI, m.ws0[kAlpha] * 180 / M_PI);
    EXPECT_LT(dev, 5 * mp.pitch_deg * M_PI / 180);  // about the equilibrium, not released from rest
    if (f < 1) EXPECT_LT(r.fit.growth_rate, 0.0);
    else EXPECT_GT(r.fit.growth_rate, 0.0);
  }
}

// The Mach number as the trace's second parameter: R_M against the independent route of the steady
// solver (A dw0/dM + R_M = 0 along the equilibria of M -+ 1e-3, solved from scratch at a fixed Ubar), and
// (dA/dM) x against central differences of the exact products of linearisations rebuilt at M -+ e.
TEST(GeneralHopf, MachDerivativesMatchSteadyStatesAndRebuiltProducts) {
  const Comm comm;
  const auto layout = grid(comm, 8);
  ModelParams p = light(1.0, 0.7);
  p.solver.contact_band = 0.05;  // the flux smooth enough for second derivatives (docs/validation.md s10)
  EquilibriumStart es;
  es.ubar = 1.6;
  auto model_at = [&](double mach) {
    ModelParams q = p;
    q.flow.mach = mach;
    return build_model(q, layout, comm, false, nullptr, es);
  };
  CoupledModel m = model_at(0.7);
  MovingEquilibrium eq(m);
  ASSERT_TRUE(eq.has_nu());
  EXPECT_EQ(eq.nu(), 0.7);
  const VectorXd w0 = eq.equilibrium();
  // R_M: the equilibria either side
  const double d = 2e-4;
  CoupledModel mp = model_at(0.7 + d), mm = model_at(0.7 - d);
  const VectorXd dw = (MovingEquilibrium(mp).equilibrium() - MovingEquilibrium(mm).equilibrium()) / (2 * d);
  VectorXd RM, Adw;
  eq.apply_Rnu(1.6, RM);
  eq.apply_A(1.6, dw, Adw);
  const double nRM = max_norm(comm, RM), err = max_norm(comm, Adw + RM) / nRM;
  if (comm.root()) std::printf("A dw0/dM + R_M: %.3e relative to |R_M| = %.4e (max norm)\n", err, nRM);
  EXPECT_GT(nRM, 1e-2);
  EXPECT_LT(err, 1e-3);
  // A_M x along a direction with fluid and structure parts
  VectorXd v = VectorXd::Zero(w0.size());
  for (int c = 0; c < eq.fluid_size(); ++c) v[c] = std::cos(0.21 * c + comm.rank());
  if (comm.root()) v.tail(4) << 0.3, -0.2, 0.5, 0.1;
  VectorXd AM, yp, ym;
  eq.apply_Anu(1.6, v, AM);
  const double e = 1e-5;
  eq.set_nu(0.7 + e), eq.set_equilibrium(w0), eq.apply_A(1.6, v, yp);
  eq.set_nu(0.7 - e), eq.set_equilibrium(w0), eq.apply_A(1.6, v, ym);
  eq.set_nu(0.7), eq.set_equilibrium(w0);
  const VectorXd fd = (yp - ym) / (2 * e);
  const double nfd = max_norm(comm, fd), err2 = max_norm(comm, AM - fd) / nfd;
  if (comm.root()) std::printf("A_M x: %.3e relative (max norm) against the differences of rebuilt exact products\n", err2);
  EXPECT_GT(nfd, 1e-2);
  EXPECT_LT(err2, 1e-4);
}
