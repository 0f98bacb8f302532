#include "blocks/partition.hpp"

#include <metis.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "blocks/error.hpp"

namespace hopf {

std::vector<SubBlock> split_blocks(const std::vector<Block>& blocks, int ranks, const PartitionParams& p) {
  if (ranks < 1) throw InternalError("partition: need at least one rank");
  int total = 0;
  for (const Block& b : blocks) total += b.cells();
  const double target = double(total) / (double(ranks) * std::max(1, p.subblocks_per_rank));
  std::vector<SubBlock> subs;
  for (int bi = 0; bi < int(blocks.size()); ++bi) {
    const Block& b = blocks[bi];
    int best_ki = 1, best_kj = 1;
    if (ranks > 1) {
      const int k = std::max(1, int(std::lround(b.cells() / target)));
      double best = 1e300;
      // ki x kj pieces with ki * kj as close to k as widths allow, pieces close to square
      for (int ki = 1; ki <= b.nci() / p.min_width; ++ki)
        for (int kj = 1; kj <= b.ncj() / p.min_width; ++kj) {
          const double count = std::abs(std::log(double(ki * kj) / k));
          const double shape = std::abs(std::log((double(b.nci()) / ki) / (double(b.ncj()) / kj)));
          const double score = 10.0 * count + 0.1 * shape;
          if (score < best - 1e-12) best = score, best_ki = ki, best_kj = kj;
        }
    }
    for (int pj = 0; pj < best_kj; ++pj)
      for (int pi = 0; pi < best_ki; ++pi) {
        SubBlock s;
        s.block = bi;
        s.i0 = b.nci() * pi / best_ki;
        s.i1 = b.nci() * (pi + 1) / best_ki;
        s.j0 = b.ncj() * pj / best_kj;
        s.j1 = b.ncj() * (pj + 1) / best_kj;
        subs.push_back(s);
      }
  }
  return subs;
}

namespace {

// Largest rank load over the mean load, minus one.
double imbalance(const std::vector<SubBlock>& subs, const std::vector<idx_t>& part, int ranks) {
  std::vector<double> load(ranks, 0.0);
  double total = 0.0;
  for (size_t k = 0; k < subs.size(); ++k) load[part[k]] += subs[k].cells(), total += subs[k].cells();
  return *std::max_element(load.begin(), load.end()) / (total / ranks) - 1.0;
}

}  // namespace

void map_to_ranks(std::vector<SubBlock>& subs, const SubGraph& g, int ranks) {
  if (int(subs.size()) < ranks)
    throw InputError("partition: " + std::to_string(subs.size()) + " sub-blocks cannot fill " + std::to_string(ranks) +
                " ranks; use fewer ranks or a finer grid");
  if (ranks == 1) {
    for (auto& s : subs) s.rank = 0;
    return;
  }
  idx_t n = idx_t(subs.size()), ncon = 1, nparts = ranks, cut = 0;
  std::vector<idx_t> xadj(g.xadj.begin(), g.xadj.end()), adj(g.adjncy.begin(), g.adjncy.end()),
      wgt(g.adjwgt.begin(), g.adjwgt.end()), vw(n);
  for (idx_t k = 0; k < n; ++k) vw[k] = subs[k].cells();
  idx_t opts[METIS_NOPTIONS];
  METIS_SetDefaultOptions(opts);
  opts[METIS_OPTION_SEED] = 7;  // deterministic
  opts[METIS_OPTION_UFACTOR] = 10;
  std::vector<idx_t> kway(n), rb(n);
  int st1 = METIS_PartGraphKway(&n, &ncon, xadj.data(), adj.data(), vw.data(), nullptr, wgt.data(), &nparts,
                                nullptr, nullptr, opts, &cut, kway.data());
  int st2 = METIS_PartGraphRecursive(&n, &ncon, xadj.data(), adj.data(), vw.data(), nullptr, wgt.data(), &nparts,
                                     nullptr, nullptr, opts, &cut, rb.data());
  if (st1 != METIS_OK && st2 != METIS_OK) throw InternalError("partition: METIS failed");
  const double e1 = st1 == METIS_OK ? imbalance(subs, kway, ranks) : 1e300;
  const double e2 = st2 == METIS_OK ? imbalance(subs, rb, ranks) : 1e300;
  const std::vector<idx_t>& part = e1 <= e2 ? kway : rb;
  std::vector<int> used(ranks, 0);
  for (idx_t k = 0; k < n; ++k) subs[k].rank = int(part[k]), used[part[k]] = 1;
  if (std::accumulate(used.begin(), used.end(), 0) != ranks)
    throw InputError("partition: METIS left a rank without cells; use fewer ranks or more sub-blocks per rank");
}

}  // namespace hopf
