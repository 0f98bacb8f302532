// The grid convergence band of hopf sweep --levels (src/flutter/levels.hpp) on values with known answers:
// f(h) = f0 + c h^p on three grids h = 4, 2, 1 gives the order p and the extrapolate f0 exactly; an order
// above the formal one is held at it; levels that do not settle monotonically get the spread as band; two
// levels use the formal order and the safety factor 3; a failed level cuts the comparison.
#include <gtest/gtest.h>

#include <cmath>

#include "src/flutter/levels.hpp"

using namespace hopf;

namespace {
std::vector<double> power_law(double f0, double c, double p) { return {f0 + c * std::pow(4.0, p), f0 + c * std::pow(2.0, p), f0 + c}; }
}  // namespace

TEST(GridConvergence, ThreeLevelsGiveTheOrderAndTheExactExtrapolate) {
  for (double p : {1.0, 1.5, 2.0})
    for (double c : {0.03, -0.07}) {
      const GridConvergence g = grid_convergence(power_law(1.7, c, p));
      EXPECT_EQ(g.kind, "monotone");
      EXPECT_NEAR(g.observed_order, p, 1e-12);
      EXPECT_NEAR(g.extrapolated, 1.7, 1e-12);
      // GCI = 1.25 |f1 - f2| / (2^p - 1) = 1.25 |c| (2^p - 1) / (2^p - 1)
      EXPECT_NEAR(g.gci, 1.25 * std::abs(c), 1e-12);
      EXPECT_NEAR(g.low, 1.7 + c - g.gci, 1e-12);
      EXPECT_NEAR(g.high, 1.7 + c + g.gci, 1e-12);
      EXPECT_TRUE(g.low <= 1.7 && 1.7 <= g.high);
    }
}

TEST(GridConvergence, AnOrderAboveTheFormalOneIsHeldAtIt) {
  const GridConvergence g = grid_convergence(power_law(1.0, 0.01, 3.0));
  EXPECT_NEAR(g.observed_order, 3.0, 1e-12);
  const double e21 = 0.01 - 0.08;                                    // f1 - f2
  EXPECT_NEAR(g.extrapolated, 1.01 + e21 / 3.0, 1e-12);              // with 2^2 - 1
  EXPECT_NEAR(g.gci, 1.25 * std::abs(e21) / 3.0, 1e-12);             // wider than the order-3 band
  EXPECT_TRUE(g.low <= 1.0 && 1.0 <= g.high);
}

TEST(GridConvergence, ShockedFlowsFormalOrderOneHoldsTheBandWider) {
  const GridConvergence g = grid_convergence(power_law(1.0, 0.01, 1.5), 1.0);
  EXPECT_NEAR(g.observed_order, 1.5, 1e-12);
  const double e21 = 0.01 * (1.0 - std::pow(2.0, 1.5));
  EXPECT_NEAR(g.extrapolated, 1.01 + e21, 1e-12);          // with 2^1 - 1
  EXPECT_NEAR(g.gci, 1.25 * std::abs(e21), 1e-12);
  const GridConvergence two = grid_convergence({1.04, 1.01}, 1.0);
  EXPECT_NEAR(two.extrapolated, 0.98, 1e-12);               // 1.01 + (1.01 - 1.04) / 1
  EXPECT_NEAR(two.gci, 0.09, 1e-12);                        // 3 |e21| / 1
}

TEST(GridConvergence, OscillatingOrDivergingLevelsGetTheSpreadAsBand) {
  const GridConvergence o = grid_convergence({1.0, 1.1, 1.05});
  EXPECT_EQ(o.kind, "oscillatory");
  EXPECT_TRUE(std::isnan(o.observed_order));
  EXPECT_DOUBLE_EQ(o.extrapolated, 1.05);
  EXPECT_NEAR(o.gci, 1.25 * 0.1, 1e-12);
  const GridConvergence d = grid_convergence({1.0, 1.01, 1.03});
  EXPECT_EQ(d.kind, "diverging");
  EXPECT_NEAR(d.gci, 1.25 * 0.03, 1e-12);
  const GridConvergence same = grid_convergence({2.0, 2.0, 2.0});
  EXPECT_EQ(same.kind, "monotone");
  EXPECT_EQ(same.gci, 0.0);
}

TEST(GridConvergence, TwoLevelsUseTheFormalOrderAndSafetyFactorThree) {
  const GridConvergence g = grid_convergence({1.04, 1.01});
  EXPECT_EQ(g.kind, "two levels");
  EXPECT_NEAR(g.extrapolated, 1.0, 1e-12);  // 1.01 + (1.01 - 1.04) / 3
  EXPECT_NEAR(g.gci, 0.03, 1e-12);          // 3 |e21| / 3
  // the finest three count where there are more
  const GridConvergence four = grid_convergence({5.0, 1.7 + 0.03 * 4, 1.7 + 0.03 * 2, 1.7 + 0.03});
  EXPECT_NEAR(four.observed_order, 1.0, 1e-12);
  EXPECT_NEAR(four.extrapolated, 1.7, 1e-12);
}

TEST(GridConvergence, AFailedLevelCutsTheComparison) {
  const GridConvergence a = grid_convergence({NAN, 1.04, 1.01});
  EXPECT_EQ(a.kind, "two levels");
  EXPECT_NEAR(a.extrapolated, 1.0, 1e-12);
  const GridConvergence b = grid_convergence({1.1, 1.04, NAN});
  EXPECT_EQ(b.kind, "incomplete");
  EXPECT_TRUE(std::isnan(b.gci) && std::isnan(b.extrapolated));
  const GridConvergence c = grid_convergence({1.1, NAN, 1.01});
  EXPECT_EQ(c.kind, "incomplete");
  EXPECT_DOUBLE_EQ(c.extrapolated, 1.01);
  EXPECT_TRUE(std::isnan(c.gci));
}
