// The NACA0012 C-mesh: sizes, spacing, validity on every level, symmetry.
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/cmesh.hpp"
#include "blocks/prolong.hpp"
#include "blocks/error.hpp"

using namespace hopf;

namespace {
const std::vector<Block>& fine() {
  static const std::vector<Block> g = make_cmesh(Airfoil::naca4("naca0012"), MeshParams{});
  return g;
}
}  // namespace

TEST(CMesh, FineLevelIs257By65InThreeBlocks) {
  const auto& g = fine();
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].ni, 33);
  EXPECT_EQ(g[1].ni, 193);
  EXPECT_EQ(g[2].ni, 33);
  EXPECT_EQ(g[0].ni + g[1].ni + g[2].ni - 2, 257);
  for (const Block& b : g) EXPECT_EQ(b.nj, 65);
  EXPECT_EQ(g[0].cells() + g[1].cells() + g[2].cells(), 256 * 64);
}

TEST(CMesh, WallSpacingFarFieldAndTrailingEdge) {
  const Block& a = fine()[1];
  for (int i = 0; i < a.ni; ++i) {
    const double d = std::hypot(a.X(i, 1) - a.X(i, 0), a.Y(i, 1) - a.Y(i, 0));
    EXPECT_NEAR(d, 0.01, 0.002) << "i = " << i;
  }
  // trailing edge at (1, 0) at both ends of the airfoil block; leading edge at the origin
  EXPECT_DOUBLE_EQ(a.X(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(a.X(a.ni - 1, 0), 1.0);
  EXPECT_NEAR(a.X(96, 0), 0.0, 1e-12);
  double rmin = 1e9;
  for (int i = 0; i < a.ni; ++i) rmin = std::min(rmin, std::hypot(a.X(i, a.nj - 1) - 0.5, a.Y(i, a.nj - 1)));
  EXPECT_GT(rmin, 14.0);
  EXPECT_LT(rmin, 16.5);
}

TEST(CMesh, NoNegativeOrFoldedCellsOnAnyLevel) {
  for (const char* level : {"fine", "medium", "coarse", "vcoarse"}) {
    const auto g = coarsen(fine(), level_stride(level));
    const GridQuality q = grid_quality(g);
    EXPECT_EQ(q.negative_cells, 0) << level;
    EXPECT_GT(q.min_cell_area, 0.0) << level;
    EXPECT_GT(q.min_corner_jacobian, 0.0) << level;
  }
}

TEST(CMesh, LevelsTakeEveryKthPoint) {
  const auto m = coarsen(fine(), 2), v = coarsen(fine(), 8);
  EXPECT_EQ(m[1].ni, 97);
  EXPECT_EQ(m[1].nj, 33);
  EXPECT_EQ(v[0].ni, 5);
  EXPECT_EQ(v[1].ni, 25);
  EXPECT_EQ(v[1].nj, 9);
  EXPECT_DOUBLE_EQ(m[1].X(10, 3), fine()[1].X(20, 6));
  EXPECT_THROW(level_stride("superfine"), Error);
}

TEST(CMesh, SymmetricSectionGivesMirrorGridAndMatchingWakeCut) {
  const auto& g = fine();
  const Block &lo = g[0], &af = g[1], &up = g[2];
  for (int j = 0; j < af.nj; ++j)
    for (int i = 0; i < af.ni; ++i) {
      EXPECT_EQ(af.X(i, j), af.X(af.ni - 1 - i, j));
      EXPECT_EQ(af.Y(i, j), -af.Y(af.ni - 1 - i, j));
    }
  for (int i = 0; i < lo.ni; ++i) {  // the wake cut: lower i <-> upper ni-1-i, exactly
    EXPECT_EQ(lo.X(i, 0), up.X(up.ni - 1 - i, 0));
    EXPECT_EQ(lo.Y(i, 0), up.Y(up.ni - 1 - i, 0));
  }
}

TEST(CMesh, BadParametersAreErrors) {
  MeshParams p;
  p.points_airfoil = 100;
  EXPECT_THROW(make_cmesh(Airfoil::naca4("naca0012"), p), Error);
  p = MeshParams{};
  p.wall_spacing = -1;
  EXPECT_THROW(make_cmesh(Airfoil::naca4("naca0012"), p), Error);
}

TEST(CMesh, XfineHasTwiceThePointsEachWayAndNoFoldedCells) {
  const auto x = make_cmesh(Airfoil::naca4("naca0012"), refined(MeshParams{}));
  const auto& f = fine();
  size_t cells_x = 0, cells_f = 0;
  for (size_t b = 0; b < 3; ++b) {
    EXPECT_EQ(x[b].ni, 2 * (f[b].ni - 1) + 1);
    EXPECT_EQ(x[b].nj, 2 * (f[b].nj - 1) + 1);
    cells_x += size_t(x[b].ni - 1) * (x[b].nj - 1), cells_f += size_t(f[b].ni - 1) * (f[b].nj - 1);
  }
  EXPECT_EQ(cells_x, 4 * cells_f);
  EXPECT_EQ(grid_quality(x).negative_cells, 0);
  // every 2nd point of xfine lies near fine's: the same family of grids
  const auto c = coarsen(x, 2);
  double worst = 0;
  for (size_t b = 0; b < 3; ++b)
    for (int j = 0; j < f[b].nj; ++j)
      for (int i = 0; i < f[b].ni; ++i) {
        const double d = std::hypot(c[b].X(i, j) - f[b].X(i, j), c[b].Y(i, j) - f[b].Y(i, j));
        const double h = std::hypot(f[b].X(std::min(i + 1, f[b].ni - 1), j) - f[b].X(std::max(i - 1, 0), j),
                                    f[b].Y(std::min(i + 1, f[b].ni - 1), j) - f[b].Y(std::max(i - 1, 0), j)) +
                         std::hypot(f[b].X(i, std::min(j + 1, f[b].nj - 1)) - f[b].X(i, std::max(j - 1, 0)),
                                    f[b].Y(i, std::min(j + 1, f[b].nj - 1)) - f[b].Y(i, std::max(j - 1, 0)));
        worst = std::max(worst, d / h);
      }
  std::printf("xfine: every 2nd point within %.3f local cell sizes of fine's\n", worst);
  EXPECT_LT(worst, 0.5);
}

// Grid sequencing's prolongation (blocks/prolong.hpp): constants kept, data linear in the block's cell
// index reproduced away from the block edges, the coarse cell's average kept, mismatched grids refused.
TEST(Prolong, KeepsConstantsAndLinearDataAndRefusesOtherGrids) {
  const std::vector<Block> fine = coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), 4);
  const std::vector<Block> coarse = coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), 8);
  size_t nc = 0;
  for (const Block& b : coarse) nc += size_t(b.cells());
  std::vector<double> c(2 * nc), lin;
  for (size_t k = 0; k < nc; ++k) c[2 * k] = 1.5, c[2 * k + 1] = -0.25;
  const std::vector<double> f = prolong_cells(coarse, fine, c, 2);
  ASSERT_EQ(f.size(), 4 * 2 * nc);
  for (size_t k = 0; k < f.size() / 2; ++k) {
    EXPECT_NEAR(f[2 * k], 1.5, 1e-15);
    EXPECT_NEAR(f[2 * k + 1], -0.25, 1e-15);
  }
  for (const Block& b : coarse)  // v = 3 + 2 i - 5 j per block (coarse cell index, centre at i + 1/2)
    for (int j = 0; j < b.ncj(); ++j)
      for (int i = 0; i < b.nci(); ++i) lin.push_back(3 + 2 * (i + 0.5) - 5 * (j + 0.5));
  const std::vector<double> g = prolong_cells(coarse, fine, lin, 1);
  size_t f0 = 0, c0 = 0;
  for (size_t b = 0; b < fine.size(); ++b) {
    const int ni = fine[b].nci(), nj = fine[b].ncj();
    for (int J = 1; J < nj - 1; ++J)
      for (int I = 1; I < ni - 1; ++I)  // fine centre (I + 1/2) / 2 in coarse index units
        EXPECT_NEAR(g[f0 + size_t(J) * ni + I], 3 + 2 * (I + 0.5) / 2 - 5 * (J + 0.5) / 2, 1e-12) << b << " " << I << " " << J;
    for (int j = 0; j < coarse[b].ncj(); ++j)  // each coarse cell's four children average to it inside
      for (int i = 1; i < coarse[b].nci() - 1; ++i) {
        if (j == 0 || j == coarse[b].ncj() - 1) continue;
        double s = 0;
        for (int dj = 0; dj < 2; ++dj)
          for (int di = 0; di < 2; ++di) s += g[f0 + size_t(2 * j + dj) * ni + 2 * i + di];
        EXPECT_NEAR(s / 4, lin[c0 + size_t(j) * coarse[b].nci() + i], 1e-12);
      }
    f0 += size_t(fine[b].cells()), c0 += size_t(coarse[b].cells());
  }
  EXPECT_THROW(prolong_cells(fine, coarse, std::vector<double>(4 * 2 * nc), 2), Error);  // the wrong way round
  EXPECT_THROW(prolong_cells(coarse, fine, std::vector<double>(nc), 2), Error);           // too few numbers
}
