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

// Blocks that should meet and do not: one block shifted by 1e-4 chord (its interface faces nearly coincide
// with the next block's), or moved away altogether. The grid as generated, and with every block moved
// alike, is accepted.
TEST(Plot3D, BlocksThatDoNotMeetAreRefused) {
  const auto g = coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), 4);
  ASSERT_GT(g.size(), 1u);
  EXPECT_NO_THROW(Connectivity::from_points(g));
  auto moved = [&](size_t which, double dx, double dy) {
    auto h = g;
    for (size_t b = 0; b < h.size(); ++b)
      if (which == h.size() || b == which)
        for (size_t k = 0; k < h[b].x.size(); ++k) h[b].x[k] += dx, h[b].y[k] += dy;
    return h;
  };
  auto error_of_grid = [](const std::vector<Block>& h) {
    try {
      Connectivity::from_points(h);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NO_THROW(Connectivity::from_points(moved(g.size(), 1e-4, 0)));  // all blocks alike
  const std::string shifted = error_of_grid(moved(0, 0, 1e-4));
  EXPECT_NE(shifted.find("block 1 face"), std::string::npos) << shifted;
  EXPECT_NE(shifted.find("the blocks do not meet there"), std::string::npos) << shifted;
  const std::string away = error_of_grid(moved(0, 100, 0));
  EXPECT_NE(away.find("block 1 of"), std::string::npos) << away;
  EXPECT_NE(away.find("shares no cell face with any other block"), std::string::npos) << away;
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

// HDF5 + XDMF solution files: every dataset the XDMF names exists with the right size and values.
#include <fstream>
#include <regex>

#include "io/h5.hpp"
#include "io/solution.hpp"

TEST(SolutionFiles, XdmfNamesDatasetsThatHoldTheState) {
  const auto g = coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), 8);
  int cells = 0;
  for (const Block& b : g) cells += b.cells();
  std::vector<double> state(4 * size_t(cells));
  for (int c = 0; c < cells; ++c) {  // rho, rho u, rho v, rho E of a state with p = 1/1.4 + c/1e4
    const double rho = 1.0 + 1e-3 * c, u = 0.5, v = -0.1, p = 1 / 1.4 + 1e-4 * c;
    state[4 * c] = rho, state[4 * c + 1] = rho * u, state[4 * c + 2] = rho * v;
    state[4 * c + 3] = p / 0.4 + 0.5 * rho * (u * u + v * v);
  }
  const std::string dir = testing::TempDir();
  write_solution(dir, "sol", g, state, 1.4, 1 / 1.4);
  std::ifstream x(dir + "/sol.xdmf");
  const std::string text((std::istreambuf_iterator<char>(x)), std::istreambuf_iterator<char>());
  const std::regex ref("sol\\.h5:/(block[0-9]+/[a-z]+)");
  int refs = 0;
  h5::Handle file(H5Fopen((dir + "/sol.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  ASSERT_TRUE(file.ok());
  for (auto it = std::sregex_iterator(text.begin(), text.end(), ref); it != std::sregex_iterator(); ++it, ++refs)
    EXPECT_FALSE(h5::read(file, (*it)[1].str(), "sol.h5").empty()) << (*it)[1].str();
  EXPECT_EQ(refs, 3 * 7);  // x, y and five cell fields per block
  const std::vector<double> p = h5::read(file, "block2/pressure", "sol.h5");
  ASSERT_EQ(p.size(), size_t(g[1].cells()));
  EXPECT_NEAR(p[7], 1 / 1.4 + 1e-4 * (g[0].cells() + 7), 1e-12);  // block 2 starts after block 1's cells
}
