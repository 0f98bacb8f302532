#pragma once
// A structured block of grid points and the geometry of its quadrilateral cells.
// Points (i, j), i fastest; cell (i, j) has corners (i, j), (i+1, j), (i+1, j+1), (i, j+1), counter-
// clockwise in a right-handed block (positive area).
#include <vector>

#include "blocks/airfoil.hpp"

namespace hopf {

enum class Face { imin = 0, imax = 1, jmin = 2, jmax = 3 };
const char* face_name(Face f);

struct Block {
  int ni = 0, nj = 0;  // point counts
  std::vector<double> x, y;

  Block() = default;
  Block(int ni_, int nj_) : ni(ni_), nj(nj_), x(size_t(ni_) * nj_), y(size_t(ni_) * nj_) {}
  double& X(int i, int j) { return x[size_t(j) * ni + i]; }
  double& Y(int i, int j) { return y[size_t(j) * ni + i]; }
  double X(int i, int j) const { return x[size_t(j) * ni + i]; }
  double Y(int i, int j) const { return y[size_t(j) * ni + i]; }
  Vec2 point(int i, int j) const { return {X(i, j), Y(i, j)}; }

  int nci() const { return ni - 1; }  // cell counts
  int ncj() const { return nj - 1; }
  int cells() const { return nci() * ncj(); }

  // Every k-th point in each direction (the grid levels); (ni - 1) and (nj - 1) must divide by k.
  Block coarsened(int k) const;

  double cell_area(int i, int j) const;             // signed
  double cell_min_corner_jacobian(int i, int j) const;  // < 0 for a folded (non-convex) cell
  double cell_aspect_ratio(int i, int j) const;     // longer over shorter mean side length
  Vec2 cell_centroid(int i, int j) const;           // mean of the 4 corners

  // Faces: face_cells(f) cell edges along the face, face_point(f, k) for k = 0..face_cells(f).
  int face_cells(Face f) const;
  Vec2 face_point(Face f, int k) const;
};

struct GridQuality {
  double min_cell_area = 0, max_aspect_ratio = 0, min_corner_jacobian = 0;
  int negative_cells = 0;  // negative area or a folded corner
};
GridQuality grid_quality(const std::vector<Block>& blocks);

}  // namespace hopf
