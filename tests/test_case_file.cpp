// Case files: the shipped cases read; unknown keys, wrong types, missing keys, malformed TOML and
// impossible values are errors naming the file and the key; Mach lists.
#include <gtest/gtest.h>

#include <fstream>

#include "blocks/error.hpp"
#include "io/case_file.hpp"

using namespace hopf;

namespace {
std::string write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}
std::string error_of(const std::string& path) {
  try {
    read_case(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
const char* kMinimal = "[flow]\nmach = 0.6\n[structure]\nmu_s = 25\n";
}  // namespace

TEST(CaseFile, ShippedCasesHoldTableOne) {
  // tests run in the tests/ folder
  const Case light = read_case("../cases/naca0012_light.toml");
  EXPECT_EQ(light.structure.mu_s, 10.0);
  EXPECT_EQ(light.structure.r_alpha, 0.539);
  EXPECT_EQ(light.structure.x_alpha, -0.2);
  EXPECT_EQ(light.structure.omega_r, 0.343);
  EXPECT_EQ(light.structure.x_ea, 0.4);
  EXPECT_EQ(light.structure.y_ea, 0.0);
  EXPECT_EQ(light.flow.mach, 0.5);
  EXPECT_EQ(light.airfoil, "naca0012");
  EXPECT_EQ(light.sweep.mach.front(), 0.5);
  EXPECT_EQ(light.sweep.mach.back(), 0.95);
  const Case heavy = read_case("../cases/naca0012_heavy.toml");
  EXPECT_EQ(heavy.structure.mu_s, 100.0);
}

TEST(CaseFile, DefaultsFillWhatIsNotGiven) {
  const Case c = read_case(write("minimal.toml", kMinimal));
  EXPECT_EQ(c.flow.mach, 0.6);
  EXPECT_EQ(c.structure.mu_s, 25.0);  // an integer is accepted for a number
  EXPECT_EQ(c.structure.r_alpha, 0.539);
  EXPECT_EQ(c.level, "medium");
  EXPECT_EQ(c.mesh.points_airfoil, 193);
  EXPECT_EQ(c.solver.krylov, "tfqmr");
  ASSERT_EQ(c.sweep.mach.size(), 1u);
  EXPECT_NE(c.echo().find("mu_s = 25"), std::string::npos);
}

TEST(CaseFile, UnknownKeyNamesFileAndKey) {
  const std::string p = write("unknown.toml", std::string(kMinimal) + "r_alfa = 0.5\n");
  const std::string e = error_of(p);
  EXPECT_NE(e.find(p), std::string::npos) << e;
  EXPECT_NE(e.find("structure.r_alfa"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  const std::string e2 = error_of(write("section.toml", std::string(kMinimal) + "[struct]\nmu = 1\n"));
  EXPECT_NE(e2.find("unknown section"), std::string::npos) << e2;
}

TEST(CaseFile, WrongTypeMissingKeyMalformedMissingFile) {
  std::string e = error_of(write("type.toml", "[flow]\nmach = \"fast\"\n[structure]\nmu_s = 10\n"));
  EXPECT_NE(e.find("flow.mach"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number, got a string"), std::string::npos) << e;
  e = error_of(write("missing.toml", "[flow]\nmach = 0.5\n"));
  EXPECT_NE(e.find("structure.mu_s: required key is missing"), std::string::npos) << e;
  e = error_of(write("malformed.toml", "[flow\nmach = 0.5\n"));
  EXPECT_NE(e.find("malformed TOML"), std::string::npos) << e;
  EXPECT_NE(e.find("line 1"), std::string::npos) << e;
  e = error_of("/nonexistent/case.toml");
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
}

TEST(CaseFile, ImpossibleValuesNameTheKey) {
  auto err = [&](const std::string& extra_flow, const std::string& extra_struct) {
    return error_of(write("bad.toml", "[flow]\nmach = 0.5\n" + extra_flow + "[structure]\nmu_s = 10\n" + extra_struct));
  };
  EXPECT_NE(err("", "r_alpha = 0\n").find("structure.r_alpha"), std::string::npos);
  EXPECT_NE(error_of(write("neg.toml", "[flow]\nmach = 0.5\n[structure]\nmu_s = -3\n")).find("structure.mu_s"),
            std::string::npos);
  EXPECT_NE(err("gamma = 0.9\n", "").find("flow.gamma"), std::string::npos);
  EXPECT_NE(err("", "[mesh]\nlevel = \"huge\"\n").find("unknown grid level 'huge'"), std::string::npos);
  EXPECT_NE(err("", "[sweep]\nmach = [0.6, 0.5]\n").find("sweep.mach"), std::string::npos);
  EXPECT_NE(err("", "[solver]\nkrylov = \"bicg\"\n").find("solver.krylov"), std::string::npos);
}

TEST(MachList, RangesListsAndErrors) {
  const auto r = parse_mach_list("0.5:0.95:0.05");
  ASSERT_EQ(r.size(), 10u);
  EXPECT_DOUBLE_EQ(r[0], 0.5);
  EXPECT_DOUBLE_EQ(r[9], 0.95);
  EXPECT_EQ(parse_mach_list("0.8,0.81,0.82").size(), 3u);
  EXPECT_EQ(parse_mach_list("0.7").size(), 1u);
  EXPECT_THROW(parse_mach_list(""), Error);
  EXPECT_THROW(parse_mach_list("0.8,0.7"), Error);
  EXPECT_THROW(parse_mach_list("0.5:1.2:0.1"), Error);
  EXPECT_THROW(parse_mach_list("0.5:0.9"), Error);
  EXPECT_THROW(parse_mach_list("0.5,abc"), Error);
  EXPECT_THROW(parse_mach_list("0,0.5"), Error);
}
