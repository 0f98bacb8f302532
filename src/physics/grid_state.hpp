#pragma once
// Grid point positions and speeds of every block: the residual's geometric input (DESIGN.md s3). At
// rest here; the aeroelastic motion of eq. (9)-(10) fills the speeds.
#include <vector>

#include "blocks/block.hpp"

namespace hopf {

struct GridState {
  std::vector<Block> points;
  std::vector<std::vector<double>> xdot, ydot;  // per block, per point (i fastest)

  static GridState at_rest(const std::vector<Block>& blocks) {
    GridState g;
    g.points = blocks;
    for (const Block& b : blocks) {
      g.xdot.emplace_back(b.x.size(), 0.0);
      g.ydot.emplace_back(b.y.size(), 0.0);
    }
    return g;
  }
};

}  // namespace hopf
