#include "blocks/airfoil.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "blocks/error.hpp"

namespace hopf {
namespace {

// Natural cubic spline through (t_k, v_k); evaluation by the standard tridiagonal second derivatives.
struct Spline {
  std::vector<double> t, v, m;
  Spline(std::vector<double> t_, std::vector<double> v_) : t(std::move(t_)), v(std::move(v_)) {
    const size_t n = t.size();
    m.assign(n, 0.0);
    if (n < 3) return;
    std::vector<double> c(n, 0.0), d(n, 0.0);
    for (size_t k = 1; k + 1 < n; ++k) {
      const double h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k];
      const double rhs = 6.0 * ((v[k + 1] - v[k]) / h1 - (v[k] - v[k - 1]) / h0);
      const double diag = 2.0 * (h0 + h1) - h0 * c[k - 1];
      c[k] = h1 / diag;
      d[k] = (rhs - h0 * d[k - 1]) / diag;
    }
    for (size_t k = n - 2; k >= 1; --k) m[k] = d[k] - c[k] * m[k + 1];
  }
  double operator()(double x) const {
    size_t k = std::upper_bound(t.begin(), t.end(), x) - t.begin();
    k = std::clamp<size_t>(k, 1, t.size() - 1);
    const double h = t[k] - t[k - 1], a = (t[k] - x) / h, b = (x - t[k - 1]) / h;
    return a * v[k - 1] + b * v[k] + ((a * a * a - a) * m[k - 1] + (b * b * b - b) * m[k]) * h * h / 6.0;
  }
};

// A coordinate file's sides (indices into pts, each from the leading edge to the trailing edge, the upper
// first) checked before they are splined: no point twice, x rising along each side, the sides not crossing,
// a trailing-edge gap that closing at its mean point does not distort. Tolerances in chords.
constexpr double kRepeatTol = 1e-9, kBackTol = 1e-4, kCrossTol = 1e-6, kGapTol = 0.01;

void check_coordinates(const std::string& path, const std::vector<Vec2>& pts, const std::vector<int>& line_of,
                       const std::vector<size_t>& up, const std::vector<size_t>& lo) {
  const auto at = [&](size_t k) {
    std::ostringstream m;
    m << "airfoil file '" << path << "': line " << line_of[k] << " (" << pts[k][0] << ", " << pts[k][1] << "): ";
    return m.str();
  };
  double xmin = pts[0][0], xmax = pts[0][0];
  for (const Vec2& p : pts) xmin = std::min(xmin, p[0]), xmax = std::max(xmax, p[0]);
  const double L = xmax - xmin;
  if (!(L > 0)) throw InputError("airfoil file '" + path + "': zero chord");
  if (up.size() < 3 || lo.size() < 3) throw InputError("airfoil file '" + path + "': fewer than 3 points on a surface");
  for (const std::vector<size_t>* side : {&up, &lo}) {
    const char* name = side == &up ? "upper" : "lower";
    for (size_t j = 1; j < side->size(); ++j) {
      const Vec2 &a = pts[(*side)[j - 1]], &b = pts[(*side)[j]];
      if (std::hypot(b[0] - a[0], b[1] - a[1]) <= kRepeatTol * L)
        throw InputError(at((*side)[j]) + "the point of line " + std::to_string(line_of[(*side)[j - 1]]) + " again (a repeated point)");
      if (b[0] < a[0] - kBackTol * L)
        throw InputError(at((*side)[j]) + "x falls back from " + std::to_string(a[0]) + " along the " + name +
                         " surface: the points must run from the trailing edge round the leading edge and back (Selig) "
                         "or from the leading edge to the trailing edge on each surface (Lednicer)");
    }
    if (pts[side->back()][0] < xmax - kGapTol * L)
      throw InputError(at(side->back()) + "the " + std::string(name) + " surface ends short of the trailing edge (x = " +
                       std::to_string(xmax) + ")");
  }
  const Vec2 &tu = pts[up.back()], &tl = pts[lo.back()];
  const double gap = std::hypot(tu[0] - tl[0], tu[1] - tl[1]) / L;
  if (gap > kGapTol)
    throw InputError(at(lo.back()) + "a trailing-edge gap of " + std::to_string(gap) + " chord to line " +
                     std::to_string(line_of[up.back()]) + ", beyond the " + std::to_string(kGapTol) +
                     " that is closed at its mean point (a blunt trailing edge is not supported)");
  for (size_t j = 1; j + 1 < lo.size(); ++j) {  // each lower point against the upper surface at its x
    const Vec2& q = pts[lo[j]];
    if (q[0] < xmin + 0.01 * L || q[0] > xmax - 0.01 * L) continue;
    for (size_t i = 1; i < up.size(); ++i) {
      const Vec2 &a = pts[up[i - 1]], &b = pts[up[i]];
      if (!(a[0] <= q[0] && q[0] <= b[0]) || b[0] <= a[0]) continue;
      const double y_up = a[1] + (b[1] - a[1]) * (q[0] - a[0]) / (b[0] - a[0]);
      if (q[1] > y_up + kCrossTol * L)
        throw InputError(at(lo[j]) + "the surfaces cross: this lower-surface point lies " + std::to_string((q[1] - y_up) / L) +
                         " chord above the upper surface");
      break;
    }
  }
}

}  // namespace

Airfoil::Side Airfoil::make_side(std::vector<Vec2> pts) {
  Side c;
  double s = 0.0;
  for (size_t k = 0; k < pts.size(); ++k) {
    if (k > 0) s += std::hypot(pts[k][0] - pts[k - 1][0], pts[k][1] - pts[k - 1][1]);
    c.s.push_back(s);
    c.x.push_back(pts[k][0]);
    c.y.push_back(pts[k][1]);
  }
  return c;
}

Airfoil Airfoil::naca4(const std::string& name) {
  std::string digits;
  for (char ch : name)
    if (std::isdigit(static_cast<unsigned char>(ch))) digits += ch;
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  if (lower.rfind("naca", 0) != 0 || digits.size() != 4)
    throw InputError("airfoil '" + name + "': expected a NACA 4-digit name such as naca0012");
  const double m = (digits[0] - '0') / 100.0, p = (digits[1] - '0') / 10.0;
  const double t = std::stoi(digits.substr(2)) / 100.0;
  if (t <= 0.0) throw InputError("airfoil '" + name + "': thickness must be positive");
  if (m > 0.0 && p <= 0.0) throw InputError("airfoil '" + name + "': cambered section needs a camber position");
  // Dense cosine-spaced sampling; the arc-length parametrisation interpolates it linearly, which on
  // 8001 cosine points is accurate to about 1e-9 chord.
  const int n = 8001;
  std::vector<Vec2> up, lo;
  for (int k = 0; k < n; ++k) {
    const double beta = M_PI * k / (n - 1), x = 0.5 * (1.0 - std::cos(beta));
    const double yt = 5.0 * t *
        (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
    double yc = 0.0, dyc = 0.0;
    if (m > 0.0) {
      if (x < p) {
        yc = m / (p * p) * (2 * p * x - x * x);
        dyc = 2 * m / (p * p) * (p - x);
      } else {
        yc = m / ((1 - p) * (1 - p)) * ((1 - 2 * p) + 2 * p * x - x * x);
        dyc = 2 * m / ((1 - p) * (1 - p)) * (p - x);
      }
    }
    const double th = std::atan(dyc);
    up.push_back({x - yt * std::sin(th), yc + yt * std::cos(th)});
    lo.push_back({x + yt * std::sin(th), yc - yt * std::cos(th)});
  }
  Airfoil a;
  a.name_ = lower;
  a.upper_ = make_side(up);
  a.lower_ = make_side(lo);
  return a;
}

Airfoil Airfoil::from_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("airfoil file '" + path + "': cannot open it");
  std::vector<Vec2> pts;
  std::vector<int> line_of;  // the file's line of each point, for the errors
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream ls(line);
    double x, y;
    std::string rest;
    if ((ls >> x >> y) && !(ls >> rest)) {
      if (!std::isfinite(x) || !std::isfinite(y)) throw InputError("airfoil file '" + path + "': line " + std::to_string(n) + ": not a finite point");
      pts.push_back({x, y});
      line_of.push_back(n);
    }
  }
  if (pts.size() < 10) throw InputError("airfoil file '" + path + "': fewer than 10 coordinate lines");
  // Split at the leading edge (smallest x). Selig: one loop TE->LE->TE. Lednicer: two runs LE->TE.
  std::vector<size_t> up, lo;  // indices into pts, each side from the leading edge to the trailing edge
  const size_t le = std::min_element(pts.begin(), pts.end(), [](auto& a, auto& b) { return a[0] < b[0]; }) -
                    pts.begin();
  const double x_le = pts[le][0], x_te = std::max_element(pts.begin(), pts.end(), [](auto& a, auto& b) { return a[0] < b[0]; })->at(0);
  const bool selig = pts.front()[0] > 0.5 * (x_le + x_te);  // starts at the trailing edge
  if (selig && !(pts.back()[0] > 0.5 * (x_le + x_te)))
    throw InputError("airfoil file '" + path + "': line " + std::to_string(line_of.back()) + ": the points end at x = " +
                     std::to_string(pts.back()[0]) + ", short of the trailing edge (x = " + std::to_string(x_te) +
                     "): they must run from the trailing edge round the leading edge and back");
  if (selig && le > 0 && le + 1 < pts.size()) {
    for (size_t k = le + 1; k-- > 0;) up.push_back(k);
    for (size_t k = le; k < pts.size(); ++k) lo.push_back(k);
  } else {
    size_t split = 1;
    while (split < pts.size() && pts[split][0] >= pts[split - 1][0]) ++split;
    if (split >= pts.size()) throw InputError("airfoil file '" + path + "': cannot find the leading edge");
    for (size_t k = 0; k < pts.size(); ++k) (k < split ? up : lo).push_back(k);
  }
  auto mean_y = [&](const std::vector<size_t>& c) {
    double m = 0;
    for (size_t k : c) m += pts[k][1];
    return m / c.size();
  };
  if (mean_y(up) < mean_y(lo)) std::swap(up, lo);  // the side with the larger mean y is the upper
  check_coordinates(path, pts, line_of, up, lo);
  const double x0 = pts[up.front()][0], chord = std::max(pts[up.back()][0], pts[lo.back()][0]) - x0;
  if (chord <= 0.0) throw InputError("airfoil file '" + path + "': zero chord");
  // Scale to unit chord with the LE at the origin; close the trailing edge at its mean point.
  const double y0 = pts[up.front()][1];
  auto norm = [&](const std::vector<size_t>& side) {
    std::vector<Vec2> c;
    for (size_t k : side) c.push_back({(pts[k][0] - x0) / chord, (pts[k][1] - y0) / chord});
    return c;
  };
  std::vector<Vec2> upper = norm(up), lower = norm(lo);
  const Vec2 te = {1.0, 0.5 * (upper.back()[1] + lower.back()[1])};
  upper.back() = te;
  lower.back() = te;
  // One cubic spline in chord-length parameter through the whole loop (TE upper -> LE -> TE lower), so the
  // nose is smooth: splining each side on its own would leave a corner at the leading edge wherever the
  // file's first stations lie a leading-edge radius or more from it (NACA 64A010: x = 0.005, radius 0.0069).
  std::vector<Vec2> loop(upper.rbegin(), upper.rend());
  loop.insert(loop.end(), lower.begin() + 1, lower.end());
  std::vector<double> t{0.0}, xs{loop[0][0]}, ys{loop[0][1]};
  double t_le = 0.0;
  for (size_t k = 1; k < loop.size(); ++k) {
    const double d = std::hypot(loop[k][0] - loop[k - 1][0], loop[k][1] - loop[k - 1][1]);
    if (k + 1 == upper.size()) t_le = t.back() + d;
    if (d <= 0.0) continue;
    t.push_back(t.back() + d);
    xs.push_back(loop[k][0]);
    ys.push_back(loop[k][1]);
  }
  const Spline sx(t, xs), sy(t, ys);
  // Each side resampled densely from the leading edge, clustered at both of its ends.
  auto side = [&](double t_end) {
    std::vector<Vec2> out;
    const int n = 4001;
    for (int k = 0; k < n; ++k) {
      const double tt = t_le + (t_end - t_le) * 0.5 * (1.0 - std::cos(M_PI * k / (n - 1)));
      out.push_back({sx(tt), sy(tt)});
    }
    return out;
  };
  Airfoil a;
  a.name_ = path;
  a.upper_ = make_side(side(0.0));
  a.lower_ = make_side(side(t.back()));
  return a;
}

double Airfoil::length(int side) const { return (side > 0 ? upper_ : lower_).s.back(); }

Vec2 Airfoil::interp(const Side& c, double s) const {
  s = std::clamp(s, 0.0, c.s.back());
  size_t k = std::upper_bound(c.s.begin(), c.s.end(), s) - c.s.begin();
  k = std::clamp<size_t>(k, 1, c.s.size() - 1);
  const double w = (s - c.s[k - 1]) / (c.s[k] - c.s[k - 1]);
  return {c.x[k - 1] + w * (c.x[k] - c.x[k - 1]), c.y[k - 1] + w * (c.y[k] - c.y[k - 1])};
}

Vec2 Airfoil::at(int side, double s) const { return interp(side > 0 ? upper_ : lower_, s); }

}  // namespace hopf
