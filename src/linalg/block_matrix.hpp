#pragma once
// Block-CSR matrix over this rank's cells with fixed-size B x B blocks (B = 4 for the flow, 8 for
// the Hopf systems with real and imaginary parts interleaved per cell). Columns are ghosted-array
// slots: interior slots of this rank's cells, or halo slots of cells owned by other ranks. Every
// stored block is dense (structural zeros included). Within a row, this rank's columns come first in
// increasing local cell order, then the off-rank columns.
#include <Eigen/Dense>
#include <Eigen/StdVector>
#include <algorithm>
#include <vector>

namespace hopf {

template <int B>
struct BlockMatrix {
  using Block = Eigen::Matrix<double, B, B, Eigen::RowMajor>;
  using Vec = Eigen::Matrix<double, B, 1>;
  int rows = 0;
  std::vector<int> row_ptr{0};
  std::vector<size_t> col_slot;  // ghosted-array slot of the column's cell
  std::vector<int> col_local;    // local cell id, or -1 for a cell on another rank
  std::vector<int> diag;         // index of the diagonal block of each row
  std::vector<Block, Eigen::aligned_allocator<Block>> val;

  void set_zero() {
    for (Block& b : val) b.setZero();
  }
  // Index of column slot in row r (the pattern must contain it).
  int find(int r, size_t slot) const {
    for (int k = row_ptr[r]; k < row_ptr[r + 1]; ++k)
      if (col_slot[k] == slot) return k;
    return -1;
  }
  int nnz_blocks() const { return int(val.size()); }

  // Same pattern and values with B2 = 2B... (see hopf/), or any element-wise use: values only.
  template <int B2>
  BlockMatrix<B2> same_pattern() const {
    BlockMatrix<B2> m;
    m.rows = rows;
    m.row_ptr = row_ptr;
    m.col_slot = col_slot;
    m.col_local = col_local;
    m.diag = diag;
    m.val.assign(val.size(), BlockMatrix<B2>::Block::Zero());
    return m;
  }
};

// Builds a pattern from per-row lists of (slot, local id) pairs; duplicates merge.
template <int B>
BlockMatrix<B> make_pattern(const std::vector<std::vector<std::pair<size_t, int>>>& rows_cols,
                            const std::vector<size_t>& row_slot) {
  BlockMatrix<B> m;
  m.rows = int(rows_cols.size());
  for (int r = 0; r < m.rows; ++r) {
    auto cols = rows_cols[r];
    std::sort(cols.begin(), cols.end(), [](const auto& a, const auto& b) {
      const bool ra = a.second < 0, rb = b.second < 0;
      if (ra != rb) return rb;  // local columns first
      return ra ? a.first < b.first : a.second < b.second;
    });
    cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
    int d = -1;
    for (const auto& [slot, loc] : cols) {
      if (slot == row_slot[r]) d = int(m.col_slot.size());
      m.col_slot.push_back(slot);
      m.col_local.push_back(loc);
    }
    m.diag.push_back(d);
    m.row_ptr.push_back(int(m.col_slot.size()));
  }
  m.val.assign(m.col_slot.size(), BlockMatrix<B>::Block::Zero());
  return m;
}

// y = A x for x given on ghosted-array slots (halo already exchanged); y on local cells.
template <int B>
void multiply(const BlockMatrix<B>& A, const double* x_slots, double* y) {
  using Vec = typename BlockMatrix<B>::Vec;
  for (int r = 0; r < A.rows; ++r) {
    Vec acc = Vec::Zero();
    for (int k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k)
      acc.noalias() += A.val[k].lazyProduct(Eigen::Map<const Vec>(x_slots + A.col_slot[k] * B));
    Eigen::Map<Vec>(y + size_t(r) * B) = acc;
  }
}

// The same for two vectors at once, interleaved per slot (x1's B values, then x2's: a field of 2B values
// per slot, as the bordered Hopf systems lay out their real-form pairs); y interleaved likewise.
template <int B>
void multiply_pair(const BlockMatrix<B>& A, const double* x_slots, double* y) {
  using Vec = typename BlockMatrix<B>::Vec;
  for (int r = 0; r < A.rows; ++r) {
    Vec a1 = Vec::Zero(), a2 = Vec::Zero();
    for (int k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k) {
      const double* x = x_slots + A.col_slot[k] * 2 * B;
      a1.noalias() += A.val[k].lazyProduct(Eigen::Map<const Vec>(x));
      a2.noalias() += A.val[k].lazyProduct(Eigen::Map<const Vec>(x + B));
    }
    Eigen::Map<Vec>(y + size_t(r) * 2 * B) = a1;
    Eigen::Map<Vec>(y + size_t(r) * 2 * B + B) = a2;
  }
}

}  // namespace hopf
