#pragma once
// Sub-block splitting for load balance and the METIS mapping of sub-blocks to ranks.
#include <vector>

#include "blocks/connectivity.hpp"
#include "blocks/keys.hpp"

namespace hopf {

// A rectangle of cells [i0, i1) x [j0, j1) of one grid block, owned by one rank.
struct SubBlock {
  int block, i0, i1, j0, j1;
  int rank = 0;
  int nci() const { return i1 - i0; }
  int ncj() const { return j1 - j0; }
  int cells() const { return nci() * ncj(); }
};

struct PartitionParams {
  int subblocks_per_rank = 4;  // more gives METIS freedom to balance, fewer keeps ILU stronger
  int min_width = 2;           // cells; two ghost layers must come from the immediate neighbour
};

template <class V>
void visit_keys(PartitionParams& p, V& v) {  // [mesh]
  v.integer("subblocks_per_rank", p.subblocks_per_rank, "sub-blocks per rank for METIS's load balance", at_least(1),
            kNoFingerprint);
}

// Splits each block into pieces of about total / (ranks * subblocks_per_rank) cells, close to
// square; with one rank the blocks stay whole.
std::vector<SubBlock> split_blocks(const std::vector<Block>& blocks, int ranks, const PartitionParams& p);

// Sub-block adjacency: number of shared cell faces between sub-blocks a and b (a != b).
struct SubGraph {
  std::vector<int> xadj, adjncy, adjwgt;  // CSR, METIS's layout
};

// Assigns SubBlock::rank by METIS (vertex weights = cells, edge weights = shared cell faces),
// trying k-way and recursive bisection and keeping the better balanced.
void map_to_ranks(std::vector<SubBlock>& subs, const SubGraph& g, int ranks);

}  // namespace hopf
