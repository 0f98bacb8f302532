// Plot3D round trip and broken files.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "blocks/cmesh.hpp"
#include "blocks/connectivity.hpp"
#include "blocks/error.hpp"
#include "io/plot3d.hpp"

using namespace hopf;

namespace {
std::string tmp(const std::string& name) { return testing::TempDir() + "/" + name; }
std::string error_of(const std::string& path) {
  try {
    read_plot3d(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Plot3D, RoundTripGivesTheSameBlocksConnectivityAndBoundaries) {
  const auto g = coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), 4);
  const std::string path = tmp("grid.xyz");
  write_plot3d(path, g);
  const auto h = read_plot3d(path);
  ASSERT_EQ(h.size(), g.size());
  for (size_t b = 0; b < g.size(); ++b) {
    EXPECT_EQ(h[b].ni, g[b].ni);
    EXPECT_EQ(h[b].nj, g[b].nj);
    EXPECT_EQ(h[b].x, g[b].x);  // exact: written with 17 digits
    EXPECT_EQ(h[b].y, g[b].y);
  }
  const Connectivity c1 = Connectivity::from_points(g), c2 = Connectivity::from_points(h);
  EXPECT_EQ(c1.describe(), c2.describe());
}

TEST(Plot3D, TruncatedFileNamesFileAndBlock) {
  const auto g = coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), 8);
  const std::string full = tmp("full.xyz"), cut = tmp("cut.xyz");
  write_plot3d(full, g);
  std::ifstream in(full);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(cut) << text.substr(0, text.size() * 2 / 3);
  const std::string e = error_of(cut);
  EXPECT_NE(e.find(cut), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  EXPECT_NE(e.find("block"), std::string::npos) << e;
}

TEST(Plot3D, MissingFileAndGarbageAreErrors) {
  EXPECT_NE(error_of(tmp("does-not-exist.xyz")).find("cannot open"), std::string::npos);
  std::ofstream(tmp("garbage.xyz")) << "hello world\n";
  EXPECT_NE(error_of(tmp("garbage.xyz")).find("block count"), std::string::npos);
}

TEST(Plot3D, FoldedCellIsRejectedWithItsLocation) {
  Block b(3, 3);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) b.X(i, j) = i, b.Y(i, j) = j;
  b.X(1, 1) = 2.5;  // pushes the centre point past its neighbour: folds cells
  write_plot3d(tmp("folded.xyz"), {b});
  const std::string e = error_of(tmp("folded.xyz"));
  EXPECT_NE(e.find("block 1 cell"), std::string::npos) << e;
}
