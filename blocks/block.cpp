#include "blocks/block.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "blocks/error.hpp"

namespace hopf {

const char* face_name(Face f) {
  static const char* names[] = {"imin", "imax", "jmin", "jmax"};
  return names[int(f)];
}

Block Block::coarsened(int k) const {
  if (k < 1 || (ni - 1) % k || (nj - 1) % k)
    throw InputError("cannot coarsen a " + std::to_string(ni) + " x " + std::to_string(nj) + " block by " +
                std::to_string(k) + ": point counts must be k*m + 1");
  Block b((ni - 1) / k + 1, (nj - 1) / k + 1);
  for (int j = 0; j < b.nj; ++j)
    for (int i = 0; i < b.ni; ++i) {
      b.X(i, j) = X(i * k, j * k);
      b.Y(i, j) = Y(i * k, j * k);
    }
  return b;
}

double Block::cell_area(int i, int j) const {
  // Half the cross product of the diagonals.
  const double ax = X(i + 1, j + 1) - X(i, j), ay = Y(i + 1, j + 1) - Y(i, j);
  const double bx = X(i, j + 1) - X(i + 1, j), by = Y(i, j + 1) - Y(i + 1, j);
  return 0.5 * (ax * by - ay * bx);
}

double Block::cell_min_corner_jacobian(int i, int j) const {
  const Vec2 c[4] = {point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)};
  double m = std::numeric_limits<double>::max();
  for (int k = 0; k < 4; ++k) {
    const Vec2 &p = c[k], &n = c[(k + 1) % 4], &q = c[(k + 3) % 4];
    m = std::min(m, (n[0] - p[0]) * (q[1] - p[1]) - (n[1] - p[1]) * (q[0] - p[0]));
  }
  return m;
}

double Block::cell_aspect_ratio(int i, int j) const {
  const double li = 0.5 * (std::hypot(X(i + 1, j) - X(i, j), Y(i + 1, j) - Y(i, j)) +
                           std::hypot(X(i + 1, j + 1) - X(i, j + 1), Y(i + 1, j + 1) - Y(i, j + 1)));
  const double lj = 0.5 * (std::hypot(X(i, j + 1) - X(i, j), Y(i, j + 1) - Y(i, j)) +
                           std::hypot(X(i + 1, j + 1) - X(i + 1, j), Y(i + 1, j + 1) - Y(i + 1, j)));
  return std::max(li, lj) / std::min(li, lj);
}

Vec2 Block::cell_centroid(int i, int j) const {
  return {0.25 * (X(i, j) + X(i + 1, j) + X(i + 1, j + 1) + X(i, j + 1)),
          0.25 * (Y(i, j) + Y(i + 1, j) + Y(i + 1, j + 1) + Y(i, j + 1))};
}

int Block::face_cells(Face f) const { return (f == Face::imin || f == Face::imax) ? ncj() : nci(); }

Vec2 Block::face_point(Face f, int k) const {
  switch (f) {
    case Face::imin: return point(0, k);
    case Face::imax: return point(ni - 1, k);
    case Face::jmin: return point(k, 0);
    default: return point(k, nj - 1);
  }
}

GridQuality grid_quality(const std::vector<Block>& blocks) {
  GridQuality q;
  q.min_cell_area = q.min_corner_jacobian = std::numeric_limits<double>::max();
  for (const Block& b : blocks)
    for (int j = 0; j < b.ncj(); ++j)
      for (int i = 0; i < b.nci(); ++i) {
        const double a = b.cell_area(i, j), c = b.cell_min_corner_jacobian(i, j);
        q.min_cell_area = std::min(q.min_cell_area, a);
        q.min_corner_jacobian = std::min(q.min_corner_jacobian, c);
        q.max_aspect_ratio = std::max(q.max_aspect_ratio, b.cell_aspect_ratio(i, j));
        if (a <= 0.0 || c <= 0.0) ++q.negative_cells;
      }
  return q;
}

}  // namespace hopf
