#pragma once
// Cell data from a grid to the grid with twice its cells each way (the coarse grid is every second
// point of the fine one, block by block: coarse cell (i, j) is fine cells 2i..2i+1 x 2j..2j+1), for
// grid-sequenced starts. Data in the global cell order of Layout::global_id (block-major, then j, then
// i), `per_cell` numbers per cell. Bilinear in index space between coarse cell centres: a fine cell takes
// 3/4 of its own coarse cell and 1/4 of the next one towards it in each direction (9/16, 3/16, 3/16,
// 1/16), its own coarse cell alone where that neighbour lies outside the block. Constants are kept.
#include <vector>

#include "blocks/block.hpp"

namespace hopf {

// Throws hopf::Error when fine does not have twice coarse's cells each way in every block.
std::vector<double> prolong_cells(const std::vector<Block>& coarse, const std::vector<Block>& fine,
                                  const std::vector<double>& v, int per_cell);

}  // namespace hopf
