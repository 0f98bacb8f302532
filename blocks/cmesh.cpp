#include "blocks/cmesh.hpp"

#include <cmath>

#include "blocks/error.hpp"
#include "blocks/stretching.hpp"

namespace hopf {

const char* const kLevelNames = "vcoarse, coarse, medium, fine, xfine, xxfine";

int level_stride(const std::string& level) {
  if (level == "fine" || level == "xfine" || level == "xxfine") return 1;
  if (level == "medium") return 2;
  if (level == "coarse") return 4;
  if (level == "vcoarse") return 8;
  throw InputError("unknown grid level '" + level + "' (allowed: " + kLevelNames + ")");
}

MeshParams refined(const MeshParams& p) {
  MeshParams r = p;
  r.points_airfoil = 2 * (p.points_airfoil - 1) + 1;
  r.points_wake = 2 * (p.points_wake - 1) + 1;
  r.points_normal = 2 * (p.points_normal - 1) + 1;
  r.wall_spacing = 0.5 * p.wall_spacing;
  r.le_spacing = 0.5 * p.le_spacing;
  r.te_spacing = 0.5 * p.te_spacing;
  return r;
}

namespace {

Vec2 operator-(Vec2 a, Vec2 b) { return {a[0] - b[0], a[1] - b[1]}; }
double norm(Vec2 a) { return std::hypot(a[0], a[1]); }
Vec2 unit(Vec2 a) {
  const double n = norm(a);
  return {a[0] / n, a[1] / n};
}

// One grid line from the wall (or wake cut) point p0 with unit normal n0 to the far-field point p1
// with unit normal n1: a cubic Hermite curve (orthogonal at both ends), then re-spaced by arc length
// with the first spacing d0 and geometric growth.
std::vector<Vec2> normal_line(Vec2 p0, Vec2 n0, Vec2 p1, Vec2 n1, int n, double d0) {
  const double L = norm(p1 - p0), c0 = std::min(0.6 * L, 2.0), c1 = 0.3 * L;
  auto curve = [&](double t) -> Vec2 {
    const double h00 = 2 * t * t * t - 3 * t * t + 1, h01 = 1 - h00;
    const double h10 = t * t * t - 2 * t * t + t, h11 = t * t * t - t * t;
    return {h00 * p0[0] + h01 * p1[0] + h10 * c0 * n0[0] + h11 * c1 * n1[0],
            h00 * p0[1] + h01 * p1[1] + h10 * c0 * n0[1] + h11 * c1 * n1[1]};
  };
  const int m = 4000;
  std::vector<Vec2> q(m + 1);
  std::vector<double> s(m + 1, 0.0);
  for (int k = 0; k <= m; ++k) {
    // cluster the samples at the wall, where the grid spacing is finest
    const double t = std::pow(double(k) / m, 2.0);
    q[k] = curve(t);
    if (k) s[k] = s[k - 1] + norm(q[k] - q[k - 1]);
  }
  const std::vector<double> target = geometric_distribution(n - 1, d0, s[m]);
  std::vector<Vec2> out(n);
  int k = 1;
  for (int j = 0; j < n; ++j) {
    while (k < m && s[k] < target[j]) ++k;
    const double w = (target[j] - s[k - 1]) / (s[k] - s[k - 1]);
    out[j] = {q[k - 1][0] + w * (q[k][0] - q[k - 1][0]), q[k - 1][1] + w * (q[k][1] - q[k - 1][1])};
  }
  out[0] = p0;
  out[n - 1] = p1;
  return out;
}

void check(const MeshParams& p) {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("mesh: " + what);
  };
  need(p.points_airfoil >= 17 && (p.points_airfoil - 1) % 16 == 0, "points_airfoil must be 16k + 1 (e.g. 193)");
  need(p.points_wake >= 9 && (p.points_wake - 1) % 8 == 0, "points_wake must be 8k + 1 (e.g. 33)");
  need(p.points_normal >= 9 && (p.points_normal - 1) % 8 == 0, "points_normal must be 8k + 1 (e.g. 65)");
  need(p.farfield_radius > 2.0, "farfield_radius must exceed 2 chords");
  need(p.wake_length > 1.0, "wake_length must exceed 1 chord");
  need(p.wall_spacing > 0.0 && p.wall_spacing < 0.1 * p.farfield_radius, "wall_spacing out of range");
  need(p.le_spacing > 0.0 && p.te_spacing > 0.0 && p.le_spacing + p.te_spacing < 0.5,
       "le_spacing and te_spacing must be positive and small");
}

}  // namespace

std::vector<Block> make_cmesh(const Airfoil& af, const MeshParams& p) {
  check(p);
  const int nw = p.points_wake - 1, na = p.points_airfoil - 1, half = na / 2;
  const int ni = 2 * nw + na + 1, nj = p.points_normal;
  const double R = p.farfield_radius;

  // Inner boundary of the C (j = 0), global i = 0 .. ni-1, and the far-field boundary (j = nj-1).
  std::vector<Vec2> inner(ni), outer(ni), n_out(ni);
  const std::vector<double> wake = geometric_distribution(nw, p.te_spacing, p.wake_length);
  for (int k = 0; k <= nw; ++k) {
    // far-field points: half the wake clustering, half uniform, so far-field cells stay moderate
    const double xo = 1.0 + 0.5 * (wake[k] + p.wake_length * k / nw);
    inner[nw - k] = {1.0 + wake[k], 0.0};
    inner[ni - 1 - nw + k] = {1.0 + wake[k], 0.0};
    outer[nw - k] = {xo, -R};
    outer[ni - 1 - nw + k] = {xo, R};
    n_out[nw - k] = {0.0, -1.0};
    n_out[ni - 1 - nw + k] = {0.0, 1.0};
  }
  for (int side : {-1, 1}) {
    const std::vector<double> s = two_sided_distribution(half, p.le_spacing, p.te_spacing, af.length(side));
    for (int k = 0; k <= half; ++k) inner[nw + half + side * k] = af.at(side, s[k]);
  }
  inner[nw] = inner[nw + na] = {1.0, 0.0};  // closed trailing edge, on the wake cut
  // Far field round the airfoil: a half-ellipse about the trailing edge, points placed by a blend of
  // the airfoil's arc-length fraction and a uniform fraction.
  std::vector<double> arc(na + 1, 0.0);
  for (int k = 1; k <= na; ++k) arc[k] = arc[k - 1] + norm(inner[nw + k] - inner[nw + k - 1]);
  for (int k = 0; k <= na; ++k) {
    const double phi = 0.5 * arc[k] / arc[na] + 0.5 * double(k) / na;
    const double th = -0.5 * M_PI - M_PI * phi;
    // half-ellipse about the trailing edge: R above and below, R + 1 ahead (so R from the leading edge)
    outer[nw + k] = {1.0 + (R + 1.0) * std::cos(th), R * std::sin(th)};
    n_out[nw + k] = unit({std::cos(th) / (R + 1.0), std::sin(th) / R});
  }
  outer[nw + half][1] = 0.0;  // exact symmetry of the leading-edge line

  Block c(ni, nj);
  for (int i = 0; i < ni; ++i) {
    // wall normal from the neighbouring points: tangent t along i, normal (-t_y, t_x) points outward
    Vec2 n0;
    const Vec2 vertical = {0.0, i < nw + half ? -1.0 : 1.0};
    if (i <= nw || i >= nw + na) n0 = vertical;
    else {
      // the wall normal, turned towards the vertical close to the sharp trailing edge so that the
      // lines leaving the airfoil there do not cross the wake lines
      const Vec2 t = inner[i + 1] - inner[i - 1], nw_ = unit({-t[1], t[0]});
      const double d_te = std::min(arc[i - nw], arc[na] - arc[i - nw]), w = std::exp(-d_te / 0.15);
      n0 = unit({(1 - w) * nw_[0] + w * vertical[0], (1 - w) * nw_[1] + w * vertical[1]});
    }
    const std::vector<Vec2> line = normal_line(inner[i], n0, outer[i], n_out[i], nj, p.wall_spacing);
    for (int j = 0; j < nj; ++j) {
      c.X(i, j) = line[j][0];
      c.Y(i, j) = line[j][1];
    }
  }
  // Symmetric sections get an exactly mirror-symmetric grid (upper = mirror of lower).
  bool symmetric = true;
  for (int k = 0; k <= half && symmetric; ++k)
    symmetric = std::abs(inner[nw + half + k][1] + inner[nw + half - k][1]) < 1e-12 &&
                std::abs(inner[nw + half + k][0] - inner[nw + half - k][0]) < 1e-12;
  if (symmetric)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni / 2; ++i) {
        c.X(ni - 1 - i, j) = c.X(i, j);
        c.Y(ni - 1 - i, j) = -c.Y(i, j);
      }
  if (symmetric)
    for (int j = 0; j < nj; ++j) c.Y(ni / 2, j) = 0.0;

  // The three blocks: lower wake [0, nw], airfoil [nw, nw + na], upper wake [nw + na, ni - 1].
  auto cut = [&](int i0, int i1) {
    Block b(i1 - i0 + 1, nj);
    for (int j = 0; j < nj; ++j)
      for (int i = i0; i <= i1; ++i) {
        b.X(i - i0, j) = c.X(i, j);
        b.Y(i - i0, j) = c.Y(i, j);
      }
    return b;
  };
  return {cut(0, nw), cut(nw, nw + na), cut(nw + na, ni - 1)};
}

std::vector<Block> coarsen(const std::vector<Block>& fine, int stride) {
  std::vector<Block> out;
  for (const Block& b : fine) out.push_back(b.coarsened(stride));
  return out;
}

}  // namespace hopf
