// Block connectivity found from coincident points: the C-mesh's interfaces, the wake cut with its
// reversed index direction, inverse maps, boundary conditions; also a one-block C-mesh.
#include <gtest/gtest.h>

#include "blocks/cmesh.hpp"
#include "blocks/connectivity.hpp"

using namespace hopf;

namespace {
std::vector<Block> grid(int stride) { return coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), stride); }

const Patch* find(const Connectivity& c, int block, Face f) {
  for (const Patch& p : c.interfaces())
    if (p.a.block == block && p.a.face == f) return &p;
  return nullptr;
}
}  // namespace

TEST(Connectivity, ThreeBlockCMeshInterfacesAndWakeCut) {
  const auto g = grid(4);  // coarse: blocks 9, 49, 9 points by 17
  const Connectivity c = Connectivity::from_points(g);
  EXPECT_EQ(c.interfaces().size(), 6u);  // three interfaces, each stored from both sides
  const Patch* wl = find(c, 0, Face::imax);
  ASSERT_TRUE(wl);
  EXPECT_EQ(wl->b.block, 1);
  EXPECT_EQ(wl->b.face, Face::imin);
  EXPECT_EQ(wl->sign, 1);
  const Patch* cut = find(c, 0, Face::jmin);
  ASSERT_TRUE(cut);
  EXPECT_EQ(cut->b.block, 2);
  EXPECT_EQ(cut->b.face, Face::jmin);
  EXPECT_EQ(cut->sign, -1);  // reversed index direction across the wake cut
  EXPECT_EQ(cut->map(0), g[2].nci() - 1);
  // Boundary conditions: the airfoil block's jmin is the wall; all jmax and the outflow faces far field.
  int walls = 0, far = 0;
  for (const BoundaryPatch& b : c.boundaries()) {
    if (b.bc == BC::wall) {
      ++walls;
      EXPECT_EQ(b.face.block, 1);
      EXPECT_EQ(b.face.face, Face::jmin);
      EXPECT_EQ(b.end - b.begin, g[1].nci());
    } else ++far;
  }
  EXPECT_EQ(walls, 1);
  EXPECT_EQ(far, 5);
}

TEST(Connectivity, EveryPatchHasItsInverseStored) {
  const Connectivity c = Connectivity::from_points(grid(8));
  for (const Patch& p : c.interfaces()) {
    const Patch q = p.inverse();
    const Patch* stored = find(c, q.a.block, q.a.face);
    ASSERT_TRUE(stored);
    EXPECT_EQ(stored->begin, q.begin);
    EXPECT_EQ(stored->end, q.end);
    EXPECT_EQ(stored->offset, q.offset);
    EXPECT_EQ(stored->sign, q.sign);
    for (int t = p.begin; t < p.end; ++t) EXPECT_EQ(q.map(p.map(t)), t);  // inverse undoes the map
    const Patch r = q.inverse();
    EXPECT_EQ(r.offset, p.offset);
    EXPECT_EQ(r.begin, p.begin);
  }
}

TEST(Connectivity, AcrossTheWakeCutReachesTheMirrorCells) {
  const auto g = grid(4);
  const Connectivity c = Connectivity::from_points(g);
  for (int t = 0; t < g[0].nci(); ++t)
    for (int depth = 1; depth <= 2; ++depth) {
      const auto a = c.across(g, 0, Face::jmin, t, depth);
      ASSERT_TRUE(a.is_cell);
      EXPECT_EQ(a.cell.block, 2);
      EXPECT_EQ(a.cell.i, g[2].nci() - 1 - t);
      EXPECT_EQ(a.cell.j, depth - 1);
      // mirror images: same x of the centroid, opposite y
      const Vec2 p = g[0].cell_centroid(t, depth - 1), q = g[2].cell_centroid(a.cell.i, a.cell.j);
      EXPECT_NEAR(p[0], q[0], 1e-12);
      EXPECT_NEAR(p[1], -q[1], 1e-12);
    }
  EXPECT_FALSE(c.across(g, 1, Face::jmin, 5, 1).is_cell);
  EXPECT_EQ(c.across(g, 1, Face::jmin, 5, 1).bc, BC::wall);
}

TEST(Connectivity, OneBlockCMeshMatchesItsOwnWakeCut) {
  const auto g3 = grid(4);
  // Join the three blocks into the classic single-block C-mesh.
  const int ni = g3[0].ni + g3[1].ni + g3[2].ni - 2, nj = g3[0].nj;
  Block one(ni, nj);
  for (int j = 0; j < nj; ++j) {
    int i = 0;
    for (int b = 0; b < 3; ++b)
      for (int k = (b == 0 ? 0 : 1); k < g3[b].ni; ++k, ++i) one.X(i, j) = g3[b].X(k, j), one.Y(i, j) = g3[b].Y(k, j);
  }
  const Connectivity c = Connectivity::from_points({one});
  ASSERT_EQ(c.interfaces().size(), 2u);
  const Patch& p = c.interfaces()[0];
  EXPECT_EQ(p.a.block, 0);
  EXPECT_EQ(p.b.block, 0);
  EXPECT_EQ(p.a.face, Face::jmin);
  EXPECT_EQ(p.sign, -1);
  EXPECT_EQ(p.end - p.begin, g3[0].nci());
  EXPECT_EQ(p.map(0), ni - 2);
}
