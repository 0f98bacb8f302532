#pragma once
// The grid a case asks for: generated C-mesh (or a Plot3D file) at the fine level, then the level.
#include <vector>

#include "blocks/block.hpp"
#include "io/case_file.hpp"

namespace hopf {

std::vector<Block> fine_grid(const Case& c);
std::vector<Block> case_grid(const Case& c);  // at c.level
// Grid sequencing (hopf.sequenced): case_grid and the grids of every second, fourth, ... point of it,
// coarsest first: one coarser grid at least (an error naming the level where the counts do not allow
// it), more while the coarser one keeps 1024 cells or more.
std::vector<std::vector<Block>> sequence_grids(const Case& c);
// hopf point's grids: sequence_grids(c) where hopf.sequenced is true, or auto and the case's grid has
// kSequencedFromCells cells or more and a coarser grid exists (at any incidence); else case_grid alone.
std::vector<std::vector<Block>> point_grids(const Case& c);

}  // namespace hopf
