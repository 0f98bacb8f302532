// Airfoil geometry and point distributions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "blocks/airfoil.hpp"
#include "blocks/error.hpp"
#include "blocks/stretching.hpp"

using namespace hopf;

TEST(Airfoil, Naca0012ThicknessAndClosedTrailingEdge) {
  const Airfoil a = Airfoil::naca4("naca0012");
  // Maximum half-thickness 0.06 chord near x = 0.3; TE closed at (1, 0); LE at the origin.
  double ymax = 0, xmax = 0;
  for (int k = 0; k <= 2000; ++k) {
    const Vec2 p = a.at(1, a.length(1) * k / 2000.0);
    if (p[1] > ymax) ymax = p[1], xmax = p[0];
  }
  EXPECT_NEAR(ymax, 0.06, 2e-4);
  EXPECT_NEAR(xmax, 0.30, 0.01);
  const Vec2 te = a.at(1, a.length(1)), le = a.at(-1, 0.0);
  EXPECT_NEAR(te[0], 1.0, 1e-12);
  EXPECT_NEAR(te[1], 0.0, 1e-12);
  EXPECT_NEAR(le[0], 0.0, 1e-12);
  // Half the perimeter, integrated here independently on 200001 cosine-spaced points of the formula.
  double half = 0, px = 0, py = 0;
  for (int k = 0; k <= 200000; ++k) {
    const double x = 0.5 * (1 - std::cos(M_PI * k / 200000));
    const double y = 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                            0.1036 * x * x * x * x);
    if (k) half += std::hypot(x - px, y - py);
    px = x, py = y;
  }
  EXPECT_NEAR(a.length(1), half, 1e-7);
  EXPECT_NEAR(a.length(1), 1.0198, 5e-4);  // NACA0012's perimeter is about 2.04 chords
  EXPECT_NEAR(a.length(1), a.length(-1), 1e-12);
  // Lower surface mirrors the upper.
  const Vec2 u = a.at(1, 0.4), l = a.at(-1, 0.4);
  EXPECT_NEAR(u[0], l[0], 1e-12);
  EXPECT_NEAR(u[1], -l[1], 1e-12);
}

TEST(Airfoil, CamberedSectionLiesAboveSymmetricOne) {
  const Airfoil a = Airfoil::naca4("NACA2412");
  const Vec2 u = a.at(1, 0.5), l = a.at(-1, 0.5);
  EXPECT_GT(u[1] + l[1], 0.01);  // mean line raised by about 0.02 near mid-chord
}

TEST(Airfoil, BadNamesAreErrors) {
  EXPECT_THROW(Airfoil::naca4("naca00"), Error);
  EXPECT_THROW(Airfoil::naca4("clarky"), Error);
  EXPECT_THROW(Airfoil::naca4("naca0000"), Error);
  EXPECT_THROW(Airfoil::from_file("/nonexistent/foil.dat"), Error);
}

TEST(Airfoil, CoordinateFileReproducesTheSection) {
  // Write NACA0012 in Selig order (upper TE -> LE -> lower TE), 81 points, read it back.
  const Airfoil ref = Airfoil::naca4("naca0012");
  const std::string path = testing::TempDir() + "/naca0012_selig.dat";
  {
    std::ofstream f(path);
    f << "NACA 0012 test section\n";
    f.precision(12);
    for (int k = 40; k >= 0; --k) {
      const Vec2 p = ref.at(1, ref.length(1) * (1 - std::cos(M_PI * k / 40)) / 2);
      f << p[0] << " " << p[1] << "\n";
    }
    for (int k = 1; k <= 40; ++k) {
      const Vec2 p = ref.at(-1, ref.length(-1) * (1 - std::cos(M_PI * k / 40)) / 2);
      f << p[0] << " " << p[1] << "\n";
    }
  }
  const Airfoil a = Airfoil::from_file(path);
  EXPECT_NEAR(a.length(1), ref.length(1), 2e-4);
  for (double s : {0.05, 0.3, 0.7, 1.0}) {
    const Vec2 p = a.at(1, s), q = ref.at(1, s);
    EXPECT_NEAR(p[0], q[0], 1e-3) << s;
    EXPECT_NEAR(p[1], q[1], 1e-3) << s;
  }
  std::remove(path.c_str());
}

// Each kind of broken coordinate file refused with an InputError naming the file and the line of the point.
TEST(Airfoil, BrokenCoordinateFilesNameThePoint) {
  const Airfoil ref = Airfoil::naca4("naca0012");
  std::vector<Vec2> loop;  // Selig: upper TE -> LE -> lower TE, 41 points
  for (int k = 20; k >= 0; --k) loop.push_back(ref.at(1, ref.length(1) * (1 - std::cos(M_PI * k / 20)) / 2));
  for (int k = 1; k <= 20; ++k) loop.push_back(ref.at(-1, ref.length(-1) * (1 - std::cos(M_PI * k / 20)) / 2));
  const std::string path = testing::TempDir() + "/broken.dat";
  // refused(points, text): the file of these points (one header line: point k is on line k + 2) is refused with text
  auto refused = [&](std::vector<Vec2> pts, const std::string& text) {
    {
      std::ofstream f(path);
      f.precision(12);
      f << "header\n";
      for (const Vec2& p : pts) f << p[0] << " " << p[1] << "\n";
    }
    try {
      Airfoil::from_file(path);
      ADD_FAILURE() << "accepted; expected '" << text << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  {  // the good file is accepted (so each refusal below is the change's)
    std::ofstream f(path);
    f.precision(12);
    for (const Vec2& p : loop) f << p[0] << " " << p[1] << "\n";
  }
  EXPECT_NO_THROW(Airfoil::from_file(path));
  std::vector<Vec2> p = loop;
  p.insert(p.begin() + 10, p[10]);
  refused(p, "line 12 (");                        // point 11 repeated: lines 12 and 13
  refused(p, "the point of line 13 again (a repeated point)");
  p = loop;
  std::swap(p[5], p[7]);                          // upper surface out of order
  refused(p, "x falls back");
  p = loop;
  p[30][1] = 0.2;                                 // a lower point above the upper surface
  refused(p, "line 32 (");
  refused(p, "the surfaces cross");
  p = loop;
  p.front()[1] += 0.03, p.back()[1] -= 0.03;      // a blunt trailing edge, 6% of the chord
  refused(p, "trailing-edge gap of 0.06");
  p = loop;
  p.resize(30);                                   // the lower surface stops at mid-chord
  refused(p, "short of the trailing edge");
  p.resize(8);
  refused(p, "fewer than 10 coordinate lines");
  std::remove(path.c_str());
}

TEST(Airfoil, SparseCoordinateFileKeepsASmoothNose) {
  // NACA0012 written at the 26 x stations a side of NACA Report 903's tables (the NACA 64A010 file's):
  // the first station lies at x = 0.005, a third of the leading-edge radius (1.1019 t^2 = 0.0159) away.
  // The section read back must keep a round nose: a vertical tangent at the leading edge, the radius
  // there near the formula's, and the surface near the nose on the formula's curve.
  const double xs[] = {0.0,  0.005, 0.0075, 0.0125, 0.025, 0.05, 0.075, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35,
                       0.4,  0.45,  0.5,    0.55,   0.6,   0.65, 0.7,   0.75, 0.8, 0.85, 0.9, 0.95, 1.0};
  auto y = [](double x) {
    return 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
  };
  const std::string path = testing::TempDir() + "/naca0012_report903.dat";
  {
    std::ofstream f(path);
    f.precision(12);
    for (int k = 25; k >= 0; --k) f << xs[k] << " " << y(xs[k]) << "\n";
    for (int k = 1; k <= 25; ++k) f << xs[k] << " " << -y(xs[k]) << "\n";
  }
  const Airfoil a = Airfoil::from_file(path);
  std::remove(path.c_str());
  const Vec2 le = a.at(1, 0.0), u = a.at(1, 1e-4), l = a.at(-1, 1e-4);
  EXPECT_NEAR(le[0], 0.0, 1e-12);
  EXPECT_NEAR(le[1], 0.0, 1e-12);
  // Tangent at the nose: within 2 degrees of vertical on both sides.
  EXPECT_LT(std::abs(std::atan2(u[0] - le[0], u[1] - le[1])), 2.0 * M_PI / 180) << u[0] << " " << u[1];
  EXPECT_LT(std::abs(std::atan2(l[0] - le[0], le[1] - l[1])), 2.0 * M_PI / 180) << l[0] << " " << l[1];
  // Radius of the circle through the nose and the points 0.002 along each side: within 25% of the formula's.
  const Vec2 p = a.at(1, 0.002), q = a.at(-1, 0.002);
  const double half_chord = 0.5 * std::hypot(p[0] - q[0], p[1] - q[1]), sag = 0.5 * (p[0] + q[0]) - le[0];
  const double radius = (half_chord * half_chord + sag * sag) / (2 * sag);
  EXPECT_NEAR(radius, 1.1019 * 0.12 * 0.12, 0.25 * 1.1019 * 0.12 * 0.12);
  // Near the nose the surface lies on the formula's curve.
  for (double x : {0.001, 0.0025, 0.004, 0.01}) {
    double lo_s = 0, hi_s = 0.1;  // bisect for the upper-surface point at this x
    for (int it = 0; it < 60; ++it) (a.at(1, 0.5 * (lo_s + hi_s))[0] < x ? lo_s : hi_s) = 0.5 * (lo_s + hi_s);
    EXPECT_NEAR(a.at(1, lo_s)[1], y(x), 0.05 * y(x)) << x;
  }
}

TEST(Stretching, GeometricHitsFirstSpacingAndLength) {
  const auto x = geometric_distribution(64, 0.01, 15.0);
  ASSERT_EQ(x.size(), 65u);
  EXPECT_NEAR(x[1] - x[0], 0.01, 1e-9);
  EXPECT_NEAR(x.back(), 15.0, 1e-12);
  const double r = (x[2] - x[1]) / (x[1] - x[0]);
  for (int k = 2; k < 64; ++k) EXPECT_NEAR((x[k + 1] - x[k]) / (x[k] - x[k - 1]), r, 1e-9);
}

TEST(Stretching, TwoSidedHitsBothEndSpacings) {
  for (auto [d0, d1] : {std::pair{0.003, 0.008}, std::pair{0.02, 0.001}, std::pair{0.015, 0.012}}) {
    const auto s = two_sided_distribution(96, d0, d1, 1.0165);
    EXPECT_NEAR(s[1] - s[0], d0, 1e-6 * d0 + 1e-12);
    EXPECT_NEAR(s[96] - s[95], d1, 1e-6 * d1 + 1e-12);
    for (int k = 1; k <= 96; ++k) EXPECT_GT(s[k], s[k - 1]);
    EXPECT_NEAR(s.back(), 1.0165, 1e-12);
  }
}
