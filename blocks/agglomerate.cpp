#include "blocks/agglomerate.hpp"

#include <algorithm>

#include "blocks/error.hpp"

namespace hopf {

Agglomeration::Agglomeration(const Layout& layout, int levels) : layout_(layout) {
  if (levels < 1) throw InternalError("agglomeration: at least one level (the cells), got " + std::to_string(levels));
  const auto& subs = layout.subs();
  for (int L = 0; L < levels; ++L) {
    const int w = 1 << L;
    std::vector<Dim> d(subs.size());
    std::vector<int> count(layout.ranks(), 0);
    std::vector<std::vector<int>> at(layout.ranks());
    bool coarser = L == 0;
    for (size_t s = 0; s < subs.size(); ++s) {
      d[s].ni = (subs[s].nci() + w - 1) / w, d[s].nj = (subs[s].ncj() + w - 1) / w;
      d[s].offset = count[subs[s].rank];
      count[subs[s].rank] += d[s].ni * d[s].nj;
      at[subs[s].rank].insert(at[subs[s].rank].end(), size_t(d[s].ni) * d[s].nj, int(s));
      if (L > 0) {
        const Dim& f = dims_[L - 1][s];
        coarser = coarser || d[s].ni < f.ni || d[s].nj < f.nj;
      }
    }
    if (!coarser) break;  // every sub-block was already one group
    dims_.push_back(std::move(d));
    rank_count_.push_back(std::move(count));
    sub_at_.push_back(std::move(at));
  }
}

int Agglomeration::total(int L) const {
  int n = 0;
  for (int c : rank_count_[L]) n += c;
  return n;
}

Agglomeration::Owner Agglomeration::of_cell(const CellRef& c, int L) const {
  const int s = layout_.sub_of(c);
  const SubBlock& sb = layout_.subs()[s];
  const Dim& d = dims_[L][s];
  return {sb.rank, d.offset + ((c.j - sb.j0) >> L) * d.ni + ((c.i - sb.i0) >> L)};
}

int Agglomeration::parent(int L, int rank, int index) const {
  const int s = sub_at_[L][rank][index];
  const Dim& d = dims_[L][s];
  const Dim& p = dims_[L + 1][s];
  const int k = index - d.offset, ai = k % d.ni, aj = k / d.ni;
  return p.offset + (aj >> 1) * p.ni + (ai >> 1);
}

std::vector<int> Agglomeration::cells_of(int L, int rank, int index) const {
  const int s = sub_at_[L][rank][index];
  const SubBlock& sb = layout_.subs()[s];
  const Dim& d = dims_[L][s];
  const int k = index - d.offset, ai = k % d.ni, aj = k / d.ni;
  std::vector<int> ids;
  for (int j = sb.j0 + (aj << L); j < std::min(sb.j1, sb.j0 + ((aj + 1) << L)); ++j)
    for (int i = sb.i0 + (ai << L); i < std::min(sb.i1, sb.i0 + ((ai + 1) << L)); ++i)
      ids.push_back(layout_.global_id({sb.block, i, j}));
  return ids;
}

}  // namespace hopf
