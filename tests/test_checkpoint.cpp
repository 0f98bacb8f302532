// Sweep results on disk: a point with no flutter onset (the spectral restart's finding, NoOnset) stays
// one through a checkpoint and restart, and boundary.csv / summary.json / read_boundary tell it from a
// Hopf point and from a solver failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "blocks/error.hpp"
#include "io/checkpoint.hpp"
#include "io/results.hpp"

using namespace hopf;

namespace {
std::vector<SweepPoint> three_points() {
  SweepPoint a, b, c;
  a.mach = 0.65, a.ubar = 1.58, a.omega = 0.76, a.converged = true, a.reason = "converged";
  a.P1 = {0.1, 0.2, 0.3, 0.4}, a.P2 = {0.5, 0.6, 0.7, 0.8}, a.state = {1, 2, 3, 4};
  b.mach = 0.7, b.no_onset = true, b.reason = "no onset: the flutter mode is least damped at Ubar 2.555 and never crosses";
  c.mach = 0.75, c.reason = "Newton did not converge";
  return {a, b, c};
}
}  // namespace

TEST(Checkpoint, ANoOnsetPointStaysOneThroughARestartAndTheResultsSaySo) {
  const std::string dir = testing::TempDir() + "/no_onset";
  std::filesystem::create_directories(dir);
  Checkpoint c;
  c.settings["level"] = "coarse";
  c.points = three_points();
  write_checkpoint(dir + "/checkpoint.h5", c);
  const Checkpoint r = read_checkpoint(dir + "/checkpoint.h5");
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_TRUE(r.points[0].converged);
  EXPECT_FALSE(r.points[0].no_onset);
  EXPECT_TRUE(r.points[1].no_onset);
  EXPECT_FALSE(r.points[1].converged);
  EXPECT_FALSE(r.points[2].no_onset);
  EXPECT_EQ(r.points[1].reason, c.points[1].reason);

  SweepInfo info;
  info.case_path = "light.toml", info.level = "coarse", info.title = "test", info.mu_s = 10;
  write_boundary(dir, r.points, info);
  std::ifstream csv(dir + "/boundary.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "outcome");
  std::vector<std::string> outcomes;
  while (std::getline(csv, line)) outcomes.push_back(line.substr(line.rfind(',') + 1));
  EXPECT_EQ(outcomes, (std::vector<std::string>{"converged", "no_onset", "failed"}));
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(dir + "/summary.json"));
  EXPECT_EQ(s["points"][1]["outcome"], "no_onset");
  EXPECT_EQ(s["points"][2]["outcome"], "failed");
  // hopf march --check reads the converged points back (the word columns are not numbers)
  const std::vector<BoundaryPoint> back = read_boundary(dir + "/boundary.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].mach, 0.65);
}
