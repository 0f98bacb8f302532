// The steady solver on the coarse NACA0012 grid: M = 0.8 at zero incidence converges by 10 orders
// with zero lift, a symmetric solution and a shock near mid-chord on each surface; at 1.25 degrees
// the lift does not depend on the number of ranks; subsonic drag (numerical entropy drag only) is
// positive and falls under refinement.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "blocks/cmesh.hpp"
#include "src/discretisation/loads.hpp"
#include "src/solvers/steady.hpp"

using namespace hopf;

namespace {

std::vector<Block> grid(int stride) { return coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), stride); }

FlowConfig config(double mach, double alpha_deg) {
  FlowConfig c;
  c.inf = freestream(mach, alpha_deg * M_PI / 180.0, 1.4);
  return c;
}

struct SteadyRun {
  SteadyResult res;
  Loads loads;
  std::vector<WallPoint> cp;
};

SteadyRun solve(const Comm& comm, double alpha_deg, double drop, double mach = 0.8, int stride = 4,
                SteadyParams p = SteadyParams{}) {
  const Layout L(grid(stride), comm.size());
  Euler E(L, comm, config(mach, alpha_deg));
  Field w = E.make_field();
  E.fill(w, E.config().inf);
  p.residual_drop = drop;
  SteadyRun r;
  r.res = solve_steady(E, w, p);
  r.loads = compute_loads(E, w, alpha_deg * M_PI / 180.0, 0.4, 0.0);
  r.cp = wall_cp(E, w);
  return r;
}

}  // namespace

TEST(Steady, Mach08ZeroIncidenceSymmetricWithShocks) {
  const Comm comm;
  const SteadyRun r = solve(comm, 0.0, 10.0);
  EXPECT_TRUE(r.res.converged) << r.res.reason;
  EXPECT_GE(r.res.drop_orders(), 10.0);
  EXPECT_LT(r.res.steps, 150);
  EXPECT_LT(std::abs(r.loads.CL), 1e-8);
  EXPECT_LT(std::abs(r.loads.CM), 1e-8);
  EXPECT_GT(r.loads.CD, 0.0);  // wave drag
  if (!comm.root()) return;
  // the wall points run lower TE -> LE -> upper TE: point k mirrors point n-1-k
  const size_t n = r.cp.size();
  ASSERT_EQ(n, 48u);
  for (size_t k = 0; k < n / 2; ++k) {
    EXPECT_NEAR(r.cp[k].x, r.cp[n - 1 - k].x, 1e-12);
    EXPECT_NEAR(r.cp[k].cp, r.cp[n - 1 - k].cp, 1e-8) << "asymmetric at x = " << r.cp[k].x;
  }
  // the shock: the steepest compression (largest rise of C_p along the flow) near mid-chord
  for (int side : {-1, 1}) {
    double steepest = 0, at = 0;
    for (size_t k = 0; k + 1 < n / 2; ++k) {
      const WallPoint &a = side > 0 ? r.cp[n / 2 + k] : r.cp[n / 2 - 1 - k], &b = side > 0 ? r.cp[n / 2 + k + 1] : r.cp[n / 2 - 2 - k];
      if (a.x < 0.1) continue;  // not the leading-edge expansion
      const double rise = (b.cp - a.cp) / (b.x - a.x);
      if (rise > steepest) steepest = rise, at = 0.5 * (a.x + b.x);
    }
    EXPECT_GT(at, 0.35) << "side " << side;
    EXPECT_LT(at, 0.65) << "side " << side;
    EXPECT_GT(steepest, 5.0) << "side " << side;  // a jump of about 0.7 over a few cells
  }
}

TEST(Steady, LiftIndependentOfRankCount) {
  const Comm comm, self(MPI_COMM_SELF);
  const SteadyRun par = solve(comm, 1.25, 12.0), ser = solve(self, 1.25, 12.0);
  EXPECT_TRUE(par.res.converged && ser.res.converged);
  EXPECT_GT(ser.loads.CL, 0.2);
  EXPECT_NEAR(par.loads.CL, ser.loads.CL, 1e-10 * ser.loads.CL);
  EXPECT_NEAR(par.loads.CD, ser.loads.CD, 1e-9 * ser.loads.CD);
}

// The polished steady state (SteadyParams::polish, as the Hopf solve uses it) is the same whatever
// Krylov path and rank count led to it: its last Newton steps use the binary128 residual and end on
// the double nearest the discrete root. Two different paths (TFQMR on this communicator, GMRES with
// tighter linear solves on one rank) are compared; without those steps they end a double residual's
// round-off apart (measured below, the control).
namespace {

std::vector<double> global_state(const Euler& E, const Field& w) {
  std::vector<double> mine;
  for (int c = 0; c < E.local_cells(); ++c) {
    mine.push_back(E.cell_global()[c]);
    for (int v = 0; v < 4; ++v) mine.push_back(w.data()[E.cell_slot()[c] * 4 + v]);
  }
  const std::vector<double> all = E.comm().gather_all(mine);
  std::vector<double> g(all.size() / 5 * 4);
  for (size_t k = 0; k < all.size(); k += 5)
    for (int v = 0; v < 4; ++v) g[size_t(all[k]) * 4 + v] = all[k + 1 + v];
  return g;
}

double polished_difference(int extended_steps) {
  const Comm comm, self(MPI_COMM_SELF);
  std::vector<double> states[2];
  for (int run = 0; run < 2; ++run) {
    const Comm& c = run == 0 ? comm : self;
    const Layout L(grid(4), c.size());
    Euler E(L, c, config(0.8, 0.0));
    Field w = E.make_field();
    E.fill(w, E.config().inf);
    SteadyParams p;
    p.residual_drop = 12.0;
    p.polish = true;
    p.extended_polish_steps = extended_steps;
    if (run == 1) p.krylov = KrylovMethod::gmres, p.linear_tolerance = 0.02;
    const SteadyResult r = solve_steady(E, w, p);
    EXPECT_TRUE(r.converged) << r.reason;
    states[run] = global_state(E, w);
  }
  double d = 0;
  for (size_t k = 0; k < states[0].size(); ++k) d = std::max(d, std::abs(states[0][k] - states[1][k]));
  return d;
}

}  // namespace

TEST(Steady, PolishedStateIsTheSameWhateverThePathAndRankCount) {
  const double with = polished_difference(2), without = polished_difference(0);
  if (Comm().root()) std::printf("largest state difference: %.2e polished in binary128, %.2e in double only\n", with, without);
  EXPECT_LT(with, 1e-15);     // at most an ulp of the largest entries (measured 2.2e-16 on 1-3 ranks, one binary128 step)
  EXPECT_GT(without, 1e-14);  // the control, so the test can tell (measured 8e-14 to 1.3e-13)
}

// Subsonic Euler flow has no drag: what the scheme gives is the entropy its dissipation makes, which
// is positive and falls with the grid (measured at M = 0.5, 1.25 deg: 0.052, 0.023, 0.008 on the very
// coarse, coarse, medium grids with kappa = 1/3; 0.057, 0.027, 0.009 with kappa = 0). The paper's wall extrapolation (3 p_0 - p_1) / 2 failed
// this: negative drag (thrust) of -0.004 to -0.007 on the medium and fine grids.
TEST(Steady, SubsonicDragPositiveAndFallingWithTheGrid) {
  const Comm comm;
  double previous = 1.0;
  for (int stride : {8, 4, 2}) {
    const SteadyRun r = solve(comm, 1.25, 10.0, 0.5, stride);
    EXPECT_TRUE(r.res.converged) << r.res.reason;
    if (comm.root()) std::printf("stride %d: CD %.5f\n", stride, r.loads.CD);
    EXPECT_GT(r.loads.CD, 0.0) << "stride " << stride;
    EXPECT_LT(r.loads.CD, 0.6 * previous) << "stride " << stride;
    previous = r.loads.CD;
  }
}

// M = 0.95 at zero incidence, coarse grid, default settings: with the far field's upstream side
// switched on the sign of the normal speed, the straight far-field sides (normal speed near zero)
// toggled between Newton steps and |R| stalled 5.75 orders down in the corner cell beside the outflow
// (measured with kappa = 1/3, 2026-12-15); with the blended switch it converges in about 25 steps.
TEST(Steady, TransonicFarFieldAlongTheFlowDoesNotStallTheResidual) {
  const Comm comm;
  const SteadyRun r = solve(comm, 0.0, 10.0, 0.95);
  EXPECT_TRUE(r.res.converged) << r.res.reason;
  EXPECT_LT(r.res.steps, 60);
}

TEST(Steady, AnInadmissibleUpdateIsRetriedAtASmallerCflAndTheSolutionIsTheSame) {
  // M = 0.95 from the free stream at CFL 1e7 with loose linear solves: early updates make the
  // pressure negative near the wall; each is rejected and retried at a quarter of the CFL
  const Comm comm;
  SteadyParams rough;
  rough.cfl_start = 1e7;
  rough.cfl_max = 1e8;
  rough.linear_tolerance = 0.5;
  const SteadyRun r = solve(comm, 0.0, 10.0, 0.95, 4, rough);
  ASSERT_TRUE(r.res.converged) << r.res.reason;
  EXPECT_GT(r.res.retries, 0);
  bool named = false;
  for (const SteadyStep& s : r.res.history)
    named |= s.retries > 0 && s.retry_reason.find("pressure") != std::string::npos &&
             s.retry_reason.find("block") != std::string::npos && s.retry_reason.find("cell (") != std::string::npos;
  EXPECT_TRUE(named) << "a rejected update names the cell and the variable";
  const SteadyRun ref = solve(comm, 0.0, 10.0, 0.95, 4);
  EXPECT_EQ(ref.res.retries, 0);
  EXPECT_NEAR(r.loads.CD, ref.loads.CD, 1e-7);
}

// A continuation start at the next Mach number (rebase_mach, physics/gas.hpp): the free stream goes to
// the free stream, the pressure coefficient and the entropy relative to the free stream are kept; from
// the M = 0.5 solution moved to M = 0.55 the steady solve takes fewer steps than from that solution as
// it is (which carries p_inf of M = 0.5 everywhere and converges only as the far field's change travels
// in: measured 6 against 11 steps on this grid, 10 against 33 on fine) and reaches the same state.
TEST(Steady, AStartMovedToTheNextMachNumberConvergesInFewerSteps) {
  const double g = 1.4, m1 = 0.5, m2 = 0.55;
  const Cons<double> inf2 = to_cons(freestream(m2, 0.0, g), g), moved_inf = rebase_mach(to_cons(freestream(m1, 0.0, g), g), m1, m2, g);
  for (int v = 0; v < 4; ++v) EXPECT_NEAR(moved_inf[v], inf2[v], 1e-14) << v;
  const Prim<double> q{1.3, 0.2, -0.1, 1.6};  // a state near a stagnation point at M = 0.5
  const Prim<double> r = to_prim(rebase_mach(to_cons(q, g), m1, m2, g), g);
  const double pinf1 = 1.0 / (g * m1 * m1), pinf2 = 1.0 / (g * m2 * m2);
  EXPECT_NEAR(r[3] - pinf2, q[3] - pinf1, 1e-13);                                  // Cp (q_inf = 1/2 at both)
  EXPECT_NEAR(r[3] / std::pow(r[0], g) / pinf2, q[3] / std::pow(q[0], g) / pinf1, 1e-13);  // entropy
  EXPECT_EQ(r[1], q[1]);
  EXPECT_EQ(r[2], q[2]);
  const Prim<double> low{0.3, 1.5, 0.0, 0.2};  // a shift to below a tenth: scaled instead
  EXPECT_NEAR(to_prim(rebase_mach(to_cons(low, g), m1, m2, g), g)[3], 0.2 * pinf2 / pinf1, 1e-14);

  const Comm comm;
  const Layout L(grid(4), comm.size());
  Euler E1(L, comm, config(m1, 0.0)), E2(L, comm, config(m2, 0.0));
  Field w1 = E1.make_field();
  E1.fill(w1, E1.config().inf);
  SteadyParams p;
  p.residual_drop = 10.0;
  ASSERT_TRUE(solve_steady(E1, w1, p).converged);
  Field as_is = w1, moved = w1;
  for (int c = 0; c < E1.local_cells(); ++c) {
    double* w = moved.data() + E1.cell_slot()[c] * 4;
    const Cons<double> m = rebase_mach({w[0], w[1], w[2], w[3]}, m1, m2, g);
    std::copy(m.begin(), m.end(), w);
  }
  const double reference = freestream_residual(E2);
  const SteadyResult a = solve_steady(E2, as_is, p, {}, reference), b = solve_steady(E2, moved, p, {}, reference);
  ASSERT_TRUE(a.converged) << a.reason;
  ASSERT_TRUE(b.converged) << b.reason;
  if (comm.root()) std::printf("steps from the M = 0.5 state: %d as it is, %d moved to M = 0.55\n", a.steps, b.steps);
  EXPECT_LT(b.steps, a.steps * 2 / 3);
  const std::vector<double> sa = global_state(E2, as_is), sb = global_state(E2, moved);
  double d = 0;
  for (size_t k = 0; k < sa.size(); ++k) d = std::max(d, std::abs(sa[k] - sb[k]));
  EXPECT_LT(d, 1e-8);
}
