#pragma once
// The multiblock layout over ranks: grid blocks, their connectivity, the sub-blocks and their owners,
// and for every ghost cell (two layers) the cell it mirrors or the boundary condition it carries.
// Replicated on every rank (it is small); the halo plan of mpi/ is derived from it.
#include <vector>

#include "blocks/connectivity.hpp"
#include "blocks/partition.hpp"

namespace hopf {

constexpr int kGhosts = 2;  // MUSCL needs two ghost layers

class Layout {
 public:
  Layout(std::vector<Block> blocks, int ranks, const PartitionParams& p = {});

  const std::vector<Block>& blocks() const { return blocks_; }
  const Connectivity& connectivity() const { return conn_; }
  const std::vector<SubBlock>& subs() const { return subs_; }
  int ranks() const { return ranks_; }
  int cells() const { return cells_; }

  int sub_of(const CellRef& c) const;        // which sub-block holds a block cell
  int global_id(const CellRef& c) const;     // block-major, then j, then i: independent of ranks
  CellRef from_global(int id) const;          // its inverse
  CellRef to_block(int sub, int li, int lj) const;  // sub-local cell -> block cell

  // The source of ghost (li, lj) of sub-block s, which lies outside [0, nci) x [0, ncj) by 1..kGhosts
  // in exactly one direction: a cell (sub-block, local i, j) or a boundary condition. For a boundary,
  // face and t give the block face and cell face the ghost sits behind.
  struct Source {
    bool is_cell;
    int sub, li, lj;
    BC bc;
    Face face;
    int t;
  };
  Source ghost_source(int s, int li, int lj) const;

  // Each ghost of sub-block s in a fixed order (faces imin, imax, jmin, jmax; depth 1, 2; along the face).
  template <class F>
  void for_each_ghost(int s, F&& f) const {
    const SubBlock& b = subs_[s];
    for (int g = 1; g <= kGhosts; ++g) {
      for (int lj = 0; lj < b.ncj(); ++lj) f(-g, lj), f(b.nci() - 1 + g, lj);
      for (int li = 0; li < b.nci(); ++li) f(li, -g), f(li, b.ncj() - 1 + g);
    }
  }

  SubGraph sub_graph() const;
  std::vector<int> rank_cells() const;
  double imbalance() const;  // largest rank's cells over the mean, minus one

 private:
  std::vector<Block> blocks_;
  Connectivity conn_;
  std::vector<SubBlock> subs_;
  std::vector<std::vector<int>> owner_;  // per block, per cell: sub-block
  std::vector<int> block_offset_;
  int ranks_ = 1, cells_ = 0;
};

}  // namespace hopf
