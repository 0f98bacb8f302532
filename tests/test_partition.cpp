// Sub-block splitting and the METIS mapping of sub-blocks to ranks.
#include <gtest/gtest.h>

#include "blocks/cmesh.hpp"
#include "blocks/error.hpp"
#include "blocks/layout.hpp"

using namespace hopf;

namespace {
std::vector<Block> grid(int stride) { return coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), stride); }
}  // namespace

TEST(Partition, MediumGridOnTwoRanksBalancedWithinFivePercent) {
  const Layout L(grid(2), 2);
  EXPECT_LE(L.imbalance(), 0.05);
  EXPECT_EQ(L.rank_cells()[0] + L.rank_cells()[1], 128 * 32);
}

TEST(Partition, SubBlocksCoverEveryCellOnceAndRespectMinWidth) {
  for (int ranks : {1, 2, 3, 4, 7}) {
    const Layout L(grid(2), ranks);
    std::vector<int> seen(L.cells(), 0);
    for (int s = 0; s < int(L.subs().size()); ++s) {
      const SubBlock& b = L.subs()[s];
      if (ranks > 1) {
        EXPECT_GE(b.nci(), 2);
        EXPECT_GE(b.ncj(), 2);
      }
      for (int j = 0; j < b.ncj(); ++j)
        for (int i = 0; i < b.nci(); ++i) {
          ++seen[L.global_id(L.to_block(s, i, j))];
          EXPECT_EQ(L.sub_of(L.to_block(s, i, j)), s);
        }
    }
    for (int v : seen) ASSERT_EQ(v, 1);
    for (int c : L.rank_cells()) EXPECT_GT(c, 0) << ranks << " ranks";
    EXPECT_LE(L.imbalance(), ranks <= 4 ? 0.15 : 0.30) << ranks << " ranks";
  }
}

TEST(Partition, OneRankKeepsTheBlocksWhole) {
  const Layout L(grid(8), 1);
  EXPECT_EQ(L.subs().size(), 3u);
}

TEST(Partition, TooManyRanksIsAClearError) { EXPECT_THROW(Layout(grid(8), 200), Error); }
