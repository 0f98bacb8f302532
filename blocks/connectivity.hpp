#pragma once
// Block-to-block connectivity as data: which run of cell faces on one block face touches which run on
// another (AMReX's MultiBlockIndexMapping in 1D: t_b = offset + sign * t_a), found from coincident
// face points; unmatched cell faces carry a boundary condition.
#include <string>
#include <vector>

#include "blocks/block.hpp"

namespace hopf {

enum class BC { wall, farfield };
const char* bc_name(BC bc);

struct FaceRef {
  int block;
  Face face;
  bool operator==(const FaceRef& o) const { return block == o.block && face == o.face; }
};

struct CellRef {
  int block, i, j;
  bool operator==(const CellRef& o) const { return block == o.block && i == o.i && j == o.j; }
};

// Cell faces [begin, end) along face a touch cell faces offset + sign * t along face b.
struct Patch {
  FaceRef a;
  int begin, end;
  FaceRef b;
  int offset, sign;
  int map(int t) const { return offset + sign * t; }
  Patch inverse() const;
};

struct BoundaryPatch {
  FaceRef face;
  int begin, end;
  BC bc;
};

class Connectivity {
 public:
  // Matches every pair of cell faces whose end points coincide (to 1e-6 of the face length), within
  // a block (a one-block C-mesh's wake cut) or across blocks, in either direction. Unmatched cell
  // faces within one chord of mid-chord (0.5, 0) are walls, the others far field.
  static Connectivity from_points(const std::vector<Block>& blocks);

  const std::vector<Patch>& interfaces() const { return patches_; }  // both directions
  const std::vector<BoundaryPatch>& boundaries() const { return bounds_; }

  // What lies across cell face t of (block, face) at ghost depth g >= 1: the neighbour's cell g - 1
  // layers in from its face, or the boundary condition.
  struct Across {
    bool is_cell;
    CellRef cell;
    BC bc;
  };
  Across across(const std::vector<Block>& blocks, int block, Face f, int t, int g) const;

  // One line per patch, for logs and error messages.
  std::string describe() const;

 private:
  std::vector<Patch> patches_;
  std::vector<BoundaryPatch> bounds_;
  // per block, per face, per cell face: index into patches_ (>= 0) or -1 - index into bounds_
  std::vector<std::vector<std::vector<int>>> lookup_;
};

// The cell beside cell face t of face f, d layers in (d = 0: the boundary cell itself).
CellRef cell_inside(const Block& b, int block, Face f, int t, int d);

}  // namespace hopf
