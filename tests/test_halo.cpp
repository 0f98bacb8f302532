// Halo exchange over 1, 2 and 3 ranks: every ghost cell holds what the owner's cell it mirrors holds,
// checked against the grid geometry (not against the mapping code), the wake cut included; global
// dot products agree across rank counts.
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/cmesh.hpp"
#include "mpi/halo.hpp"

using namespace hopf;

namespace {

std::vector<Block> grid(int stride) { return coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), stride); }

bool same_point(Vec2 a, Vec2 b) { return std::abs(a[0] - b[0]) < 1e-9 && std::abs(a[1] - b[1]) < 1e-9; }

// Corners of block cell (i, j).
std::array<Vec2, 4> corners(const Block& b, int i, int j) {
  return {b.point(i, j), b.point(i + 1, j), b.point(i + 1, j + 1), b.point(i, j + 1)};
}

int shared_corners(const std::array<Vec2, 4>& a, const std::array<Vec2, 4>& b) {
  int n = 0;
  for (const Vec2& p : a)
    for (const Vec2& q : b) n += same_point(p, q);
  return n;
}

CellRef decode(const Layout& L, int id) {
  for (int b = 0; b < int(L.blocks().size()); ++b) {
    const int n = L.blocks()[b].cells();
    if (id < n) return {b, id % L.blocks()[b].nci(), id / L.blocks()[b].nci()};
    id -= n;
  }
  return {-1, -1, -1};
}

void check_halo(int stride) {
  const Comm comm;
  const Layout L(grid(stride), comm.size());
  const HaloPlan plan(L, comm.rank());
  Field f(L, comm, 2);
  // value 0: global cell id; value 1: a second component, so multi-variable packing is exercised
  for (int k = 0; k < f.local_count(); ++k) {
    SubField s = f.sub(k);
    std::fill(s.data(), s.data() + size_t(s.nci() + 4) * (s.ncj() + 4) * 2, -1.0);
  }
  f.for_each_cell([&](int k, int li, int lj, double* v) {
    v[0] = L.global_id(L.to_block(f.local_subs()[k], li, lj));
    v[1] = -3.0 * v[0] - 0.5;
  });
  HaloExchange ex(plan, f);
  ex.begin();
  ex.finish();
  int checked = 0, wake = 0, bc = 0;
  for (int k = 0; k < f.local_count(); ++k) {
    const int s = f.local_subs()[k];
    L.for_each_ghost(s, [&](int li, int lj) {
      const double* v = f.sub(k).at(li, lj);
      const Layout::Source src = L.ghost_source(s, li, lj);
      if (!src.is_cell) {
        EXPECT_EQ(v[0], -1.0) << "boundary ghost was written";
        ++bc;
        return;
      }
      // the local boundary cell beside this ghost and the depth of the ghost
      const int ci = std::clamp(li, 0, L.subs()[s].nci() - 1), cj = std::clamp(lj, 0, L.subs()[s].ncj() - 1);
      const int depth = std::abs(li - ci) + std::abs(lj - cj);
      const CellRef inside = L.to_block(s, ci, cj);
      const CellRef ghost = decode(L, int(v[0]));
      ASSERT_GE(ghost.block, 0) << "ghost holds no valid cell id: " << v[0];
      EXPECT_EQ(v[1], -3.0 * v[0] - 0.5);
      const auto a = corners(L.blocks()[inside.block], inside.i, inside.j);
      const auto g = corners(L.blocks()[ghost.block], ghost.i, ghost.j);
      if (depth == 1) {
        EXPECT_EQ(shared_corners(a, g), 2) << "depth-1 ghost is not the face neighbour";
      } else {
        // depth 2: shares a face with the depth-1 ghost and no corner with the inside cell
        const int l1i = ci + (li - ci) / 2, l1j = cj + (lj - cj) / 2;
        const CellRef g1 = decode(L, int(f.sub(k).at(l1i, l1j)[0]));
        EXPECT_EQ(shared_corners(corners(L.blocks()[g1.block], g1.i, g1.j), g), 2);
        EXPECT_EQ(shared_corners(a, g), 0);
      }
      if (inside.block != ghost.block && inside.block != 1 && ghost.block != 1) ++wake;
      ++checked;
    });
  }
  const long long total = comm.sum((long long)checked), wake_total = comm.sum((long long)wake);
  EXPECT_GT(total, 0);
  EXPECT_EQ(wake_total, 2LL * 2 * L.blocks()[0].nci());  // both sides of the cut, two layers
  EXPECT_GT(comm.sum((long long)bc), 0);
}

}  // namespace

TEST(Halo, GhostsMirrorTheirOwnersVeryCoarse) { check_halo(8); }
TEST(Halo, GhostsMirrorTheirOwnersCoarse) { check_halo(4); }
TEST(Halo, GhostsMirrorTheirOwnersMedium) { check_halo(2); }

TEST(Halo, DotProductIndependentOfRankCount) {
  const Comm comm;
  const Layout L(grid(4), comm.size());
  Field a(L, comm, 4), b(L, comm, 4);
  auto fa = [](int id, int m) { return std::sin(0.37 * id + m) + 1e-3 * id; };
  auto fb = [](int id, int m) { return std::cos(0.11 * id - m); };
  a.for_each_cell([&](int k, int li, int lj, double* v) {
    for (int m = 0; m < 4; ++m) v[m] = fa(L.global_id(L.to_block(a.local_subs()[k], li, lj)), m);
  });
  b.for_each_cell([&](int k, int li, int lj, double* v) {
    for (int m = 0; m < 4; ++m) v[m] = fb(L.global_id(L.to_block(b.local_subs()[k], li, lj)), m);
  });
  double serial = 0.0, nrm = 0.0;  // the same sums over global ids, on one rank, without the layout
  for (int id = 0; id < L.cells(); ++id)
    for (int m = 0; m < 4; ++m) serial += fa(id, m) * fb(id, m), nrm += fa(id, m) * fa(id, m);
  EXPECT_NEAR(a.dot(b), serial, 1e-12 * std::abs(serial));
  EXPECT_NEAR(a.norm2(), std::sqrt(nrm), 1e-12 * std::sqrt(nrm));
  EXPECT_EQ(comm.sum(a.local_cells()), (long long)L.cells());
}

TEST(Halo, PlanCountsMessagesAndBytes) {
  const Comm comm;
  const Layout L(grid(2), comm.size());
  const HaloPlan plan(L, comm.rank());
  if (comm.size() == 1) {
    EXPECT_EQ(plan.messages(), 0);
    EXPECT_EQ(plan.bytes_sent(4), 0);
  } else {
    EXPECT_GE(plan.messages(), 1);
    EXPECT_GT(plan.bytes_sent(4), 0);
  }
  EXPECT_EQ(comm.sum(plan.bytes_sent(4)) % (4 * 8), 0);
}
