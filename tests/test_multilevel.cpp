// The multilevel preconditioner (src/linalg/multilevel.hpp) on the coarse NACA0012 grid, on any
// number of ranks: the groups of every level cover each cell once and nest; restriction and
// prolongation keep a constant and are adjoint up to the cell volumes; the coarse operators are the
// Galerkin products of the fine one, and those match the coarse grid's own Jacobian; a V-cycle preconditioned solve of a steady Newton system needs
// fewer Krylov iterations than BILU(0) alone and reaches the same solution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <random>

#include "blocks/agglomerate.hpp"
#include "blocks/cmesh.hpp"
#include "src/linalg/multilevel.hpp"
#include "src/flutter/point.hpp"
#include "src/linalg/operator.hpp"
#include "src/solvers/steady.hpp"

using namespace hopf;

namespace {

std::vector<Block> grid(int stride) { return coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), stride); }

std::vector<double> random_vector(size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(n);
  for (double& x : v) x = u(gen);
  return v;
}

double sum_all(const Comm& comm, double v) { return comm.sum(v); }

// A transonic flow a few orders into its steady solve (M 0.8, 1.25 deg: shocks, lift) and the matrix
// D - Abar of its next implicit step at CFL cfl, as the steady solver forms it.
struct SteadySystem {
  Layout layout;
  Euler E;
  Field w;
  BlockMatrix<4> M;
  std::vector<double> D;
  SteadySystem(const Comm& comm, double cfl, int stride = 4)
      : layout(grid(stride), comm.size()), E(layout, comm, [] {
          FlowConfig c;
          c.inf = freestream(0.8, 1.25 * M_PI / 180.0, 1.4);
          return c;
        }()),
        w(E.make_field()), M(E.pattern_modified()) {
    E.fill(w, E.config().inf);
    SteadyParams p;
    p.residual_drop = 3.0;
    solve_steady(E, w, p);
    E.fill_halo(w);
    E.jacobian_modified(w, M);
    E.local_timestep(w, cfl, D);
    for (int r = 0; r < M.rows; ++r) {
      for (int k = M.row_ptr[r]; k < M.row_ptr[r + 1]; ++k) M.val[k] *= -1.0;
      M.val[M.diag[r]].diagonal().array() += 1.0 / D[r];
    }
  }
};

}  // namespace

TEST(Multilevel, GroupsCoverEveryCellOnceAndNestAcrossLevels) {
  const Comm comm;
  const Layout L(grid(4), comm.size());
  const Agglomeration agg(L, 6);
  ASSERT_GE(agg.levels(), 3);
  for (int lev = 0; lev < agg.levels(); ++lev) {
    std::vector<int> seen(L.cells(), 0);
    for (int r = 0; r < L.ranks(); ++r)
      for (int g = 0; g < agg.count(lev, r); ++g) {
        const std::vector<int> cells = agg.cells_of(lev, r, g);
        EXPECT_GE(cells.size(), 1u);
        EXPECT_LE(cells.size(), size_t(1) << (2 * lev));
        for (int c : cells) {
          ++seen[c];
          const Agglomeration::Owner o = agg.of_global(c, lev);
          EXPECT_EQ(o.rank, r);
          EXPECT_EQ(o.index, g);
          if (lev + 1 < agg.levels()) {
            EXPECT_EQ(agg.of_global(c, lev + 1).index, agg.parent(lev, r, g));
          }
        }
      }
    for (int c = 0; c < L.cells(); ++c) ASSERT_EQ(seen[c], 1) << "level " << lev << ", cell " << c;
    if (lev > 0) {
      EXPECT_LT(agg.total(lev), agg.total(lev - 1));
    }
  }
  EXPECT_EQ(agg.total(0), L.cells());
}

TEST(Multilevel, TransfersKeepAConstantAndAreAdjointUpToTheVolumes) {
  const Comm comm;
  const SteadySystem s(comm, 100.0);
  const Agglomeration agg(s.layout, 4);
  const Multilevel<4> ml(s.M, s.E.cell_global(), s.E.slot_global(), s.E.volume(), agg, comm, MultilevelParams{});
  ASSERT_EQ(ml.levels(), 4);
  // the volume of each group, level by level: P^T V 1 from the cells, then sums
  std::vector<std::vector<double>> vol(ml.levels());
  vol[0].assign(size_t(ml.rows(0)) * 4, 0.0);
  for (int c = 0; c < ml.rows(0); ++c)
    for (int v = 0; v < 4; ++v) vol[0][c * 4 + v] = s.E.volume()[c];
  std::vector<double> ones(size_t(ml.rows(0)) * 4, 1.0);
  vol[1].resize(size_t(ml.rows(1)) * 4);
  ml.restrict_residual(0, ones.data(), vol[1].data());
  for (int L = 1; L + 1 < ml.levels(); ++L) {
    vol[L + 1].resize(size_t(ml.rows(L + 1)) * 4);
    ml.restrict_residual(L, vol[L].data(), vol[L + 1].data());
  }
  const double total = sum_all(comm, std::accumulate(vol[0].begin(), vol[0].end(), 0.0));
  for (int L = 0; L + 1 < ml.levels(); ++L) {
    const size_t nf = size_t(ml.rows(L)) * 4, nc = size_t(ml.rows(L + 1)) * 4;
    EXPECT_NEAR(sum_all(comm, std::accumulate(vol[L + 1].begin(), vol[L + 1].end(), 0.0)), total, 1e-12 * total);
    // The volume-weighted mean R u = V_c^-1 (restriction of V u) (at level 0 the restriction weights by
    // V itself, so R u = V_c^-1 restrict(u) there), and P v = the group's value.
    auto mean = [&](const std::vector<double>& u) {
      std::vector<double> Vu(nf), Ru(nc);
      for (size_t m = 0; m < nf; ++m) Vu[m] = L == 0 ? u[m] : vol[L][m] * u[m];
      ml.restrict_residual(L, Vu.data(), Ru.data());
      for (size_t m = 0; m < nc; ++m) Ru[m] /= vol[L + 1][m];
      return Ru;
    };
    std::vector<double> cf(nf), cc(nc, 0.0), Pc(nf, 0.0);
    for (size_t m = 0; m < nf; ++m) cf[m] = 1.0 + double(m % 4);
    for (size_t m = 0; m < nc; ++m) cc[m] = 1.0 + double(m % 4);
    const std::vector<double> Rc = mean(cf);
    ml.prolong_add(L, cc.data(), Pc.data());
    for (size_t m = 0; m < nc; ++m) ASSERT_NEAR(Rc[m], 1.0 + double(m % 4), 1e-13) << "level " << L;
    for (size_t m = 0; m < nf; ++m) ASSERT_EQ(Pc[m], 1.0 + double(m % 4)) << "level " << L;
    // <R u, v>_{V_c} = <u, P v>_V
    const std::vector<double> u = random_vector(nf, 11 + comm.rank()), v = random_vector(nc, 23 + comm.rank());
    const std::vector<double> Ru = mean(u);
    std::vector<double> Pv(nf, 0.0);
    ml.prolong_add(L, v.data(), Pv.data());
    double lhs = 0, rhs = 0;
    for (size_t m = 0; m < nc; ++m) lhs += vol[L + 1][m] * Ru[m] * v[m];
    for (size_t m = 0; m < nf; ++m) rhs += vol[L][m] * u[m] * Pv[m];
    lhs = sum_all(comm, lhs), rhs = sum_all(comm, rhs);
    EXPECT_NEAR(lhs, rhs, 1e-13 * total) << "level " << L;
    EXPECT_GT(std::abs(lhs), 1e-6 * total);  // not a trivial zero
  }
}

TEST(Multilevel, CoarseOperatorsAreGalerkinProductsOfTheFineOne) {
  const Comm comm;
  const SteadySystem s(comm, 100.0);
  const Agglomeration agg(s.layout, 4);
  Multilevel<4> ml(s.M, s.E.cell_global(), s.E.slot_global(), s.E.volume(), agg, comm, MultilevelParams{});
  ml.update(s.M);
  const MatrixOperator<4> fine(s.M, s.E.halo(), s.E.cell_slot(), s.E.make_field());
  for (int L = 0; L < ml.levels(); ++L) {
    // x on level L, prolonged to the cells: P^T V A P x (level 0: A x) against A_L x
    const size_t nL = size_t(ml.rows(L)) * 4;
    std::vector<double> x = random_vector(nL, 5 + 7 * L + 13 * comm.rank());
    std::vector<std::vector<double>> up(L + 1);
    up[L] = x;
    for (int k = L - 1; k >= 0; --k) {
      up[k].assign(size_t(ml.rows(k)) * 4, 0.0);
      ml.prolong_add(k, up[k + 1].data(), up[k].data());
    }
    Eigen::VectorXd xf = Eigen::Map<Eigen::VectorXd>(up[0].data(), up[0].size()), yf;
    fine(xf, yf);
    std::vector<double> down(yf.data(), yf.data() + yf.size());
    for (int k = 0; k < L; ++k) {
      std::vector<double> c(size_t(ml.rows(k + 1)) * 4);
      ml.restrict_residual(k, down.data(), c.data());
      down = std::move(c);
    }
    std::vector<double> xg(size_t(ml.rows(L) + ml.ghosts(L)) * 4, 0.0), y(nL);
    std::copy(x.begin(), x.end(), xg.begin());
    ml.multiply_level(L, xg.data(), y.data());
    double err = 0, ref = 0;
    for (size_t m = 0; m < nL; ++m) err = std::max(err, std::abs(y[m] - down[m])), ref = std::max(ref, std::abs(down[m]));
    err = comm.max(err), ref = comm.max(ref);
    EXPECT_LT(err, 1e-12 * ref) << "level " << L;
    EXPECT_GT(ref, 0.0);
  }
}

TEST(Multilevel, AVCyclePreconditionedSteadySolveNeedsFewerIterationsAndReachesTheSameSolution) {
  const Comm comm;
  for (double cfl : {100.0, 1e4}) {
    const SteadySystem s(comm, cfl);
    const Agglomeration agg(s.layout, 8);
    Multilevel<4> ml(s.M, s.E.cell_global(), s.E.slot_global(), s.E.volume(), agg, comm, MultilevelParams{});
    ml.update(s.M);
    const BILU0<4> ilu(s.M);
    const MatrixOperator<4> op(s.M, s.E.halo(), s.E.cell_slot(), s.E.make_field());
    const std::vector<double> bv = random_vector(size_t(s.M.rows) * 4, 3 + comm.rank());
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(bv.data(), bv.size());
    KrylovParams kp;
    kp.rtol = 1e-10;
    kp.max_iterations = 2000;
    Eigen::VectorXd x1 = Eigen::VectorXd::Zero(b.size()), x2 = x1;
    const KrylovResult one = krylov_solve(
        op, [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { z.resize(r.size()), ilu.apply(r.data(), z.data()); }, b,
        x1, kp, comm);
    const KrylovResult multi = krylov_solve(
        op, [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { z.resize(r.size()), ml.apply(r.data(), z.data()); }, b,
        x2, kp, comm);
    ASSERT_TRUE(one.converged) << one.reason;
    ASSERT_TRUE(multi.converged) << multi.reason;
    if (comm.root())
      std::printf("CFL %g, %d levels: TFQMR iterations to 1e-10: BILU(0) %d, V-cycle %d\n", cfl, ml.levels(),
                  one.iterations, multi.iterations);
    EXPECT_LT(multi.iterations, one.iterations) << "CFL " << cfl;
    const double diff = std::sqrt(comm.sum((x1 - x2).squaredNorm())), size = std::sqrt(comm.sum(x1.squaredNorm()));
    EXPECT_LT(diff, 1e-8 * size) << "CFL " << cfl;
  }
}

// The Hopf systems' 8x8 fluid blocks [[X, w I], [-w I, X]] (X = D - Abar of a transonic steady step): the
// cycle smoothed on every level by the complex form's BILU(0) is the same map as with BILU0<8>.
TEST(Multilevel, TheComplexFormSmootherGivesTheSameCycleAsTheRealForm) {
  const Comm comm;
  const SteadySystem s(comm, 100.0);
  BlockMatrix<8> C = s.M.same_pattern<8>();
  for (int r = 0; r < C.rows; ++r)
    for (int k = C.row_ptr[r]; k < C.row_ptr[r + 1]; ++k) {
      C.val[k].topLeftCorner<4, 4>() = C.val[k].bottomRightCorner<4, 4>() = s.M.val[k];
      if (k == C.diag[r]) C.val[k].topRightCorner<4, 4>().diagonal().setConstant(0.7), C.val[k].bottomLeftCorner<4, 4>().diagonal().setConstant(-0.7);
    }
  ASSERT_TRUE(ComplexFormBILU0::has_complex_form(C));
  const Agglomeration agg(s.layout, 8);
  MultilevelParams real_form;
  real_form.complex_form = false;
  Multilevel<8> mc(C, s.E.cell_global(), s.E.slot_global(), s.E.volume(), agg, comm, MultilevelParams{});
  Multilevel<8> mr(C, s.E.cell_global(), s.E.slot_global(), s.E.volume(), agg, comm, real_form);
  mc.update(C), mr.update(C);
  ASSERT_GT(mc.levels(), 2);
  for (int L = 0; L < mc.levels(); ++L) EXPECT_TRUE(mc.complex_form(L) && !mr.complex_form(L)) << "level " << L;
  const std::vector<double> r = random_vector(size_t(C.rows) * 8, 5 + comm.rank());
  std::vector<double> zc(r.size()), zr(r.size());
  mc.apply(r.data(), zc.data()), mr.apply(r.data(), zr.data());
  double diff = 0, size = 0;
  for (size_t m = 0; m < r.size(); ++m) diff = std::max(diff, std::abs(zc[m] - zr[m])), size = std::max(size, std::abs(zr[m]));
  diff = comm.max(diff), size = comm.max(size);
  if (comm.root()) std::printf("complex-form cycle against the real form's: %.3e of %.3e (max norm)\n", diff, size);
  EXPECT_LT(diff, 1e-12 * size);
  // both are complex-linear, M^-1 (i r) = i M^-1 r, (u, v) -> (-v, u) per cell (BorderedSystem's
  // Schur complement takes half its columns so)
  auto times_i = [](const std::vector<double>& x) {
    std::vector<double> y(x.size());
    for (size_t c = 0; c < x.size() / 8; ++c)
      for (int v = 0; v < 4; ++v) y[8 * c + v] = -x[8 * c + 4 + v], y[8 * c + 4 + v] = x[8 * c + v];
    return y;
  };
  const std::vector<double> ir = times_i(r);
  for (const Multilevel<8>* m : {&mc, &mr}) {
    std::vector<double> z(r.size()), zi(r.size());
    m->apply(r.data(), z.data()), m->apply(ir.data(), zi.data());
    const std::vector<double> iz = times_i(z);
    double d = 0, n = 0;
    for (size_t k = 0; k < z.size(); ++k) d = std::max(d, std::abs(zi[k] - iz[k])), n = std::max(n, std::abs(iz[k]));
    d = comm.max(d), n = comm.max(n);
    if (comm.root()) std::printf("%s form: |M^-1 (i r) - i M^-1 r| %.3e of %.3e\n", m == &mc ? "complex" : "real", d, n);
    EXPECT_LT(d, 1e-12 * n);
  }
}

// The Hopf systems' cycle kept on the 4x4 blocks (update_shifted, apply_pair): the same map as the 8x8
// cycle of the real form [[A - s I, w I], [-w I, A - s I]], level by level (v_L's weights in the Galerkin
// sums of the diagonal), with a shift and without.
TEST(Multilevel, TheShiftedCycleOnTheFourByFourBlocksIsTheEightByEightOne) {
  const Comm comm;
  const SteadySystem s(comm, 100.0);
  const Agglomeration agg(s.layout, 8);
  for (const std::complex<double> d : {std::complex<double>(0.0, 0.7), std::complex<double>(0.3, 0.7)}) {
    BlockMatrix<8> C = s.M.same_pattern<8>();
    for (int r = 0; r < C.rows; ++r)
      for (int k = C.row_ptr[r]; k < C.row_ptr[r + 1]; ++k) {
        C.val[k].setZero();
        C.val[k].topLeftCorner<4, 4>() = C.val[k].bottomRightCorner<4, 4>() = s.M.val[k];
        if (k == C.diag[r]) {
          C.val[k].topRightCorner<4, 4>().diagonal().setConstant(d.imag());
          C.val[k].bottomLeftCorner<4, 4>().diagonal().setConstant(-d.imag());
          C.val[k].diagonal().array() -= d.real();
        }
      }
    Multilevel<8> m8(C, s.E.cell_global(), s.E.slot_global(), s.E.volume(), agg, comm, MultilevelParams{});
    Multilevel<4> m4(s.M, s.E.cell_global(), s.E.slot_global(), s.E.volume(), agg, comm, MultilevelParams{});
    m8.update(C), m4.update_shifted(s.M, d);
    ASSERT_GT(m4.levels(), 2);
    const std::vector<double> r = random_vector(size_t(C.rows) * 8, 11 + comm.rank());
    std::vector<double> z8(r.size()), z4(r.size());
    m8.apply(r.data(), z8.data()), m4.apply_pair(r.data(), z4.data());
    double diff = 0, size = 0;
    for (size_t m = 0; m < r.size(); ++m) diff = std::max(diff, std::abs(z8[m] - z4[m])), size = std::max(size, std::abs(z8[m]));
    diff = comm.max(diff), size = comm.max(size);
    if (comm.root()) std::printf("d = %g%+gi: the 4x4 shifted cycle against the 8x8 one: %.3e of %.3e (max norm)\n", d.real(), d.imag(), diff, size);
    EXPECT_LT(diff, 1e-12 * size);
    EXPECT_THROW(m4.apply(r.data(), z4.data()), InternalError);  // its values are the shifted ones
  }
}

TEST(Multilevel, TheSteadySolverWithItConvergesToTheSameFlowInFewerKrylovIterations) {
  const Comm comm;
  const Layout layout(grid(4), comm.size());
  FlowConfig c;
  c.inf = freestream(0.8, 1.25 * M_PI / 180.0, 1.4);
  Euler E(layout, comm, c);
  SteadyParams p;
  p.residual_drop = 11.0;
  Field w1 = E.make_field(), w2 = E.make_field();
  E.fill(w1, E.config().inf), E.fill(w2, E.config().inf);
  const SteadyResult one = solve_steady(E, w1, p);
  p.preconditioner = Preconditioner::multilevel;
  const SteadyResult multi = solve_steady(E, w2, p);
  ASSERT_TRUE(one.converged) << one.reason;
  ASSERT_TRUE(multi.converged) << multi.reason;
  if (comm.root())
    std::printf("steady M 0.8, 1.25 deg: %d steps, %lld Krylov iterations with BILU(0); %d steps, %lld with the V-cycle\n",
                one.steps, one.linear_iterations, multi.steps, multi.linear_iterations);
  EXPECT_LT(2 * multi.linear_iterations, one.linear_iterations);
  double diff = 0, size = 0;
  std::vector<double> a(size_t(E.local_cells()) * 4), b(a.size());
  E.gather(w1, a.data()), E.gather(w2, b.data());
  for (size_t m = 0; m < a.size(); ++m) diff = std::max(diff, std::abs(a[m] - b[m])), size = std::max(size, std::abs(a[m]));
  EXPECT_LT(comm.max(diff), 1e-9 * comm.max(size));
}

// The Hopf point (light case, coarse, M 0.8: shocks) with the multilevel cycle preconditioning the
// bordered solves' fluid part (hopf.preconditioner) and the steady ones (solver.preconditioner): the same
// Ubar and omega as with BILU(0) (1e-10), in fewer Krylov iterations (265 against 401 on 1 rank; the
// coarse grid is small enough for BILU(0): the gain grows with the grid, docs/numerics.md).
TEST(Multilevel, TheHopfPointWithItIsTheSameInFewerKrylovIterations) {
  const Comm comm;
  ModelParams p;
  p.flow.mach = 0.8;
  p.hopf.ubar_start = 1.2, p.hopf.omega_start = 0.7;
  const auto layout = make_layout(grid(4), comm);
  CoupledModel a = build_model(p, layout, comm);
  const HopfPoint pa = solve_point(a, false);
  p.hopf.preconditioner = p.solver.preconditioner = Preconditioner::multilevel;
  CoupledModel b = build_model(p, layout, comm);
  const HopfPoint pb = solve_point(b, false);
  ASSERT_TRUE(pa.converged()) << pa.newton.reason;
  ASSERT_TRUE(pb.converged()) << pb.newton.reason;
  if (comm.root())
    std::printf("Hopf M 0.8: Ubar %.12f / %.12f, omega %.12f / %.12f; Newton Krylov iterations BILU(0) %lld, V-cycle %lld\n",
                pa.state.mu, pb.state.mu, pa.state.omega, pb.state.omega, pa.newton.linear_iterations,
                pb.newton.linear_iterations);
  EXPECT_NEAR(pb.state.mu, pa.state.mu, 1e-10 * pa.state.mu);
  EXPECT_NEAR(pb.state.omega, pa.state.omega, 1e-10 * pa.state.omega);
  EXPECT_LT(pb.newton.linear_iterations, pa.newton.linear_iterations);
  // the bordered systems of the start and of every Newton step (one alive at a time) share one kept cycle
  ASSERT_NE(b.problem->cells().pool, nullptr);
  EXPECT_EQ(b.problem->cells().pool->kept(), 1u);
  EXPECT_GE(pb.newton.iterations, 3);
}

namespace {

// The largest relative difference, row by row (Frobenius norms), between the level-1 Galerkin operator
// P^T V Abar P of the grid of stride `stride` and V_c Abar_c of the grid of stride 2 stride (every second
// point: each of its cells is a 2 x 2 group of the finer grid's cells where the sub-blocks start at even
// indices), the latter at the restricted state (the volume-weighted mean of the 4 cells). Rows whose
// group, or a neighbour's, is not a cell of the coarser grid are left out (`compared` counts the rest).
// weighted = false: P^T Abar P, the product without the volumes (the control). On one rank.
struct Mismatch {
  double largest = 0, median = 0;
  int compared = 0, rows = 0;
  CellRef where{-1, -1, -1};  // the coarser grid's cell of the largest
};
Mismatch galerkin_against_coarse_grid(int stride, bool steady_flow, bool weighted = true) {
  const Comm self(MPI_COMM_SELF);
  FlowConfig cfg;
  cfg.inf = freestream(0.5, 1.25 * M_PI / 180.0, 1.4);
  const Layout Lf(grid(stride), 1), Lc(grid(2 * stride), 1);
  Euler Ef(Lf, self, cfg), Ec(Lc, self, cfg);
  Field wf = Ef.make_field(), wc = Ec.make_field();
  Ef.fill(wf, cfg.inf);
  if (steady_flow) {
    SteadyParams p;
    p.residual_drop = 8.0;
    EXPECT_TRUE(solve_steady(Ef, wf, p).converged);
  }
  Ef.fill_halo(wf);
  BlockMatrix<4> Af = Ef.pattern_modified(), Ac = Ec.pattern_modified();
  Ef.jacobian_modified(wf, Af);
  const Agglomeration agg(Lf, 2);
  const std::vector<double> ones(Ef.local_cells(), 1.0);
  Multilevel<4> ml(Af, Ef.cell_global(), Ef.slot_global(), weighted ? Ef.volume() : ones, agg, self,
                   MultilevelParams{2, 1, 1, 1, 1});
  ml.update(Af);
  const BlockMatrix<4>& G = ml.matrix(1);
  // the coarser grid's cell of each group (-1: the group is not one), and the restricted state
  std::vector<int> local_f(Lf.cells()), local_c(Lc.cells());
  for (int r = 0; r < Ef.local_cells(); ++r) local_f[Ef.cell_global()[r]] = r;
  for (int r = 0; r < Ec.local_cells(); ++r) local_c[Ec.cell_global()[r]] = r;
  std::vector<int> cell_of(ml.rows(1), -1);
  for (int g = 0; g < ml.rows(1); ++g) {
    const std::vector<int> cells = agg.cells_of(1, 0, g);
    const CellRef c0 = Lf.from_global(cells[0]);
    const CellRef cc{c0.block, c0.i / 2, c0.j / 2};
    bool same = cells.size() == 4;
    for (int id : cells) {
      const CellRef c = Lf.from_global(id);
      same = same && c.block == cc.block && c.i / 2 == cc.i && c.j / 2 == cc.j;
    }
    if (same) cell_of[g] = local_c[Lc.global_id(cc)];
  }
  for (int rc = 0; rc < Ec.local_cells(); ++rc) {  // restricted state: from the 4 cells, whatever the groups
    const CellRef cc = Lc.from_global(Ec.cell_global()[rc]);
    Eigen::Vector4d sum = Eigen::Vector4d::Zero();
    double vol = 0;
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di) {
        const int r = local_f[Lf.global_id({cc.block, 2 * cc.i + di, 2 * cc.j + dj})];
        sum += Ef.volume()[r] * Eigen::Map<const Eigen::Vector4d>(wf.data() + Ef.cell_slot()[r] * 4);
        vol += Ef.volume()[r];
      }
    Eigen::Map<Eigen::Vector4d>(wc.data() + Ec.cell_slot()[rc] * 4) = sum / vol;
  }
  Ec.fill_halo(wc);
  Ec.jacobian_modified(wc, Ac);
  Mismatch m;
  m.rows = ml.rows(1);
  std::vector<double> rel;
  for (int g = 0; g < ml.rows(1); ++g) {
    const int rc = cell_of[g];
    if (rc < 0) continue;
    bool all = G.row_ptr[g + 1] - G.row_ptr[g] == Ac.row_ptr[rc + 1] - Ac.row_ptr[rc];
    double diff = 0, ref = 0;
    for (int k = G.row_ptr[g]; all && k < G.row_ptr[g + 1]; ++k) {
      const int h = cell_of[G.col_slot[k]];
      if (h < 0) {
        all = false;
        break;
      }
      const int kc = Ac.find(rc, size_t(Ec.cell_slot()[h]));
      if (kc < 0) {
        all = false;
        break;
      }
      const Eigen::Matrix4d own = Ec.volume()[rc] * Ac.val[kc];
      diff += (G.val[k] - own).squaredNorm(), ref += own.squaredNorm();
    }
    if (!all) continue;
    rel.push_back(std::sqrt(diff / ref));
    if (rel.back() > m.largest) m.largest = rel.back(), m.where = Lc.from_global(Ec.cell_global()[rc]);
  }
  m.compared = int(rel.size());
  if (!rel.empty()) {
    std::sort(rel.begin(), rel.end());
    m.median = rel[rel.size() / 2];
  }
  return m;
}

}  // namespace

// Galerkin coarse operators (the choice, docs/numerics.md) are the coarse grid's own Jacobian, up to the
// discretisation: on the cells of the grid of every second point (2 x 2 groups of the finer grid's), P^T V
// Abar P of the finer grid against the coarser grid's own Abar (times its volumes) at the restricted
// state, row by row. At the free stream the coarse faces' normals are the sums of the fine faces' (exactly),
// so only the bending of the grid lines between two fine faces separates them; in a converged subsonic flow
// (M 0.5, 1.25 deg) also the states (group means against each cell's own). Both fall with the grid; without
// the volume weights (P^T Abar P) the rows differ by the volumes' whole range (the control).
TEST(Multilevel, TheGalerkinCoarseOperatorIsTheCoarseGridsOwnJacobian) {
  if (!Comm().root()) return;  // serial solves (MPI_COMM_SELF) on rank 0
  for (bool flow : {false, true}) {
    const Mismatch c = galerkin_against_coarse_grid(4, flow), f = galerkin_against_coarse_grid(2, flow);
    std::printf("%s: coarse -> very coarse %d of %d rows, largest %.2e (block %d cell %d,%d), median %.2e; medium -> coarse "
                "%d of %d, %.2e (block %d cell %d,%d), %.2e\n",
                flow ? "M 0.5 flow" : "free stream", c.compared, c.rows, c.largest, c.where.block, c.where.i, c.where.j,
                c.median, f.compared, f.rows, f.largest, f.where.block, f.where.i, f.where.j, f.median);
    // measured: free stream 1.9e-4 / 4.3e-5 median, 9.3e-2 / 9.8e-3 largest; flow 4.4e-4 / 8.8e-5, 9.2e-2 /
    // 2.3e-2 (the largest in a far-field boundary cell ahead of the leading edge on the very coarse grid, in
    // wall cells on coarse, at the leading edge in the flow); every row compared on both grids
    EXPECT_EQ(c.compared, c.rows);
    EXPECT_EQ(f.compared, f.rows);
    EXPECT_LT(c.median, 1e-3);
    EXPECT_LT(c.largest, 0.15);
    EXPECT_LT(f.median, c.median / 3);  // second order in the spacing: 4.3x, 5.0x
    EXPECT_LT(f.largest, c.largest / 3);
  }
  const Mismatch u = galerkin_against_coarse_grid(4, false, false);
  std::printf("without the volume weights: largest %.2e, median %.2e\n", u.largest, u.median);
  EXPECT_GT(u.median, 0.5);
}

// The overlap (MultilevelParams::overlap = k): on every level each rank's smoother factors its rows and k
// layers of ghost rows, each ghost's its owner's blocks in the columns this rank has. One layer, checked row by
// row with a vector that is nonzero only on one rank q's groups: there the owner's product A_L x at q's ghosts
// (all of its columns are q's own) is what q's X gives on its ghost rows. Two layers, with a vector nonzero
// everywhere: the first layer's rows have every column of the owner's (their neighbours are in the second), so
// X x there is A_L x (the second layer's rows, whose outer columns are dropped, are not checked).
TEST(Multilevel, TheOverlapsGhostRowsAreTheirOwnersRows) {
  const Comm comm;
  const SteadySystem s(comm, 1e4);
  const Agglomeration agg(s.layout, 4);
  for (int depth : {1, 2}) {
    MultilevelParams p;
    p.overlap = depth;
    Multilevel<4> ml(s.M, s.E.cell_global(), s.E.slot_global(), s.E.volume(), agg, comm, p);
    ml.update(s.M);
    for (int L = 0; L < ml.levels(); ++L) {
      const int n = ml.rows(L), g1 = ml.ghosts(L), g = ml.smoothed_ghosts(L);
      const BlockMatrix<4>& X = ml.smoothed_matrix(L);
      EXPECT_EQ(X.rows, n + g) << "level " << L;
      if (comm.size() > 1 && depth == 2) {
        EXPECT_GT(comm.sum(double(g - g1)), 0.0) << "level " << L << ": no second layer";
      }
      double worst = 0.0, scale = 0.0;
      for (int q = 0; q < (depth == 1 ? comm.size() : 1); ++q) {
        std::vector<double> x(size_t(n + g) * 4, 0.0), y(size_t(n + g) * 4, 0.0);
        if (depth == 2 || comm.rank() == q)
          for (int i = 0; i < n * 4; ++i) x[i] = 1.0 + std::sin(0.37 * i + comm.rank());
        ml.exchange_smoothed(L, x.data(), 4);      // x at every ghost of X
        ml.multiply_level(L, x.data(), y.data());  // A_L x on this rank's groups
        ml.exchange_smoothed(L, y.data(), 4);      // and at X's ghosts, from their owners
        if (depth == 1 && comm.rank() != q) continue;
        if (depth == 1) std::fill(x.begin() + size_t(n) * 4, x.end(), 0.0);
        std::vector<double> z(size_t(X.rows) * 4);
        multiply(X, x.data(), z.data());
        const size_t rows = depth == 1 ? size_t(n + g) : size_t(n + g1);  // with two layers: the first's rows
        for (size_t m = 0; m < rows * 4; ++m) worst = std::max(worst, std::abs(z[m] - y[m])), scale = std::max(scale, std::abs(y[m]));
      }
      worst = comm.max(worst), scale = comm.max(scale);
      EXPECT_LE(worst, 1e-13 * scale) << "level " << L << ", " << depth << " layers";
      if (comm.size() > 1) {
        EXPECT_GT(comm.sum(double(g1)), 0.0) << "level " << L;
      }
    }
  }
}

// The overlapped smoother as the preconditioner on its own (one level, one sweep: BILU(0) of each rank's rows
// and its ghosts', restricted to its own) needs no more iterations on several ranks than BILU(0) of each rank's
// rows alone, with one layer and with two, and so does the cycle; all reach the same solution. (On one rank
// there are no ghosts and no overlap is built.)
TEST(Multilevel, TheOverlappedSmootherIsNoWeakerThanBILU0OnSeveralRanks) {
  const Comm comm;
  for (double cfl : {100.0, 1e4}) {
    const SteadySystem s(comm, cfl);
    const Agglomeration agg(s.layout, 8);
    const MatrixOperator<4> op(s.M, s.E.halo(), s.E.cell_slot(), s.E.make_field());
    const std::vector<double> bv = random_vector(size_t(s.M.rows) * 4, 3 + comm.rank());
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(bv.data(), bv.size());
    KrylovParams kp;
    kp.method = KrylovMethod::gmres;
    kp.restart = 2000;
    kp.rtol = 1e-10;
    kp.max_iterations = 2000;
    auto solve = [&](const MultilevelParams& p, Eigen::VectorXd& x) {
      Multilevel<4> ml(s.M, s.E.cell_global(), s.E.slot_global(), s.E.volume(), agg, comm, p);
      ml.update(s.M);
      x = Eigen::VectorXd::Zero(b.size());
      const KrylovResult r = krylov_solve(
          op, [&](const Eigen::VectorXd& v, Eigen::VectorXd& z) { z.resize(v.size()), ml.apply(v.data(), z.data()); }, b, x, kp,
          comm);
      EXPECT_TRUE(r.converged) << r.reason;
      return r.iterations;
    };
    MultilevelParams one{1, 1, 1, 1, 1};
    MultilevelParams one_ov = one, one_ov2 = one;
    one_ov.overlap = 1, one_ov2.overlap = 2;
    MultilevelParams cyc, cyc_ov, cyc_ov2;
    cyc_ov.overlap = 1, cyc_ov2.overlap = 2;
    Eigen::VectorXd x0, x1, x2, x3, x4, x5;
    const int i0 = solve(one, x0), i1 = solve(one_ov, x1), i4 = solve(one_ov2, x4), i2 = solve(cyc, x2), i3 = solve(cyc_ov, x3),
              i5 = solve(cyc_ov2, x5);
    if (comm.root())
      std::printf("CFL %g, %d ranks: GMRES iterations to 1e-10: BILU(0) %d, overlapped by 1 / 2 layers %d / %d; cycle %d, "
                  "overlapped %d / %d\n", cfl, comm.size(), i0, i1, i4, i2, i3, i5);
    if (comm.size() > 1) {
      EXPECT_LE(i1, i0) << "CFL " << cfl;
      EXPECT_LE(i4, i1) << "CFL " << cfl;
      EXPECT_LE(i3, i2) << "CFL " << cfl;
      EXPECT_LE(i5, i2) << "CFL " << cfl;
    }
    const double size = std::sqrt(comm.sum(x0.squaredNorm()));
    for (const Eigen::VectorXd* x : {&x1, &x2, &x3, &x4, &x5}) EXPECT_LT(std::sqrt(comm.sum((*x - x0).squaredNorm())), 1e-8 * size);
  }
}
