#pragma once
// Agglomerates of cells for the multilevel preconditioner (src/linalg/multilevel.hpp): at level L each
// sub-block's cells are grouped 2^L x 2^L from the sub-block's first cell, the last group of a row or
// column narrower where the sub-block's cell count is not a multiple of 2^L. A group never leaves its
// sub-block, so it lives on the rank that owns the sub-block, and level L + 1 groups 2 x 2 of level L.
// Level 0 is the cells themselves, numbered on each rank as the flow solver numbers its local cells
// (local sub-blocks in layout order, then j, then i). Pure layout arithmetic: the same on every rank.
#include <vector>

#include "blocks/layout.hpp"

namespace hopf {

class Agglomeration {
 public:
  // Levels 0 .. levels - 1; fewer where every sub-block is already one group (levels() says how many).
  Agglomeration(const Layout& layout, int levels);

  int levels() const { return int(dims_.size()); }
  // Groups at level L owned by `rank`, and in the whole grid.
  int count(int L, int rank) const { return rank_count_[L][rank]; }
  int total(int L) const;

  struct Owner {
    int rank, index;  // the owning rank, and the group's number among that rank's level-L groups
  };
  // The level-L group of a grid cell.
  Owner of_cell(const CellRef& c, int L) const;
  Owner of_global(int global_id, int L) const { return of_cell(layout_.from_global(global_id), L); }
  // The level-(L + 1) group (on the same rank) holding group `index` of `rank` at level L.
  int parent(int L, int rank, int index) const;
  // Cells of the finest level in group `index` of `rank` at level L (for volumes and tests).
  std::vector<int> cells_of(int L, int rank, int index) const;  // global cell ids

 private:
  struct Dim {
    int ni, nj, offset;  // groups each way in a sub-block, and the first one's number on its rank
  };
  const Layout& layout_;
  std::vector<std::vector<Dim>> dims_;       // per level, per sub-block
  std::vector<std::vector<int>> rank_count_;  // per level, per rank
  std::vector<std::vector<std::vector<int>>> sub_at_;  // per level, per rank: the sub-block of each group, in order
};

}  // namespace hopf
