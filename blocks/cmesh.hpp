#pragma once
// C-topology grid about an airfoil, split into the paper's three blocks (lower wake, airfoil wrap,
// upper wake) with block faces normal to the trailing edge and along the wake cut (DESIGN.md s2).
#include <string>
#include <vector>

#include "blocks/airfoil.hpp"
#include "blocks/block.hpp"
#include "blocks/keys.hpp"

namespace hopf {

// Fine-level sizes and spacings; every level is taken from the fine grid by skipping points.
struct MeshParams {
  int points_airfoil = 193;      // on the airfoil, TE (lower) -> LE -> TE (upper); 16k + 1
  int points_wake = 33;          // on each wake line, TE included; 8k + 1
  int points_normal = 65;        // wall to far field; 8k + 1
  double farfield_radius = 15.0; // chords, from the trailing edge
  double wake_length = 15.0;     // chords downstream of the trailing edge
  double wall_spacing = 0.01;    // first normal spacing at the wall, chords
  double le_spacing = 0.002;     // surface spacing at the leading edge
  double te_spacing = 0.008;     // surface spacing at the trailing edge (and first wake spacing)
};

template <class V>
void visit_keys(MeshParams& p, V& v) {  // [mesh]
  v.integer("points_airfoil", p.points_airfoil, "points on the airfoil, TE -> LE -> TE (fine level; 16k + 1)", at_least(17));
  v.integer("points_wake", p.points_wake, "points on each wake line, TE included (fine level; 8k + 1)", at_least(9));
  v.integer("points_normal", p.points_normal, "points from the wall to the far field (fine level; 8k + 1)", at_least(9));
  v.real("farfield_radius", p.farfield_radius, "far-field distance from the trailing edge, chords", open(1, 1000));
  v.real("wake_length", p.wake_length, "wake length downstream of the trailing edge, chords", open(0.5, 1000));
  v.real("wall_spacing", p.wall_spacing, "first normal spacing at the wall, chords (fine level)", open(0, 0.5));
  v.real("le_spacing", p.le_spacing, "surface spacing at the leading edge (fine level)", open(0, 0.5));
  v.real("te_spacing", p.te_spacing, "surface spacing at the trailing edge and first wake spacing (fine level)", open(0, 0.5));
}

// Levels by name: fine = 1, medium = 2, coarse = 4, vcoarse = 8 (the stride through fine points);
// xfine and xxfine (benchmarks of growth with the grid) are generated with refined(params), once and twice:
// stride 1 through them.
int level_stride(const std::string& level);  // throws hopf::Error naming the level if unknown
extern const char* const kLevelNames;        // "vcoarse, coarse, medium, fine, xfine, xxfine"

// Twice the points each way (2 (n - 1) + 1 per direction) and half the spacings: the next finer grid
// of the same family: every 2nd point of it lies within 8% of a cell of fine's (test_cmesh).
MeshParams refined(const MeshParams& p);

// The three fine-level blocks: [0] lower wake, [1] airfoil wrap, [2] upper wake. In every block
// j = 0 is the wall or the wake cut and j = nj - 1 the far field; i runs clockwise round the C.
std::vector<Block> make_cmesh(const Airfoil& airfoil, const MeshParams& p);

std::vector<Block> coarsen(const std::vector<Block>& fine, int stride);

}  // namespace hopf
