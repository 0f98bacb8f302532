#pragma once
// Multiblock 2D Plot3D grids, formatted (ASCII): the block count, then ni nj per block, then per block
// all x then all y with i fastest. ParaView reads it with the PLOT3D reader (options: Multi Grid,
// Two Dimensional Geometry, Binary File off). Written at full precision, so reading back is exact.
#include <string>
#include <vector>

#include "blocks/block.hpp"

namespace hopf {

void write_plot3d(const std::string& path, const std::vector<Block>& blocks);  // atomic (new file + rename)
// Throws hopf::Error naming the file and the block for a missing, malformed or truncated file, and
// for a grid with negative-area or folded cells.
std::vector<Block> read_plot3d(const std::string& path);

}  // namespace hopf
