// The flow discretisation: Osher flux consistency and conservation, free-stream preservation on the
// curved C-mesh (at rest and moving rigidly), Jacobians and Jacobian-vector products against central
// finite differences of the residual, and independence of the residual from the rank count.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "blocks/cmesh.hpp"
#include "src/linalg/operator.hpp"
#include "src/physics/boundary.hpp"
#include "src/physics/dual.hpp"
#include "src/discretisation/euler.hpp"
#include "src/physics/osher.hpp"
#include "src/physics/quad.hpp"

using namespace hopf;

namespace {

const double g = 1.4;

std::vector<Block> grid(int stride) { return coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), stride); }

FlowConfig config(double mach, double alpha_deg = 0.0) {
  FlowConfig c;
  c.inf = freestream(mach, alpha_deg * M_PI / 180.0, g);
  return c;
}

// A smooth, non-uniform flow: free stream plus perturbations depending on the cell centroid.
void perturbed_flow(const Euler& E, const Layout& L, Field& w, double amp) {
  const Prim<double> inf = E.config().inf;
  int c = 0;
  for (int k = 0; k < w.local_count(); ++k) {
    const SubBlock& sb = L.subs()[w.local_subs()[k]];
    for (int lj = 0; lj < sb.ncj(); ++lj)
      for (int li = 0; li < sb.nci(); ++li, ++c) {
        const Vec2 x = L.blocks()[sb.block].cell_centroid(sb.i0 + li, sb.j0 + lj);
        const double s = std::sin(1.3 * x[0] + 0.7) * std::cos(0.9 * x[1]), t = std::cos(2.1 * x[0] - 1.1 * x[1]);
        const Prim<double> q{inf[0] * (1 + amp * s), inf[1] * (1 + amp * t), inf[2] + amp * s * t,
                             inf[3] * (1 + amp * (s + 0.5 * t))};
        const Cons<double> u = to_cons(q, g);
        for (int v = 0; v < 4; ++v) w.data()[E.cell_slot()[c] * 4 + v] = u[v];
      }
  }
}

}  // namespace

TEST(Osher, ConsistentWithThePhysicalFlux) {
  const std::vector<Prim<double>> states = {
      {1.0, 0.3, 0.1, 1.0 / g}, {0.8, -0.5, 0.2, 0.7}, {1.2, 2.0, -0.3, 0.5},  // subsonic, subsonic, supersonic
      {0.5, -1.8, 0.4, 0.3},    {1.0, 0.0, 0.0, 1.0}, {2.0, 0.9, 0.9, 0.4}};   // supersonic, at rest, sonic region
  for (const auto& q : states)
    for (double ang : {0.0, 0.7, 2.5, -1.9})
      for (double wn : {0.0, 0.35, -0.8}) {
        const double nx = std::cos(ang), ny = std::sin(ang);
        const Cons<double> F = osher_flux(q, q, nx, ny, wn, g), P = physical_flux(q, nx, ny, wn, g);
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(F[k], P[k], 1e-12 * (1 + std::abs(P[k])));
      }
}

TEST(Osher, ConservativeAntisymmetryAndUpwinding) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1.5, 1.5), Pd(0.3, 2.0);
  for (int n = 0; n < 200; ++n) {
    const Prim<double> L{Pd(rng), U(rng), U(rng), Pd(rng)}, R{Pd(rng), U(rng), U(rng), Pd(rng)};
    const double ang = U(rng) * 2, nx = std::cos(ang), ny = std::sin(ang), wn = 0.3 * U(rng);
    const Cons<double> F = osher_flux(L, R, nx, ny, wn, g), G = osher_flux(R, L, -nx, -ny, -wn, g);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(F[k], -G[k], 1e-12 * (1 + std::abs(F[k])));
  }
  // supersonic from left to right: the flux is the left state's
  const Prim<double> L{1.0, 2.0, 0.1, 0.5}, R{0.7, 1.9, -0.2, 0.45};
  const Cons<double> F = osher_flux(L, R, 1.0, 0.0, 0.0, g), P = physical_flux(L, 1.0, 0.0, 0.0, g);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(F[k], P[k], 1e-13);
}

namespace {

// 200 random face states and orientations through Osher's flux with the given bands: consistent (L = L gives
// the physical flux to 1e-12) and antisymmetric in the face's orientation to antisym_tol; returns how many
// pairs give the switched flux to same_tol (the band not reached).
int banded_flux_pairs(unsigned seed, double contact_band, double sonic_band, double antisym_tol, double same_tol) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.5, 1.5), Pd(0.3, 2.0);
  int outside = 0;
  for (int n = 0; n < 200; ++n) {
    const Prim<double> L{Pd(rng), U(rng), U(rng), Pd(rng)}, R{Pd(rng), U(rng), U(rng), Pd(rng)};
    const double ang = U(rng) * 2, nx = std::cos(ang), ny = std::sin(ang), wn = 0.3 * U(rng);
    const Cons<double> F = osher_flux(L, R, nx, ny, wn, g, contact_band, sonic_band);
    const Cons<double> G = osher_flux(R, L, -nx, -ny, -wn, g, contact_band, sonic_band);
    const Cons<double> S = osher_flux(L, R, nx, ny, wn, g), Q = osher_flux(L, L, nx, ny, wn, g, contact_band, sonic_band);
    const Cons<double> P = physical_flux(L, nx, ny, wn, g);
    bool same = true;
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(F[k], -G[k], antisym_tol * (1 + std::abs(F[k])));
      EXPECT_NEAR(Q[k], P[k], 1e-12 * (1 + std::abs(P[k])));
      same = same && std::abs(F[k] - S[k]) <= same_tol * (1 + std::abs(S[k]));
    }
    outside += same;
  }
  return outside;
}

}  // namespace

TEST(Osher, ContactBandBlendsOnlyNearZeroContactSpeed) {
  // solver.contact_band: consistent and conservative for any band; equal to the switched flux where
  // |q*| is above the band; C2 through q* = 0 (the second difference of the flux in the normal velocity
  // is smooth there, while the switched flux's jumps)
  const int outside = banded_flux_pairs(5, 0.05, 0.0, 1e-12, 1e-13);
  EXPECT_GT(outside, 150);  // most random pairs have |q*| above 5% of the sound speed
  // along a perturbation v that gives the face a normal velocity and a density and shear jump at once
  // (a contact at rest, as at the symmetric wake cut): the switched mass flux has a v |v| term
  auto flux_at = [&](double v, double band) {
    return osher_flux(Prim<double>{1.0 + v, 0.5 + v, v, 1.0}, Prim<double>{1.0 - v, 0.5 - v, v, 1.0}, 0.0, 1.0, 0.0, g, band)[0];
  };
  const double h = 1e-4;
  auto d3 = [&](double band) {
    return (flux_at(2 * h, band) - 2 * flux_at(h, band) + 2 * flux_at(-h, band) - flux_at(-2 * h, band)) / (2 * h * h * h);
  };
  auto d3_big = [&](double band) {
    const double H = 1e-3;
    return (flux_at(2 * H, band) - 2 * flux_at(H, band) + 2 * flux_at(-H, band) - flux_at(-2 * H, band)) / (2 * H * H * H);
  };
  EXPECT_NEAR(d3(0.05), d3_big(0.05), 1e-3 * (1 + std::abs(d3_big(0.05))));  // smooth: the same at both steps
  EXPECT_GT(std::abs(d3(0.0)), 5 * std::abs(d3_big(0.0)));                    // switched: grows like 1 / h
}

TEST(Osher, SonicBandSmoothsOnlyNearSonicPoints) {
  // solver.sonic_band: consistent, and antisymmetric in the face's orientation to its quadrature's error;
  // Osher's flux where no acoustic path's end has |lambda| within the band; C3 through a sonic point, where
  // the switched flux is only C1
  const int outside = banded_flux_pairs(7, 0.0, 0.05, 1e-10, 1e-12);  // antisymmetric to the band's quadrature error
  EXPECT_GT(outside, 120);  // most random pairs have no path end within 5% of the sound speed of sonic
  EXPECT_LT(outside, 200);  // and some do: the band is exercised
  // L sonic (q - a = v, aL = 1) against a subsonic R: path 1's start passes through its sonic point. The mass
  // flux: its second derivative jumps there (the momentum flux's does not: rho q is stationary at a sonic point)
  auto flux_at = [&](double v, double band) {
    return osher_flux(Prim<double>{1.0, 1.0 + v, 0.1, 1.0 / g}, Prim<double>{1.3, 0.7, 0.1, 1.5 / g}, 1.0, 0.0, 0.0, g,
                      0.0, band)[0];
  };
  auto d3 = [&](double band, double h) {
    return (flux_at(2 * h, band) - 2 * flux_at(h, band) + 2 * flux_at(-h, band) - flux_at(-2 * h, band)) / (2 * h * h * h);
  };
  EXPECT_NEAR(d3(0.05, 1e-4), d3(0.05, 1e-3), 1e-2 * (1 + std::abs(d3(0.05, 1e-3))));  // smooth: the same at both steps
  EXPECT_GT(std::abs(d3(0.0, 1e-4)), 5 * std::abs(d3(0.0, 1e-3)));                    // switched: grows like 1 / h
  // the same through path 3's end (R sonic, q + a = v, aR = 1)
  auto flux3 = [&](double v, double band) {
    return osher_flux(Prim<double>{1.3, -0.7, 0.1, 1.5 / g}, Prim<double>{1.0, -1.0 + v, 0.1, 1.0 / g}, 1.0, 0.0, 0.0, g,
                      0.0, band)[0];
  };
  auto e3 = [&](double band, double h) {
    return (flux3(2 * h, band) - 2 * flux3(h, band) + 2 * flux3(-h, band) - flux3(-2 * h, band)) / (2 * h * h * h);
  };
  EXPECT_NEAR(e3(0.05, 1e-4), e3(0.05, 1e-3), 1e-2 * (1 + std::abs(e3(0.05, 1e-3))));
  EXPECT_GT(std::abs(e3(0.0, 1e-4)), 5 * std::abs(e3(0.0, 1e-3)));
}

TEST(Osher, DualDerivativesMatchFiniteDifferences) {
  const Prim<double> L{1.0, 0.6, 0.1, 0.9}, R{0.9, 0.4, -0.1, 0.8};
  const double nx = 0.6, ny = 0.8, wn = 0.05, h = 1e-6;
  Cons<Dual<8>> uL, uR;
  const Cons<double> UL = to_cons(L, g), UR = to_cons(R, g);
  for (int v = 0; v < 4; ++v) uL[v] = Dual<8>::seed(UL[v], v), uR[v] = Dual<8>::seed(UR[v], 4 + v);
  const Cons<Dual<8>> F = osher_flux(to_prim(uL, g), to_prim(uR, g), nx, ny, wn, g);
  for (int d = 0; d < 8; ++d) {
    Cons<double> a = UL, b = UR, c = UL, e = UR;
    (d < 4 ? a[d] : b[d - 4]) += h;
    (d < 4 ? c[d] : e[d - 4]) -= h;
    const Cons<double> Fp = osher_flux(to_prim(a, g), to_prim(b, g), nx, ny, wn, g);
    const Cons<double> Fm = osher_flux(to_prim(c, g), to_prim(e, g), nx, ny, wn, g);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(F[k].d[d], (Fp[k] - Fm[k]) / (2 * h), 1e-7) << k << " " << d;
  }
}

// The far-field state is continuous as the normal speed at the boundary passes zero (a face along the
// flow): the interior's entropy and tangential velocity blend into the free stream's over a small band
// instead of switching (a switch stalled the steady residual at M = 0.95, test_steady). Outside the
// band it is the plain characteristic condition: entropy and tangential velocity from upstream.
TEST(Farfield, ContinuousWhereTheNormalSpeedChangesSign) {
  const Prim<double> inf = freestream(0.95, 0.0, g);
  const double nx = 0.0, ny = 1.0;  // a straight far-field side, free stream along it
  auto state = [&](double vn) {  // interior: the free stream's sound speed (so the boundary's normal
    // speed is vn / 2), other entropy and tangential speed
    return farfield_state(Prim<double>{1.1 * inf[0], 0.9 * inf[1], vn, 1.1 * inf[3]}, inf, nx, ny, 0.0, g);
  };
  double jump = 0.0;
  for (int v = 0; v < 4; ++v) jump = std::max(jump, std::abs(state(1e-9)[v] - state(-1e-9)[v]));
  EXPECT_LT(jump, 1e-7);
  const double a = std::sqrt(g * inf[3] / inf[0]);
  const Prim<double> out = state(0.5 * a), in = state(-0.5 * a);  // well outside the band
  EXPECT_NEAR(out[1], 0.9 * inf[1], 1e-12);   // outflow: tangential speed from inside
  EXPECT_NEAR(in[1], inf[1], 1e-12);          // inflow: from the free stream
  EXPECT_NEAR(out[3] / std::pow(out[0], g), 1.1 * inf[3] / std::pow(1.1 * inf[0], g), 1e-9);
  EXPECT_NEAR(in[3] / std::pow(in[0], g), inf[3] / std::pow(inf[0], g), 1e-9);
}

TEST(Euler, FreeStreamPreservedAtRestAndUnderRigidMotion) {
  const Comm comm;
  const Layout L(grid(4), comm.size());
  FlowConfig cfg = config(0.8, 1.25);
  cfg.shock.k2 = 1.0;  // the shock dissipation vanishes on a uniform flow too
  Euler E(L, comm, cfg);
  Field w = E.make_field(), R = E.make_field();
  E.fill(w, E.config().inf);
  for (int moving = 0; moving < 2; ++moving) {
    if (moving) {  // rigid rotation about (0.4, 0) with rate 0.3 plus plunge rate 0.2: eq. (10)
      GridState gs = GridState::at_rest(L.blocks());
      for (size_t b = 0; b < gs.points.size(); ++b)
        for (size_t p = 0; p < gs.points[b].x.size(); ++p) {
          gs.xdot[b][p] = 0.3 * gs.points[b].y[p];
          gs.ydot[b][p] = -0.3 * (gs.points[b].x[p] - 0.4) + 0.2;
        }
      E.set_grid(gs);
    }
    E.fill_halo(w);
    E.residual(w, R);
    // cells whose stencils do not reach the wall: the free stream is not a wall solution
    double worst = 0;
    int c = 0;
    for (int k = 0; k < R.local_count(); ++k) {
      const SubBlock& sb = L.subs()[R.local_subs()[k]];
      for (int lj = 0; lj < sb.ncj(); ++lj)
        for (int li = 0; li < sb.nci(); ++li, ++c) {
          if (sb.block == 1 && sb.j0 + lj < 2) continue;
          for (int v = 0; v < 4; ++v) worst = std::max(worst, std::abs(R.data()[E.cell_slot()[c] * 4 + v]));
        }
    }
    worst = comm.max(worst);
    EXPECT_LT(worst, 1e-11) << (moving ? "moving grid" : "grid at rest");
  }
}

namespace {

// |A v - (R(w + h v) - R(w - h v)) / 2h| / |A v| for the matrix A
double fd_error(Euler& E, Field& w, const BlockMatrix<4>& A, const Field& v, Field* jvp_out = nullptr) {
  const int n = E.local_cells() * 4;
  Eigen::VectorXd x(n), y(n), rp(n), rm(n);
  E.gather(v, x.data());
  MatrixOperator<4> op(A, E.halo(), E.cell_slot(), E.make_field());
  op(x, y);
  const double h = 1e-7;  // central differences: truncation error ~ h^2, round-off ~ 1e-16 / h
  Field wp = w, wm = w, R = E.make_field();
  for (size_t s = 0; s < w.slots() * 4; ++s) wp.data()[s] += h * v.data()[s], wm.data()[s] -= h * v.data()[s];
  E.fill_halo(wp);
  E.residual(wp, R);
  E.gather(R, rp.data());
  E.fill_halo(wm);
  E.residual(wm, R);
  E.gather(R, rm.data());
  const Eigen::VectorXd fd = (rp - rm) / (2 * h);
  if (jvp_out) {
    Field vv = v, Av = E.make_field();
    E.fill_halo(w);
    E.fill_halo(vv);
    E.jvp(w, vv, Av);
    E.gather(Av, rp.data());
    const double e = std::sqrt(E.comm().sum((rp - y).squaredNorm()) / E.comm().sum(y.squaredNorm()));
    EXPECT_LT(e, 1e-12) << "exact JVP differs from the assembled A";
  }
  return std::sqrt(E.comm().sum((y - fd).squaredNorm()) / E.comm().sum(fd.squaredNorm()));
}

Field random_direction(const Euler& E, const Field& w, unsigned seed) {
  Field v = E.make_field();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  for (size_t c = 0; c < E.cell_slot().size(); ++c) {
    // the same direction on any rank count: seeded by the global cell id
    std::mt19937 r2(seed * 100003u + unsigned(E.cell_global()[c]));
    for (int k = 0; k < 4; ++k) v.data()[E.cell_slot()[c] * 4 + k] = U(r2) * std::abs(w.data()[E.cell_slot()[c] * 4 + k]);
  }
  return v;
}

}  // namespace

// The third case adds the shock dissipation (shock_dissipation.hpp) with the sensor's threshold so small
// that on this smooth flow psi runs through its whole range: its derivative is exercised, not only its value;
// the fourth its Mach gate at 0.8, where the perturbed M = 0.8 flow's cells lie on the gate's slope; the
// fifth the limiter switch (muscl.hpp) with its own sensor as open-and-shut and its gate on its slope too,
// and Osher's contact and sonic switches blended.
TEST(Euler, ExactJacobianAndJvpMatchFiniteDifferences) {
  const Comm comm;
  const Layout L(grid(4), comm.size());
  for (int k = 0; k < 5; ++k) {
    const double mach = k == 0 ? 0.5 : 0.8;
    FlowConfig cfg = config(mach, 1.0);
    if (k >= 2) cfg.shock.k2 = 1.0, cfg.shock.theta = 3e-3;
    if (k == 3) cfg.shock.mach_on = 0.8;
    if (k == 4) cfg.muscl.switch_theta = 3e-3, cfg.muscl.switch_mach = 0.8, cfg.sonic_band = 0.1, cfg.contact_band = 0.05;
    Euler E(L, comm, cfg);
    Field w = E.make_field();
    perturbed_flow(E, L, w, 0.15);
    BlockMatrix<4> A = E.pattern_exact();
    E.fill_halo(w);
    E.jacobian_exact(w, A);
    for (unsigned seed : {1u, 2u}) {
      const Field v = random_direction(E, w, seed);
      EXPECT_LT(fd_error(E, w, A, v, seed == 1 ? &w : nullptr), 1e-6) << "M = " << mach << ", k2 = " << cfg.shock.k2 << ", gate " << cfg.shock.mach_on;
    }
  }
}

// The shock dissipation is really there where the sensor is open: the residual changes by more than
// round-off (the Jacobian test above cannot tell a term that is missing).
TEST(Euler, ShockDissipationChangesTheResidual) {
  const Comm comm;
  const Layout L(grid(4), comm.size());
  FlowConfig cfg = config(0.8, 1.0);
  Euler E0(L, comm, cfg);
  cfg.shock.k2 = 1.0, cfg.shock.theta = 3e-3;
  Euler E(L, comm, cfg);
  Field w = E.make_field();
  perturbed_flow(E, L, w, 0.15);
  E.fill_halo(w);
  Field R = E.make_field(), R0 = E.make_field();
  E.residual(w, R);
  E0.residual(w, R0);
  double diff = 0, ref = 0;
  for (int c = 0; c < E.local_cells(); ++c)
    for (int k = 0; k < 4; ++k) {
      const size_t s = E.cell_slot()[c] * 4 + k;
      diff = std::max(diff, std::abs(R.data()[s] - R0.data()[s])), ref = std::max(ref, std::abs(R0.data()[s]));
    }
  EXPECT_GT(comm.max(diff), 1e-4 * comm.max(ref));
  // its Mach gate far above the flow's local Mach numbers (about 0.6-1 here) keeps it off: (M / 2)^40 < 1e-12
  cfg.shock.mach_on = 2.0;
  Euler Eg(L, comm, cfg);
  Field Rg = E.make_field();
  Eg.residual(w, Rg);
  double gated = 0;
  for (int c = 0; c < E.local_cells(); ++c)
    for (int k = 0; k < 4; ++k) {
      const size_t s = E.cell_slot()[c] * 4 + k;
      gated = std::max(gated, std::abs(Rg.data()[s] - R0.data()[s]));
    }
  EXPECT_LT(comm.max(gated), 1e-6 * comm.max(diff));
  EXPECT_GT(comm.max(gated), 0.0);  // not switched off, only small: the gate is smooth
}

TEST(Euler, ModifiedJacobianIsTheExactOneForFirstOrderStates) {
  const Comm comm;
  const Layout L(grid(8), comm.size());
  FlowConfig cfg = config(0.7);
  cfg.muscl.first_order = true;
  Euler E(L, comm, cfg);
  Field w = E.make_field();
  perturbed_flow(E, L, w, 0.1);
  BlockMatrix<4> A = E.pattern_exact(), M = E.pattern_modified();
  E.fill_halo(w);
  E.jacobian_exact(w, A);
  E.fill_halo(w);
  E.jacobian_modified(w, M);
  const Field v = random_direction(E, w, 7);
  EXPECT_LT(fd_error(E, w, M, v), 1e-6);
  EXPECT_LT(fd_error(E, w, A, v), 1e-6);
  // and with MUSCL on, Abar is a different (5-point) matrix than A
  E.config().muscl.first_order = false;
  E.fill_halo(w);
  E.jacobian_modified(w, M);
  EXPECT_GT(fd_error(E, w, M, v), 1e-3);
  EXPECT_LT(M.nnz_blocks(), A.nnz_blocks());
}

TEST(Euler, ResidualIndependentOfRankCount) {
  const Comm comm, self(MPI_COMM_SELF);
  const auto blocks = grid(4);
  const Layout L(blocks, comm.size()), L1(blocks, 1);
  Euler E(L, comm, config(0.8, 2.0)), E1(L1, self, config(0.8, 2.0));
  Field w = E.make_field(), R = E.make_field(), w1 = E1.make_field(), R1 = E1.make_field();
  perturbed_flow(E, L, w, 0.2);
  perturbed_flow(E1, L1, w1, 0.2);
  E.fill_halo(w);
  E.residual(w, R);
  E1.fill_halo(w1);
  E1.residual(w1, R1);
  std::vector<int> where(L.cells());
  for (size_t c = 0; c < E1.cell_slot().size(); ++c) where[E1.cell_global()[c]] = int(c);
  double worst = 0;
  for (size_t c = 0; c < E.cell_slot().size(); ++c)
    for (int k = 0; k < 4; ++k) {
      const double a = R.data()[E.cell_slot()[c] * 4 + k], b = R1.data()[E1.cell_slot()[where[E.cell_global()[c]]] * 4 + k];
      worst = std::max(worst, std::abs(a - b) / (1 + std::abs(b)));
    }
  EXPECT_EQ(comm.max(worst), 0.0);  // summed cell by cell in a fixed face order: bitwise equal
}

TEST(Muscl, ScaledLimiterKeepsSmoothExtremaAndLimitsJumps) {
  const MusclParams m;  // limiter_k = 5
  const Prim<double> inf = freestream(0.8, 0.0, g);
  const double S = 0.05;  // a coarse-grid cell near the airfoil
  const Prim<double> e = limiter_eps(m, inf, S), e2 = limiter_eps(m, inf, 0.5 * S);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(e2[k], e[k] / 8.0, 1e-15) << k;  // eps ~ h^3: gone as the grid is refined
  MusclParams fixed = m;
  fixed.limiter_k = 0.0;
  EXPECT_EQ(limiter_eps(fixed, inf, S)[0], fixed.eps);
  // a smooth, skewed extremum of the density (d- = 0.003, d+ = -0.001): the unlimited slope is kept,
  // where the fixed eps reverses it
  const double smooth = 0.25 * (0.003 - 0.001);
  EXPECT_NEAR(van_albada_increment(0.003, -0.001, 0.0, e[0]), smooth, 0.01 * smooth);
  EXPECT_LT(van_albada_increment(0.003, -0.001, 0.0, fixed.eps), 0.0);
  // a jump across one cell (a shock: d- = 0.5, d+ = 0) is limited to a small fraction of the slope
  EXPECT_LT(van_albada_increment(0.5, 0.0, 0.0, e[0]), 0.15 * 0.25 * 0.5);
  EXPECT_GT(van_albada_increment(0.5, 0.0, 0.0, e[0]), 0.0);
}

// The limiter switch: weight 1 (the limiter as it is) across a pressure jump, about (r / theta)^2 in smooth
// flow, where the increment is then the unlimited kappa scheme's; nullptr leaves Van Albada's s to the bit.
TEST(Muscl, LimiterSwitchActsAtAJumpAndNotInSmoothFlow) {
  MusclParams m;
  m.switch_theta = 0.02;
  const Prim<double> a{1.0, 0.8, 0.0, 0.7}, jump{1.4, 0.5, 0.0, 1.1};
  Prim<double> smooth1 = a, smooth2 = a, smooth3 = a;
  smooth1[3] = 0.701, smooth2[3] = 0.7021, smooth3[3] = 0.7033;  // r = 1e-4 / 2.8: psi ~ 3e-6
  EXPECT_GT(limiter_weight<double>({a, a, jump, jump}, m, g), 0.99);
  const double w = limiter_weight<double>({a, smooth1, smooth2, smooth3}, m, g);
  EXPECT_LT(w, 1e-5);
  EXPECT_GT(w, 0.0);
  const double eps = 1e-6, dm = 0.003, dp = -0.001, kappa = 1.0 / 3.0;
  const double unlimited = 0.25 * ((1 - kappa) * dm + (1 + kappa) * dp);
  const double zero = 0.0, one = 1.0;
  EXPECT_NEAR(van_albada_increment(dm, dp, kappa, eps, &zero), unlimited, 1e-16);
  EXPECT_DOUBLE_EQ(van_albada_increment(dm, dp, kappa, eps, &one), van_albada_increment(dm, dp, kappa, eps));
  EXPECT_LT(van_albada_increment(dm, dp, kappa, eps), 0.0);  // the limiter itself reverses this slope
  m.switch_theta = 0.0;
  EXPECT_EQ(limiter_weight<double>({a, smooth1, smooth2, smooth3}, m, g), 1.0);
}

TEST(Euler, WallPressureIsExtrapolatedLinearlyToTheWall) {
  // at rest with a linear pressure field: the scheme's wall pressure (the one the residual and the
  // loads use) against the exact value at each wall face midpoint, and against the wall cell's value
  // (what a mirrored ghost with a limiter gives: zero slope at the wall). Measured on coarse: 0.17 of the
  // wall cell's error (the rest from the grid's stretching); with mirrored ghosts 0.45.
  const Comm comm;
  const Layout L(grid(4), comm.size());
  Euler E(L, comm, config(0.5));
  Field w = E.make_field();
  auto p_at = [](double x, double y) { return 1.2 + 0.3 * x + 0.5 * y; };
  for (int c = 0; c < E.local_cells(); ++c) {
    const auto [b, i, j] = E.cell_block_ij(c);
    const Vec2 x = L.blocks()[b].cell_centroid(i, j);
    const Cons<double> u = to_cons(Prim<double>{1.0, 0.0, 0.0, p_at(x[0], x[1])}, g);
    for (int v = 0; v < 4; ++v) w.data()[E.cell_slot()[c] * 4 + v] = u[v];
  }
  double err_scheme = 0, err_cell = 0;
  for (const Euler::WallFace& wf : E.wall_faces()) {
    const Euler::Face& f = E.faces()[wf.face];
    Cons<double> w0, w1;
    for (int v = 0; v < 4; ++v)
      w0[v] = w.data()[E.cell_slot()[wf.cell0] * 4 + v], w1[v] = w.data()[E.cell_slot()[wf.cell1] * 4 + v];
    const double exact = p_at(f.mx, f.my);
    err_scheme += std::pow(E.wall_pressure(wf, w0, w1) - exact, 2);
    err_cell += std::pow(to_prim(w0, g)[3] - exact, 2);
  }
  err_scheme = std::sqrt(comm.sum(err_scheme)), err_cell = std::sqrt(comm.sum(err_cell));
  EXPECT_LT(err_scheme, 0.25 * err_cell) << "wall pressure error " << err_scheme << ", wall cell's " << err_cell;
}

TEST(Quad, CarriesMoreThanTwiceTheDigitsOfADouble) {
  const Quad one(1.0), tiny(1e-25);
  EXPECT_NEAR(((one + tiny) - one).to_double(), 1e-25, 1e-33);  // in double, 0
  const Quad r = sqrt(Quad(2.0));
  EXPECT_LT(std::abs(((r * r - Quad(2.0)) * Quad(1e30)).to_double()), 1e-2);
  EXPECT_LT(std::abs(((pow(r, Quad(4.0)) - Quad(4.0)) * Quad(1e30)).to_double()), 1e-2);
  EXPECT_EQ(abs(Quad(-3.0)).to_double(), 3.0);
}

// The extended residual (binary128 fluxes, Euler::residual(w, R, true)) is the same discretisation:
// it differs from the double one by the latter's round-off only, and it does differ (it is not a double
// computation in disguise).
TEST(Euler, ExtendedResidualIsTheSameSchemeWithLessRoundOff) {
  const Comm comm;
  const Layout L(grid(4), comm.size());
  Euler E(L, comm, config(0.8, 2.0));
  Field w = E.make_field(), R = E.make_field(), Rx = E.make_field();
  perturbed_flow(E, L, w, 0.2);
  E.fill_halo(w);
  E.residual(w, R);
  E.fill_halo(w);
  E.residual(w, Rx, true);
  double diff = 0, norm = 0;
  for (size_t c : E.cell_slot())
    for (int k = 0; k < 4; ++k) {
      const double a = R.data()[c * 4 + k], b = Rx.data()[c * 4 + k];
      diff = std::max(diff, std::abs(a - b) / (1 + std::abs(b)));
      norm = std::max(norm, std::abs(b));
    }
  diff = comm.max(diff), norm = comm.max(norm);
  if (comm.root()) std::printf("largest |R - R_extended| / (1 + |R|): %.2e (|R| up to %.2e)\n", diff, norm);
  EXPECT_GT(diff, 0.0);
  EXPECT_LT(diff, 1e-11);
}
