#pragma once
// A multilevel preconditioner for the distributed block systems (4x4 flow, 8x8 Hopf): agglomeration
// multigrid on the grid's own hierarchy. Level L + 1 groups 2 x 2 cells of level L inside each
// sub-block (blocks/agglomerate.hpp), so every level stays on the ranks of the cells it groups.
//   prolongation P (level L + 1 -> L): a cell takes its group's value (piecewise constant);
//   restriction of residuals: a group takes the sum of its cells' residuals, weighted by the cells'
//   volumes from the finest level (its rows are rates, flux sums over the volume: P^T V r is the
//   groups' flux balance), unweighted sums above (those rows are flux balances already);
//   coarse operators by Galerkin products A_1 = P^T V A_0 P, A_{L+1} = P^T A_L P: the (weighted) sums
//   of the fine blocks between the cells of two groups.
// Smoother on every level: block ILU(0) of that level's matrix (off-rank columns dropped, as at the
// finest level; for 8x8 blocks of complex form, the Hopf systems', its complex form, ComplexFormBILU0); the
// coarsest level is smoothed a few times instead of solved. One V-cycle (or
// W-cycle) is a fixed linear map, so a Krylov method that is not flexible (TFQMR) can use it.
// Level 0 is the fine matrix itself with its columns renumbered (this rank's cells, then one ghost per
// off-rank cell it couples to); its BILU(0) is bit for bit the one-level preconditioner (without the overlap:
// MultilevelParams::overlap = k, each rank's smoother factoring k layers of its neighbours' rows too).
// The Hopf systems' cycle from the 4x4 fluid matrix (update_shifted, apply_pair): the 8x8 real form of
// A - d I (d = s + i omega) has Galerkin sums X_L - d v_L I, X_L those of A and v_L the groups' summed
// volume weights, so its levels are kept as 4x4 blocks, applied to pairs and smoothed by the complex
// ILU(0) of X_L - d v_L: the 8x8 cycle's map, from a quarter of the bytes in each level's residual.
#include <complex>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "blocks/error.hpp"
#include "blocks/agglomerate.hpp"
#include "mpi/index_halo.hpp"
#include "src/linalg/bilu0.hpp"

namespace hopf {

// The preconditioner of the linear solves: block ILU(0) alone (the paper's), the multilevel cycle, or
// auto: the cycle on grids of kMultilevelFromCells cells and more (xfine and finer), BILU(0) below. A
// cycle costs about three BILU(0) solves: on medium it saves too few iterations to pay, on fine it is
// faster in subsonic flow and slower in transonic (the light boundary on fine 441 s against 491 s, but M
// 0.89 15.7 s against 9.6 s), on xfine 2-4.6x faster (bench/README.md).
enum class Preconditioner { bilu0, multilevel, automatic };
inline constexpr const char* kPreconditionerNames[] = {"bilu0", "multilevel", "auto"};
constexpr int kMultilevelFromCells = 32768;
inline constexpr const char* kOverlapKeyText =
    "k > 0: the multilevel smoothers factor each rank's rows and k layers of its neighbours' rows (restricted additive Schwarz); 0: their own rows only";
inline bool use_multilevel(Preconditioner p, int grid_cells) {
  return p == Preconditioner::multilevel || (p == Preconditioner::automatic && grid_cells >= kMultilevelFromCells);
}

struct MultilevelParams {
  int levels = 4;         // levels in all, the cells included (fewer where the sub-blocks run out of cells)
  int pre_smooth = 1;     // BILU(0) sweeps before the coarse correction
  int post_smooth = 1;    // and after it
  int coarse_sweeps = 4;  // BILU(0) sweeps on the coarsest level
  int cycles = 1;         // coarse corrections per level: 1 V-cycle, 2 W-cycle
  bool complex_form = true;  // 8x8 blocks of complex form smoothed by ComplexFormBILU0 (false: by BILU0<8>)
  int overlap = 0;        // k > 0: each rank's smoother factors its rows and k layers of its neighbours' (RAS)
};

template <int B>
class Multilevel {
 public:
  using Vec = typename BlockMatrix<B>::Vec;

  // fine: the pattern of the fine matrix; row_global: the global cell id of each of its rows;
  // slot_global: the global cell id behind each column slot; volume: the weight of each row in the
  // restriction from the finest level (empty: 1). Collective.
  Multilevel(const BlockMatrix<B>& fine, const std::vector<int>& row_global, const std::vector<int>& slot_global,
             const std::vector<double>& volume, const Agglomeration& agg, const Comm& comm, const MultilevelParams& p)
      : p_(p), nnz_(fine.nnz_blocks()), volume_(volume), row_ptr_(fine.row_ptr), col_slot_(fine.col_slot) {
    if (volume_.empty()) volume_.assign(fine.rows, 1.0);
    const int me = comm.rank();
    const int nlev = std::min(p.levels, agg.levels());
    for (int L = 0; L < nlev; ++L) {
      auto lev = std::make_unique<Level>();
      lev->n = agg.count(L, me);
      std::vector<int> row(fine.rows);
      for (int r = 0; r < fine.rows; ++r) row[r] = agg.of_global(row_global[r], L).index;
      std::map<std::pair<int, int>, int> ghost_of;
      std::vector<std::pair<int, int>> ghosts;
      std::vector<std::vector<std::pair<size_t, int>>> cols(lev->n);
      std::vector<int> col(nnz_);
      for (int r = 0; r < fine.rows; ++r)
        for (int k = fine.row_ptr[r]; k < fine.row_ptr[r + 1]; ++k) {
          const Agglomeration::Owner o = agg.of_global(slot_global[fine.col_slot[k]], L);
          if (o.rank == me) {
            col[k] = o.index;
          } else {
            auto [it, added] = ghost_of.emplace(std::make_pair(o.rank, o.index), int(ghosts.size()));
            if (added) ghosts.emplace_back(o.rank, o.index);
            col[k] = lev->n + it->second;
          }
          cols[row[r]].emplace_back(size_t(col[k]), o.rank == me ? o.index : -1);
        }
      std::vector<size_t> row_slot(lev->n);
      for (int i = 0; i < lev->n; ++i) row_slot[i] = size_t(i);
      lev->A = make_pattern<B>(cols, row_slot);
      lev->dest.resize(nnz_);
      for (int r = 0; r < fine.rows; ++r)
        for (int k = fine.row_ptr[r]; k < fine.row_ptr[r + 1]; ++k) lev->dest[k] = lev->A.find(row[r], size_t(col[k]));
      lev->halo = std::make_unique<IndexHalo>(comm, ghosts);
      lev->weight.assign(lev->n, L == 0 ? 1.0 : 0.0);  // v_L: the weight a fine diagonal block has in A_L
      if (L > 0)
        for (int r = 0; r < fine.rows; ++r) lev->weight[row[r]] += volume_[r];
      if (L + 1 < nlev) {
        lev->parent.resize(lev->n);
        for (int i = 0; i < lev->n; ++i) lev->parent[i] = agg.parent(L, me, i);
      }
      if (p.overlap > 0 && comm.size() > 1) build_overlap(*lev, ghosts, ghost_of, p.overlap, me, comm);
      // room for the ghosts in every vector (r, t and dz: the overlap's smoother reads and writes them there)
      const size_t with_ghosts = size_t(lev->n + lev->smoothed_ghosts()) * B;
      lev->one.z.assign(with_ghosts, 0.0), lev->one.t = lev->one.r = lev->one.dz = lev->one.z;
      levels_.push_back(std::move(lev));
    }
  }

  // Whether this cycle serves matrices of fine's pattern with the settings p (MultilevelPool).
  bool fits(const BlockMatrix<B>& fine, const MultilevelParams& p) const {
    return fine.row_ptr == row_ptr_ && fine.col_slot == col_slot_ && p.levels == p_.levels && p.pre_smooth == p_.pre_smooth &&
           p.post_smooth == p_.post_smooth && p.coarse_sweeps == p_.coarse_sweeps && p.cycles == p_.cycles &&
           p.complex_form == p_.complex_form && p.overlap == p_.overlap;
  }
  int levels() const { return int(levels_.size()); }
  bool complex_form(int L) const { return levels_[L]->complex_form; }  // smoothed by ComplexFormBILU0
  const BlockMatrix<B>& matrix(int L) const { return levels_[L]->A; }
  int rows(int L) const { return levels_[L]->n; }

  // New values (same pattern as at construction): every level's matrix, and their BILU(0) factors.
  // A singular pivot block throws SingularPivot: at level 0 with the fine row, at coarser levels (and in the
  // overlap's ghost rows of any level) with row -1 - L and a message naming the level (the caller reports
  // either). Not collective.
  // With the overlap the ghosts' rows come from their owners first: then collective.
  void update(const BlockMatrix<B>& fine) {
    shifted_ = false;
    sum_levels(fine);
    for (size_t L = 0; L < levels_.size(); ++L) {
      Level& lev = *levels_[L];
      const BlockMatrix<B>& M = lev.smoothed();
      factor_level(L, lev.n, [&] {
        lev.complex_form = false;
        if constexpr (B == 8) {  // Galerkin sums keep the form
          lev.complex_form = p_.complex_form && ComplexFormBILU0::has_complex_form(M);
          if (lev.complex_form) lev.CS.factor(M);
        }
        if (!lev.complex_form) lev.S.factor(M);
      });
    }
  }

  // The shifted systems' values (B == 4, the pattern as at construction): every level's X_L (as update)
  // and the complex ILU(0) of X_L - d v_L; then apply_pair, not apply. Not collective (but as update with the
  // overlap).
  void update_shifted(const BlockMatrix<B>& fine, std::complex<double> d) {
    static_assert(B == 4, "the shifted cycle is of 4x4 blocks");
    sum_levels(fine);
    for (size_t L = 0; L < levels_.size(); ++L) {
      Level& lev = *levels_[L];
      factor_level(L, lev.n, [&] {
        lev.CS.factor(lev.smoothed(), d, lev.ghost_blocks ? lev.X_weight : lev.weight);
        lev.complex_form = true;
      });
      if (lev.pair.r.empty()) {
        lev.pair.z.assign(size_t(lev.n + lev.smoothed_ghosts()) * 2 * B, 0.0);
        lev.pair.r = lev.pair.t = lev.pair.dz = lev.pair.z;
      }
    }
    shift_ = d, shifted_ = true;
  }

  // z = M^-1 r over this rank's fine rows (B values each). Collective (halo exchanges on every level).
  void apply(const double* r, double* z) const {
    if (shifted_) throw InternalError("Multilevel::apply after update_shifted: apply_pair");
    Level& top = *levels_[0];
    std::copy(r, r + size_t(top.n) * B, top.one.r.begin());
    cycle<false>(0);
    std::copy(top.one.z.begin(), top.one.z.begin() + size_t(top.n) * B, z);
  }
  // The same for the real form of the shifted matrices on pairs (2 B values a row, x1 then x2), after
  // update_shifted. Collective.
  void apply_pair(const double* r, double* z) const {
    if (!shifted_) throw InternalError("Multilevel::apply_pair without update_shifted");
    Level& top = *levels_[0];
    std::copy(r, r + size_t(top.n) * 2 * B, top.pair.r.begin());
    cycle<true>(0);
    std::copy(top.pair.z.begin(), top.pair.z.begin() + size_t(top.n) * 2 * B, z);
  }

  // Between levels L and L + 1: coarse = P^T V fine (L = 0) or P^T fine (sums over each group), and
  // fine += P coarse.
  void restrict_residual(int L, const double* fine, double* coarse) const { restrict_width<B>(L, fine, coarse); }
  void prolong_add(int L, const double* coarse, double* fine) const { prolong_width<B>(L, coarse, fine); }
  // y = A_L x over level L's rows; x holds room for the ghosts (filled here). Collective.
  void multiply_level(int L, double* x_with_ghosts, double* y) const {
    const Level& lev = *levels_[L];
    lev.halo->exchange(x_with_ghosts, lev.n, B);
    multiply(lev.A, x_with_ghosts, y);
  }
  int ghosts(int L) const { return levels_[L]->halo->ghosts(); }
  // The matrix level L's smoother factors (with the overlap its rows, then its ghosts' of every layer; else
  // A_L), the number of its ghosts, and their exchange: x[(n_L + g) * width ...] <- the owners' values
  // (collective).
  const BlockMatrix<B>& smoothed_matrix(int L) const { return levels_[L]->smoothed(); }
  int smoothed_ghosts(int L) const { return levels_[L]->smoothed_ghosts(); }
  void exchange_smoothed(int L, double* x, int width) const {
    const Level& lev = *levels_[L];
    (lev.X_halo ? *lev.X_halo : *lev.halo).exchange(x, lev.n, width);
  }

 private:
  struct Vectors {
    std::vector<double> r, z, t, dz;  // right-hand side, iterate (with ghosts), scratch
  };
  struct Level {
    int n = 0;
    BlockMatrix<B> A;                    // columns: this rank's groups 0..n-1, then the ghosts
    BILU0<B> S;
    ComplexFormBILU0 CS;                 // in S's place where the 8x8 blocks are of complex form (or shifted)
    bool complex_form = false;
    std::unique_ptr<IndexHalo> halo;
    std::vector<int> dest;               // fine block k -> its block in A
    std::vector<int> parent;             // group -> its group one level coarser
    std::vector<double> weight;          // v_L: 1 on level 0, the groups' summed volumes above
    mutable Vectors one, pair;           // B values a row (apply), 2 B (apply_pair)
    // The overlap (MultilevelParams::overlap = k > 0, several ranks): the smoother factors X, this level's
    // rows (0..n-1) and then its ghosts' of k layers (n..), each ghost's the owner's blocks in the columns
    // this rank has (its groups and its ghosts; the others dropped); applied to a residual with its ghosts'
    // values, of which the own rows' part is kept (restricted additive Schwarz). Own rows first: their
    // factors are BILU(0)'s but for the ghost columns of U.
    BlockMatrix<B> X;
    std::unique_ptr<IndexHalo> ghost_blocks;  // the ghost rows' blocks, each from its owner's A
    std::unique_ptr<IndexHalo> X_halo;        // X's ghosts (layer 1's first, as in halo)
    std::vector<int> X_local, X_ghost;   // A's block k -> its block in X; ghost block m -> its block (-1: dropped)
    std::vector<double> X_weight;        // v_L over X's rows
    const BlockMatrix<B>& smoothed() const { return ghost_blocks ? X : A; }
    int smoothed_ghosts() const { return X_halo ? X_halo->ghosts() : halo->ghosts(); }
  };

  // Builds lev's X over depth layers (lev's pattern, halo and ghosts as built above: layer 1; layer k + 1 the
  // groups layer k's rows couple to that are not yet in). Collective.
  static void build_overlap(Level& lev, const std::vector<std::pair<int, int>>& ghosts,
                            const std::map<std::pair<int, int>, int>& ghost_of, int depth, int me, const Comm& comm) {
    const int n = lev.n;
    const BlockMatrix<B>& A = lev.A;
    const int nnz = A.nnz_blocks();
    std::vector<double> info(size_t(n) * 2), id(size_t(nnz) * 2);  // each row's first block and count; each block's column
    for (int i = 0; i < n; ++i) info[2 * i] = A.row_ptr[i], info[2 * i + 1] = A.row_ptr[i + 1] - A.row_ptr[i];
    for (int k = 0; k < nnz; ++k) {  // as (owner rank, index there)
      const int c = int(A.col_slot[k]);
      const std::pair<int, int> o = c < n ? std::make_pair(me, c) : ghosts[size_t(c - n)];
      id[2 * k] = o.first, id[2 * k + 1] = o.second;
    }
    std::vector<std::pair<int, int>> all = ghosts;  // the ghosts of every layer, layer 1's first as in lev.halo
    std::map<std::pair<int, int>, int> index_of = ghost_of;
    std::vector<std::pair<int, int>> blocks;  // the ghost rows' blocks: (owner, block index there)
    std::vector<int> block_row, block_col;    // X's row of each, its column there (-1: dropped)
    for (size_t layer = 1, begin = 0; layer <= size_t(depth); ++layer) {
      const size_t end = all.size();
      const std::vector<std::pair<int, int>> these(all.begin() + begin, all.begin() + end);
      std::vector<double> got(these.size() * 2);
      if (layer == 1) lev.halo->exchange(info.data(), got.data(), 2);  // layer 1: the level's own ghosts
      else IndexHalo(comm, these).exchange(info.data(), got.data(), 2);
      std::vector<std::pair<int, int>> mine;
      for (size_t q = 0; q < these.size(); ++q)
        for (int j = 0; j < int(got[2 * q + 1]); ++j)
          mine.emplace_back(these[q].first, int(got[2 * q]) + j), block_row.push_back(n + int(begin + q));
      std::vector<double> cid(mine.size() * 2);
      IndexHalo(comm, mine).exchange(id.data(), cid.data(), 2);
      for (size_t m = 0; m < mine.size(); ++m) {
        const std::pair<int, int> o(int(cid[2 * m]), int(cid[2 * m + 1]));
        int c = -1;
        if (o.first == me) {
          c = o.second;
        } else if (auto it = index_of.find(o); it != index_of.end()) {
          c = n + it->second;
        } else if (layer < size_t(depth)) {  // a group of the next layer
          c = n + int(all.size());
          index_of.emplace(o, int(all.size()));
          all.push_back(o);
        }
        block_col.push_back(c);
      }
      blocks.insert(blocks.end(), mine.begin(), mine.end());
      begin = end;
    }
    const int g = int(all.size()), nb = int(blocks.size());
    lev.ghost_blocks = std::make_unique<IndexHalo>(comm, blocks);
    lev.X_halo = std::make_unique<IndexHalo>(comm, all);
    std::vector<std::vector<std::pair<size_t, int>>> cols(n + g);
    for (int r = 0; r < n; ++r)
      for (int k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k) cols[r].emplace_back(A.col_slot[k], int(A.col_slot[k]));
    for (int m = 0; m < nb; ++m)
      if (block_col[m] >= 0) cols[block_row[m]].emplace_back(size_t(block_col[m]), block_col[m]);
    std::vector<size_t> row_slot(n + g);
    for (int i = 0; i < n + g; ++i) row_slot[i] = size_t(i);
    lev.X = make_pattern<B>(cols, row_slot);
    lev.X_local.resize(nnz), lev.X_ghost.assign(nb, -1);
    for (int r = 0; r < n; ++r)
      for (int k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k) lev.X_local[k] = lev.X.find(r, A.col_slot[k]);
    for (int m = 0; m < nb; ++m)
      if (block_col[m] >= 0) lev.X_ghost[m] = lev.X.find(block_row[m], size_t(block_col[m]));
    lev.X_weight.assign(n + g, 0.0);
    std::copy(lev.weight.begin(), lev.weight.end(), lev.X_weight.begin());
    lev.X_halo->exchange(lev.X_weight.data(), n, 1);
  }

  // Every level's A_L (sum_level), and with the overlap its X: the own blocks, the ghost rows' from their
  // owners (collective).
  void sum_levels(const BlockMatrix<B>& fine) {
    using Block = typename BlockMatrix<B>::Block;
    static_assert(sizeof(Block) == sizeof(double) * B * B, "blocks stored contiguously");
    for (size_t L = 0; L < levels_.size(); ++L) {
      Level& lev = *levels_[L];
      sum_level(lev, L, fine);
      if (!lev.ghost_blocks) continue;
      for (size_t k = 0; k < lev.X_local.size(); ++k) lev.X.val[size_t(lev.X_local[k])] = lev.A.val[k];
      std::vector<double> got(size_t(lev.ghost_blocks->ghosts()) * B * B);
      lev.ghost_blocks->exchange(lev.A.val.empty() ? nullptr : lev.A.val.data()->data(), got.data(), B * B);
      for (size_t m = 0; m < lev.X_ghost.size(); ++m)
        if (lev.X_ghost[m] >= 0) lev.X.val[size_t(lev.X_ghost[m])] = Eigen::Map<const Block>(got.data() + m * B * B);
    }
  }

  // factor() on level L (n: its own rows); a singular pivot there rethrown naming the level (level 0's in an
  // own row as it came; one in a ghost row of the overlap, whose pivot is not its owner's, with row -1 - L)
  template <class F>
  static void factor_level(size_t L, int n, F&& factor) {
    try {
      factor();
    } catch (const SingularPivot& e) {
      if (L == 0 && e.row < n) throw;
      const std::string where = e.row < n ? "group " + std::to_string(e.row) + " of this rank"
                                          : "ghost row " + std::to_string(e.row - n) + " of this rank's overlap";
      throw SingularPivot(-1 - int(L), "multilevel preconditioner: BILU(0) pivot block singular on level " + std::to_string(L) +
                                           " (" + where + ")");
    }
  }

  // A_L's values: level 0 the fine blocks, level L > 0 their volume-weighted sums over the groups
  void sum_level(Level& lev, size_t L, const BlockMatrix<B>& fine) const {
    lev.A.set_zero();
    if (L == 0) {
      for (int k = 0; k < nnz_; ++k) lev.A.val[lev.dest[k]] += fine.val[k];
    } else {
      for (int r = 0; r < fine.rows; ++r)
        for (int k = fine.row_ptr[r]; k < fine.row_ptr[r + 1]; ++k) lev.A.val[lev.dest[k]] += volume_[r] * fine.val[k];
    }
  }

  template <int W>
  void restrict_width(int L, const double* fine, double* coarse) const {
    using V = Eigen::Matrix<double, W, 1>;
    const Level& f = *levels_[L];
    std::fill(coarse, coarse + size_t(levels_[L + 1]->n) * W, 0.0);
    for (int i = 0; i < f.n; ++i)
      Eigen::Map<V>(coarse + size_t(f.parent[i]) * W) += (L == 0 ? volume_[i] : 1.0) * Eigen::Map<const V>(fine + size_t(i) * W);
  }
  template <int W>
  void prolong_width(int L, const double* coarse, double* fine) const {
    using V = Eigen::Matrix<double, W, 1>;
    const Level& f = *levels_[L];
    for (int i = 0; i < f.n; ++i) Eigen::Map<V>(fine + size_t(i) * W) += Eigen::Map<const V>(coarse + size_t(f.parent[i]) * W);
  }

  // z += S (r - A z), or z = S r from z = 0
  template <bool Pair>
  void smooth(Level& lev, bool from_zero) const {
    Vectors& v = Pair ? lev.pair : lev.one;
    const size_t n = size_t(lev.n) * (Pair ? 2 * B : B);
    auto S = [&](const double* r, double* z) { lev.complex_form ? lev.CS.apply(r, z) : lev.S.apply(r, z); };
    const int W = Pair ? 2 * B : B;
    if (from_zero) {  // (with the overlap z's ghost part is scratch until its next exchange)
      if (lev.ghost_blocks) lev.X_halo->exchange(v.r.data(), lev.n, W);
      S(v.r.data(), v.z.data());
      return;
    }
    residual<Pair>(lev);
    if (lev.ghost_blocks) lev.X_halo->exchange(v.t.data(), lev.n, W);
    S(v.t.data(), v.dz.data());
    for (size_t m = 0; m < n; ++m) v.z[m] += v.dz[m];
  }
  // t = r - A z (Pair: the real form of X_L - d v_L on pairs, [[X - s v, w v], [-w v, X - s v]])
  template <bool Pair>
  void residual(Level& lev) const {
    Vectors& v = Pair ? lev.pair : lev.one;
    if constexpr (Pair) {
      lev.halo->exchange(v.z.data(), lev.n, 2 * B);
      multiply_pair(lev.A, v.z.data(), v.t.data());
      const double s = shift_.real(), w = shift_.imag();
      for (int i = 0; i < lev.n; ++i) {
        const double g = lev.weight[i];
        double* t = v.t.data() + size_t(i) * 2 * B;
        const double *z = v.z.data() + size_t(i) * 2 * B, *r = v.r.data() + size_t(i) * 2 * B;
        for (int c = 0; c < B; ++c) {
          const double y1 = t[c] + g * (w * z[B + c] - s * z[c]), y2 = t[B + c] - g * (w * z[c] + s * z[B + c]);
          t[c] = r[c] - y1, t[B + c] = r[B + c] - y2;
        }
      }
    } else {
      lev.halo->exchange(v.z.data(), lev.n, B);
      multiply(lev.A, v.z.data(), v.t.data());
      const size_t n = size_t(lev.n) * B;
      for (size_t m = 0; m < n; ++m) v.t[m] = v.r[m] - v.t[m];
    }
  }

  // Solves approximately A_L z = r on level L (r in the level's r, result in its z).
  template <bool Pair>
  void cycle(int L) const {
    constexpr int W = Pair ? 2 * B : B;
    Level& lev = *levels_[L];
    Vectors& v = Pair ? lev.pair : lev.one;
    const bool coarsest = L + 1 == int(levels_.size());
    const int first = coarsest ? p_.coarse_sweeps : p_.pre_smooth;
    smooth<Pair>(lev, true);
    for (int s = 1; s < first; ++s) smooth<Pair>(lev, false);
    if (coarsest) return;
    Level& c = *levels_[L + 1];
    Vectors& cv = Pair ? c.pair : c.one;
    for (int k = 0; k < p_.cycles; ++k) {
      residual<Pair>(lev);
      restrict_width<W>(L, v.t.data(), cv.r.data());
      cycle<Pair>(L + 1);
      prolong_width<W>(L, cv.z.data(), v.z.data());
    }
    for (int s = 0; s < p_.post_smooth; ++s) smooth<Pair>(lev, false);
  }

  MultilevelParams p_;
  bool shifted_ = false;           // the values of update_shifted (apply_pair), not of update (apply)
  std::complex<double> shift_;     // their d
  int nnz_;
  std::vector<double> volume_;
  std::vector<int> row_ptr_;       // the fine pattern (fits)
  std::vector<size_t> col_slot_;
  std::vector<std::unique_ptr<Level>> levels_;
};

// Cycles kept for reuse by the systems of one pattern (a problem's bordered Hopf systems: one or two a
// Newton step, the same pattern each time, the values new): building a cycle's levels (their patterns,
// index maps and halo plans) costs about as much as updating its values (xfine: 0.34 s each a step).
// take() gives a kept cycle that no caller holds and that fits, else builds one (build()) and keeps it; a
// caller holds it while its shared_ptr lives and must update() it before use.
template <int B>
class MultilevelPool {
 public:
  template <class Build>
  std::shared_ptr<Multilevel<B>> take(const BlockMatrix<B>& fine, const MultilevelParams& p, Build&& build) {
    for (const std::shared_ptr<Multilevel<B>>& m : kept_)
      if (m.use_count() == 1 && m->fits(fine, p)) return m;
    kept_.push_back(build());
    return kept_.back();
  }
  size_t kept() const { return kept_.size(); }

 private:
  std::vector<std::shared_ptr<Multilevel<B>>> kept_;
};

}  // namespace hopf
