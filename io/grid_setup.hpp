#pragma once
// The grid a case asks for: generated C-mesh (or a Plot3D file) at the fine level, then the level.
#include <vector>

#include "blocks/block.hpp"
#include "io/case_file.hpp"

namespace hopf {

std::vector<Block> fine_grid(const Case& c);
std::vector<Block> case_grid(const Case& c);  // at c.level

}  // namespace hopf
