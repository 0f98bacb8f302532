// Time marching (DESIGN.md s8): the response fit on signals with known modes, the bisection, and the
// coupled responses on the coarse grid either side of the Hopf point found on the same grid: decay at
// 0.98 Ubar*, growth at 1.02 Ubar*; each response's growth rate and frequency those of the Jacobian's
// critical eigenvalue at its Ubar (inverse power iteration), and the frequency at the neutral point
// interpolated between the two responses that of the Hopf omega (issue 6).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "blocks/cmesh.hpp"
#include "src/flutter/flutter.hpp"
#include "src/march/response_fit.hpp"
#include "src/march/time_march.hpp"
#include "src/solvers/steady.hpp"

using namespace hopf;

TEST(ResponseFit, SeparatesTheFlutterModeFromTheOthers) {
  // a growing flutter mode, a decaying structural mode, a slow non-oscillating fluid mode, and noise
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1e-7);
  for (double sigma : {0.01, -0.008}) {
    std::vector<std::vector<double>> ch(2);
    const double dt = 0.125;
    for (int k = 0; k < 300; ++k) {
      const double t = k * dt;
      const double flutter = std::exp(sigma * t) * std::cos(0.77 * t), other = std::exp(-0.05 * t) * std::cos(1.3 * t + 1);
      const double slow = std::exp(-0.06 * t);
      ch[0].push_back(1e-3 * (flutter + 0.6 * other + 0.3 * slow) + 1e-3 * noise(rng));
      ch[1].push_back(1e-3 * (0.4 * std::exp(sigma * t) * std::sin(0.77 * t) - 1.2 * other + 0.1 * slow));
    }
    const ResponseFit f = fit_response(ch, dt, 0.0, 8.0, 8.16);
    ASSERT_TRUE(f.ok) << f.reason;
    EXPECT_NEAR(f.growth_rate, sigma, 2e-5) << "sigma " << sigma;
    EXPECT_NEAR(f.frequency, 0.77, 2e-5) << "sigma " << sigma;
  }
}

TEST(ResponseFit, RefusesANonOscillatingResponse) {
  std::vector<std::vector<double>> ch(1);
  for (int k = 0; k < 300; ++k) ch[0].push_back(std::exp(0.02 * k * 0.125));
  EXPECT_FALSE(fit_response(ch, 0.125, 0.0, 8.0, 8.0).ok);
}

TEST(Bisection, FindsTheZeroOfTheGrowthRateToTheBracketWidth) {
  int calls = 0;
  const BracketResult b = bisect_flutter(1.0, 2.0, 0.005, [&](double u) {
    ++calls;
    return 0.3 * (u - 1.2345) + 0.1 * (u - 1.2345) * (u - 1.2345);
  });
  ASSERT_TRUE(b.ok) << b.reason;
  EXPECT_LT((b.hi - b.lo) / b.lo, 0.005);
  EXPECT_LE(b.lo, 1.2345);
  EXPECT_GE(b.hi, 1.2345);
  EXPECT_NEAR(b.ubar_flutter, 1.2345, 1e-4);
  EXPECT_EQ(int(b.runs.size()), calls);
  EXPECT_FALSE(bisect_flutter(1.3, 2.0, 0.005, [](double u) { return u - 1.2345; }).ok) << "both ends unstable";
}

namespace {

struct Check {
  double mu_s, mach, ubar_start, omega_start;
};

// Hopf point on the coarse grid, then responses at 0.98 and 1.02 times it (through the flutter library).
void responses_either_side(const Check& c) {
  const Comm comm;
  ModelParams p;
  p.flow.mach = c.mach;
  p.structure.mu_s = c.mu_s;
  p.hopf.ubar_start = c.ubar_start, p.hopf.omega_start = c.omega_start;
  CoupledModel model =
      build_model(p, make_layout(coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), 4), comm), comm);
  const HopfPoint pt = solve_point(model, false);
  ASSERT_TRUE(pt.converged()) << pt.newton.reason;
  const HopfState& hs = pt.state;
  const HopfParams& hp = p.hopf;
  MarchParams mp;  // the defaults: dt 0.125, 3 orders per step, 0.001 deg, 4 cycles
  const int per_cycle = steps_per_cycle(mp, hs.omega);
  double g[2], w[2];
  int side = 0;
  for (double f : {0.98, 1.02}) {
    const Response resp = respond(model, mp, f * hs.mu, per_cycle, mp.cycles, false);
    const MarchResult& m = resp.run;
    ASSERT_TRUE(m.ok) << m.reason;
    EXPECT_EQ(m.steps_not_converged, 0);
    const ResponseFit& fit = resp.fit;
    ASSERT_TRUE(fit.ok) << fit.reason;
    HopfState at = hs;
    at.mu = f * hs.mu;
    const PowerResult ev = inverse_power(*model.problem, hs.omega, at, hp);
    if (comm.root())
      std::printf("mu_s %g, M %g: Hopf Ubar* %.6f, omega %.6f; at %.2f Ubar*: response %+.4e %.6f i, eigenvalue %+.4e %.6f i\n",
                  c.mu_s, c.mach, hs.mu, hs.omega, f, fit.growth_rate, fit.frequency, ev.re, ev.im);
    if (f < 1) {
      EXPECT_LT(fit.growth_rate, 0.0) << "0.98 Ubar* must decay";
    } else {
      EXPECT_GT(fit.growth_rate, 0.0) << "1.02 Ubar* must grow";
    }
    EXPECT_NEAR(fit.growth_rate, ev.re, 0.15 * std::abs(ev.re));
    EXPECT_NEAR(fit.frequency, ev.im, 0.005 * ev.im);
    g[side] = fit.growth_rate, w[side] = fit.frequency, ++side;
  }
  const double neutral = w[0] - g[0] * (w[1] - w[0]) / (g[1] - g[0]);
  if (comm.root()) std::printf("  frequency at the interpolated neutral point %.6f (Hopf omega %.6f)\n", neutral, hs.omega);
  EXPECT_NEAR(neutral, hs.omega, 0.01 * hs.omega);
}

}  // namespace

TEST(March, LightCaseMach05DecaysBelowAndGrowsAboveTheHopfPoint) { responses_either_side({10, 0.5, 1.6311, 0.75}); }
TEST(March, LightCaseMach085DecaysBelowAndGrowsAboveTheHopfPoint) { responses_either_side({10, 0.85, 1.6311, 0.75}); }
TEST(March, HeavyCaseMach05DecaysBelowAndGrowsAboveTheHopfPoint) { responses_either_side({100, 0.5, 4.9, 0.225}); }
