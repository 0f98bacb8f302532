// Case files: the shipped cases read; unknown keys, wrong types, missing keys, malformed TOML and
// impossible values are errors naming the file and the key; Mach lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "blocks/airfoil.hpp"
#include "blocks/error.hpp"
#include "io/case_file.hpp"
#include "io/grid_setup.hpp"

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

TEST(CaseFile, ShippedIsogaiCaseHoldsItsBenchmarkData) {
  // Isogai's case A in DESIGN.md's convention: a = -2 is x_ea = (1 + a) / 2 = -0.5 chord; the centre of mass
  // 1.8 semichords aft of the elastic axis is x_alpha = -1.8; r_alpha^2 = 3.48; the section from its file.
  const Case c = read_case("../cases/isogai_a.toml");
  EXPECT_EQ(c.structure.mu_s, 60.0);
  EXPECT_NEAR(c.structure.r_alpha * c.structure.r_alpha, 3.48, 1e-6);
  EXPECT_EQ(c.structure.x_alpha, -1.8);
  EXPECT_EQ(c.structure.x_ea, -0.5);
  EXPECT_EQ(c.structure.omega_r, 1.0);
  EXPECT_EQ(c.flow.alpha_deg, 0.0);
  const Airfoil a = Airfoil::from_file(c.coordinates);  // resolved beside the case file
  double tmax = 0;
  for (int k = 0; k <= 400; ++k) {
    const Vec2 u = a.at(1, a.length(1) * k / 400.0);
    tmax = std::max(tmax, 2 * u[1]);
  }
  EXPECT_NEAR(tmax, 0.0999, 2e-4);  // the 64A010's 10% thickness (2 x 0.04995 at x = 0.4)
  EXPECT_EQ(a.at(1, a.length(1))[1], 0.0);  // the 0.042% trailing edge closed at its mean point
}

TEST(CaseFile, DefaultsFillWhatIsNotGiven) {
  const Case c = read_case(write("minimal.toml", kMinimal));
  EXPECT_EQ(c.flow.mach, 0.6);
  EXPECT_EQ(c.structure.mu_s, 25.0);  // an integer is accepted for a number
  EXPECT_EQ(c.structure.r_alpha, 0.539);
  EXPECT_EQ(c.level, "medium");
  EXPECT_EQ(c.mesh.points_airfoil, 193);
  EXPECT_EQ(c.solver.krylov, KrylovMethod::tfqmr);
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

// Fuzz: many mutations of the shipped case files (characters deleted, inserted, replaced; lines
// dropped, repeated, swapped; numbers made extreme; the file cut short). Each either reads as a case
// that passes check_case, or throws hopf::Error naming the file: never another exception or a crash.
TEST(CaseFile, FuzzedFilesGiveACaseOrOneErrorNamingTheFile) {
  std::string seed_text[2];
  for (int k = 0; k < 2; ++k) {
    std::ifstream in(k == 0 ? "../cases/naca0012_light.toml" : "../cases/naca0012_heavy.toml");
    ASSERT_TRUE(in) << "run from tests/ (ctest does)";
    seed_text[k].assign(std::istreambuf_iterator<char>(in), {});
  }
  uint64_t rng = 12345;
  auto next = [&](uint64_t n) {  // xorshift64*, reproducible on every machine
    rng ^= rng >> 12, rng ^= rng << 25, rng ^= rng >> 27;
    return (rng * 2685821657736338717ull) % n;
  };
  const std::string alphabet = "[]=\"'.,-+e0123456789 \n#abcxyz{}_\\\t\x01\xff";
  const char* extremes[] = {"1e308", "-1e308", "nan", "inf", "-inf", "0", "-0.0", "1e-320", "99999999999999999999",
                            "-1", "\"\"", "[]", "true", "1979-05-27", "{a = 1}", "0x7fffffff"};
  auto lines_of = [](const std::string& s) {
    std::vector<std::string> v;
    size_t a = 0;
    while (a < s.size()) {
      size_t b = s.find('\n', a);
      if (b == std::string::npos) b = s.size();
      v.push_back(s.substr(a, b - a));
      a = b + 1;
    }
    return v;
  };
  int valid = 0, errors = 0;
  const std::string path = testing::TempDir() + "/fuzz.toml";
  for (int n = 0; n < 3000; ++n) {
    std::string t = seed_text[n % 2];
    const int edits = 1 + int(next(3));
    for (int e = 0; e < edits && !t.empty(); ++e) {
      const size_t at = next(t.size());
      switch (next(7)) {
        case 0: t.erase(at, 1 + next(3)); break;
        case 1: t.insert(at, 1, alphabet[next(alphabet.size())]); break;
        case 2: t[at] = alphabet[next(alphabet.size())]; break;
        case 3: t.resize(at); break;
        case 4: case 5: {  // a line dropped, repeated or swapped
          std::vector<std::string> v = lines_of(t);
          const size_t i = next(v.size()), j = next(v.size());
          const uint64_t how = next(3);
          if (how == 0) v.erase(v.begin() + i);
          else if (how == 1) v.insert(v.begin() + i, v[j]);
          else std::swap(v[i], v[j]);
          t.clear();
          for (const std::string& l : v) t += l + "\n";
          break;
        }
        default: {  // a value made extreme
          const size_t eq = t.find(" = ", at);
          if (eq == std::string::npos) break;
          const size_t end = t.find('\n', eq);
          t.replace(eq + 3, (end == std::string::npos ? t.size() : end) - eq - 3, extremes[next(std::size(extremes))]);
        }
      }
    }
    std::ofstream(path, std::ios::trunc) << t;
    try {
      const Case c = read_case(path);
      EXPECT_NO_THROW(check_case(c)) << "mutant " << n << " read but is not a valid case:\n" << t;
      ++valid;
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << "mutant " << n << ": the error does not name the file: " << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << "mutant " << n << ": the error is not one line: " << what;
      ++errors;
      if (std::getenv("HOPF_FUZZ_SHOW")) std::printf("%s\n", what.c_str());
    } catch (const std::exception& e) {
      ADD_FAILURE() << "mutant " << n << " threw " << typeid(e).name() << ": " << e.what() << "\n" << t;
    }
  }
  std::printf("fuzz: %d mutants read as valid cases, %d rejected with an error\n", valid, errors);
  EXPECT_GT(valid, 100);  // harmless edits (comments, blanks, a repeated table line) must still read
  EXPECT_GT(errors, 1000);
}

TEST(CaseFile, UnknownChoiceIsAnErrorNamingTheKey) {
  for (const char* sec : {"solver", "hopf"}) {
    const std::string e = error_of(write("choice.toml", std::string(kMinimal) + "[" + sec + "]\nkrylov = \"bicgstab\"\n"));
    EXPECT_NE(e.find(std::string(sec) + ".krylov: unknown choice 'bicgstab' (allowed: tfqmr, gmres, cgs)"), std::string::npos) << e;
  }
  const std::string e = error_of(write("choice.toml", std::string(kMinimal) + "[hopf]\nproducts = \"exactly\"\n"));
  EXPECT_NE(e.find("hopf.products: unknown choice 'exactly' (allowed: exact, dual, fd)"), std::string::npos) << e;
  const Case c = read_case(write("choice.toml", std::string(kMinimal) + "[solver]\nkrylov = \"cgs\"\n[hopf]\nlhs = \"modified\"\n"));
  EXPECT_EQ(c.solver.krylov, KrylovMethod::cgs);
  EXPECT_EQ(c.hopf.lhs, HopfLhs::modified);
}

TEST(CaseFile, SequencedTakesTheBooleansOrAutoAndAutoSequencesFineGrids) {
  // hopf.sequenced: true / false as booleans (case files written before auto existed) or as names
  const auto seq = [](const std::string& v, const std::string& level = "", const std::string& flow = "") {
    Case c = read_case(write("seq.toml", "[flow]\nmach = 0.6\n" + flow + "[structure]\nmu_s = 25\n[hopf]\nsequenced = " + v + "\n"));
    if (!level.empty()) c.level = level;
    return c;
  };
  EXPECT_EQ(read_case(write("seq.toml", kMinimal)).hopf.sequenced, Sequencing::automatic);  // the default
  EXPECT_EQ(seq("true").hopf.sequenced, Sequencing::on);
  EXPECT_EQ(seq("false").hopf.sequenced, Sequencing::off);
  EXPECT_EQ(seq("\"true\"").hopf.sequenced, Sequencing::on);
  EXPECT_EQ(seq("\"auto\"").hopf.sequenced, Sequencing::automatic);
  const std::string e = error_of(write("seq.toml", std::string(kMinimal) + "[hopf]\nsequenced = \"sometimes\"\n"));
  EXPECT_NE(e.find("hopf.sequenced: unknown choice 'sometimes' (allowed: false, true, auto)"), std::string::npos) << e;
  const std::string e2 = error_of(write("seq.toml", std::string(kMinimal) + "[hopf]\nsequenced = 1\n"));
  EXPECT_NE(e2.find("hopf.sequenced"), std::string::npos) << e2;
  // auto: the grids of every 2nd, 4th point first on fine (16384 cells: 1024, 4096, 16384), at mean incidence
  // too, the case's grid alone below fine; true sequences any grid that has a coarser one
  const auto cells = [](const std::vector<std::vector<Block>>& gs) {
    std::vector<int> n;
    for (const auto& g : gs) {
      int k = 0;
      for (const Block& b : g) k += b.cells();
      n.push_back(k);
    }
    return n;
  };
  EXPECT_EQ(cells(point_grids(seq("\"auto\"", "fine"))), (std::vector<int>{1024, 4096, 16384}));
  EXPECT_EQ(cells(point_grids(seq("\"auto\"", "medium"))), (std::vector<int>{4096}));
  EXPECT_EQ(cells(point_grids(seq("\"auto\"", "fine", "alpha_deg = 1.0\n"))), (std::vector<int>{1024, 4096, 16384}));
  EXPECT_EQ(cells(point_grids(seq("false", "fine"))), (std::vector<int>{16384}));
  EXPECT_EQ(cells(point_grids(seq("true", "medium"))), (std::vector<int>{1024, 4096}));
}

TEST(CaseFile, NonFiniteNumbersAreRefusedForEveryNumericKey) {
  // every number key of every section, given nan and inf: one error naming the key
  std::istringstream table(case_keys_markdown());
  int tried = 0;
  for (std::string row; std::getline(table, row);) {
    std::vector<std::string> col;
    std::istringstream r(row);
    for (std::string c; std::getline(r, c, '|');) col.push_back(c);
    if (col.size() < 6 || col[1].find('`') == std::string::npos) continue;
    const std::string key = col[1].substr(col[1].find('`') + 1, col[1].rfind('`') - col[1].find('`') - 1);
    if (col[3].find("must") == std::string::npos) continue;  // a string, a choice, a boolean, the Mach list
    const std::string sec = key.substr(0, key.find('.')), name = key.substr(key.find('.') + 1);
    for (const char* bad : {"nan", "inf", "-inf"}) {
      std::string text = sec == "flow" || sec == "structure" ? "" : std::string(kMinimal);
      if (sec == "flow") text = "[structure]\nmu_s = 25\n[flow]\n" + (name == "mach" ? "" : std::string("mach = 0.6\n"));
      if (sec == "structure") text = "[flow]\nmach = 0.6\n[structure]\n" + (name == "mu_s" ? "" : std::string("mu_s = 25\n"));
      if (sec != "flow" && sec != "structure") text += "[" + sec + "]\n";
      text += name + " = " + bad + "\n";
      const std::string e = error_of(write("nonfinite.toml", text));
      EXPECT_NE(e.find(key), std::string::npos) << key << " = " << bad << " gave: '" << e << "'";
      ++tried;
    }
  }
  EXPECT_GT(tried, 3 * 40);
}

TEST(CaseFile, RestartFingerprintHoldsWhatChangesTheSteadyStateOrTheHopfPoint) {
  auto fingerprint = [&](const std::string& flow, const std::string& rest) {
    return restart_fingerprint(read_case(write("fp.toml", "[flow]\nmach = 0.6\n" + flow + "[structure]\nmu_s = 25\n" + rest)));
  };
  const auto f0 = fingerprint("", "");
  for (const char* flow : {"farfield_vortex = true\n", "gamma = 1.3\n"})
    EXPECT_NE(fingerprint(flow, ""), f0) << flow;
  for (const char* rest : {"r_alpha = 0.6\n", "[mesh]\nlevel = \"coarse\"\n", "[mesh]\nle_spacing = 0.003\n",
                           "[geometry]\nairfoil = \"naca0010\"\n", "[solver]\nmuscl_kappa = 0.0\n",
                           "[solver]\nlimiter_k = 4.0\n", "[hopf]\nresidual_drop = 9.0\n", "[sweep]\nmax_ubar_jump = 0.1\n"})
    EXPECT_NE(fingerprint("", rest), f0) << rest;
  // what changes neither: the Mach list (a restart extends it), the start, the partition, time marching
  for (const char* rest : {"[sweep]\nmach = [0.5, 0.6]\n", "[hopf]\nubar_start = 2.0\n", "[mesh]\nsubblocks_per_rank = 2\n",
                           "[march]\ndt = 0.25\n"})
    EXPECT_EQ(fingerprint("", rest), f0) << rest;
  EXPECT_EQ(fingerprint("", "").at("flow.farfield_vortex"), "false");
}

TEST(CaseFile, ReadmeTableIsTheParameterList) {
  // the case-file table of docs/case_keys.md (the README points to it) between its markers is exactly what
  // the parameter lists give (regenerate: build/hopf keys)
  std::ifstream in("../docs/case_keys.md");
  ASSERT_TRUE(in) << "docs/case_keys.md not found beside tests/";
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string begin = "<!-- case-keys:begin -->\n", end = "<!-- case-keys:end -->";
  const size_t a = text.find(begin), b = text.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(text.substr(a + begin.size(), b - a - begin.size()), case_keys_markdown())
      << "docs/case_keys.md's table differs from the parameter lists: put the output of 'build/hopf keys' "
         "between the case-keys markers";
}
