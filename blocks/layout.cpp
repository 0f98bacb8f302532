#include "blocks/layout.hpp"

#include <algorithm>
#include <map>

#include "blocks/error.hpp"

namespace hopf {

Layout::Layout(std::vector<Block> blocks, int ranks, const PartitionParams& p)
    : blocks_(std::move(blocks)), conn_(Connectivity::from_points(blocks_)), ranks_(ranks) {
  for (const Block& b : blocks_) {
    block_offset_.push_back(cells_);
    cells_ += b.cells();
  }
  subs_ = split_blocks(blocks_, ranks, p);
  owner_.resize(blocks_.size());
  for (size_t b = 0; b < blocks_.size(); ++b) owner_[b].assign(blocks_[b].cells(), -1);
  for (int s = 0; s < int(subs_.size()); ++s)
    for (int j = subs_[s].j0; j < subs_[s].j1; ++j)
      for (int i = subs_[s].i0; i < subs_[s].i1; ++i)
        owner_[subs_[s].block][size_t(j) * blocks_[subs_[s].block].nci() + i] = s;
  map_to_ranks(subs_, sub_graph(), ranks);
}

int Layout::sub_of(const CellRef& c) const { return owner_[c.block][size_t(c.j) * blocks_[c.block].nci() + c.i]; }

int Layout::global_id(const CellRef& c) const {
  return block_offset_[c.block] + c.j * blocks_[c.block].nci() + c.i;
}

CellRef Layout::from_global(int id) const {
  const int b = int(std::upper_bound(block_offset_.begin(), block_offset_.end(), id) - block_offset_.begin()) - 1;
  const int k = id - block_offset_[b], n = blocks_[b].nci();
  return {b, k % n, k / n};
}

CellRef Layout::to_block(int sub, int li, int lj) const {
  const SubBlock& s = subs_[sub];
  return {s.block, s.i0 + li, s.j0 + lj};
}

Layout::Source Layout::ghost_source(int s, int li, int lj) const {
  const SubBlock& sb = subs_[s];
  const Block& b = blocks_[sb.block];
  const int pi = sb.i0 + li, pj = sb.j0 + lj;
  auto from_cell = [&](const CellRef& c) {
    const int t = sub_of(c);
    return Source{true, t, c.i - subs_[t].i0, c.j - subs_[t].j0, BC::wall, Face::imin, 0};
  };
  if (pi >= 0 && pi < b.nci() && pj >= 0 && pj < b.ncj()) return from_cell({sb.block, pi, pj});
  Face f;
  int t, g;
  if (pi < 0) f = Face::imin, t = pj, g = -pi;
  else if (pi >= b.nci()) f = Face::imax, t = pj, g = pi - b.nci() + 1;
  else if (pj < 0) f = Face::jmin, t = pi, g = -pj;
  else f = Face::jmax, t = pi, g = pj - b.ncj() + 1;
  const Connectivity::Across a = conn_.across(blocks_, sb.block, f, t, g);
  if (a.is_cell) return from_cell(a.cell);
  return Source{false, -1, 0, 0, a.bc, f, t};
}

SubGraph Layout::sub_graph() const {
  std::vector<std::map<int, int>> shared(subs_.size());
  for (int s = 0; s < int(subs_.size()); ++s) {
    const SubBlock& b = subs_[s];
    auto visit = [&](int li, int lj) {
      if (li < -1 || lj < -1 || li > b.nci() || lj > b.ncj()) return;  // depth-1 ghosts only
      const Source src = ghost_source(s, li, lj);
      if (src.is_cell && src.sub != s) ++shared[s][src.sub];
    };
    for_each_ghost(s, visit);
  }
  SubGraph g;
  g.xadj.push_back(0);
  for (const auto& m : shared) {
    for (const auto& [t, w] : m) g.adjncy.push_back(t), g.adjwgt.push_back(w);
    g.xadj.push_back(int(g.adjncy.size()));
  }
  return g;
}

std::vector<int> Layout::rank_cells() const {
  std::vector<int> c(ranks_, 0);
  for (const SubBlock& s : subs_) c[s.rank] += s.cells();
  return c;
}

double Layout::imbalance() const {
  const std::vector<int> c = rank_cells();
  return double(*std::max_element(c.begin(), c.end())) / (double(cells_) / ranks_) - 1.0;
}

}  // namespace hopf
