#pragma once
// The distributed "fluid" of the Hopf toy problems (test_hopf_toy.cpp, test_trace_toy.cpp): a chain of
// `cells` cells of 4 unknowns split over the ranks, this rank holding global ids [first, first + n), each
// cell coupled to its neighbours on the same rank (block Jacobi across ranks, as the grid's BILU(0) is).
// The values: -2 I on the diagonal, -0.1 I to the next cell and +0.05 I to the one before (damped and
// nonsymmetric).
#include "mpi/comm.hpp"
#include "src/linalg/block_matrix.hpp"

namespace hopf {

inline BlockMatrix<4> toy_chain(const Comm& comm, int cells, int* first_out = nullptr) {
  const int first = cells * comm.rank() / comm.size(), n = cells * (comm.rank() + 1) / comm.size() - first;
  std::vector<std::vector<std::pair<size_t, int>>> cols(n);
  std::vector<size_t> slot(n);
  for (int c = 0; c < n; ++c) {
    slot[c] = size_t(c);
    for (int d : {c - 1, c, c + 1})
      if (d >= 0 && d < n) cols[c].push_back({size_t(d), d});
  }
  BlockMatrix<4> A = make_pattern<4>(cols, slot);
  for (int r = 0; r < A.rows; ++r)
    for (int k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k)
      A.val[k] = (k == A.diag[r] ? -2.0 : A.col_local[k] > r ? -0.1 : 0.05) * BlockMatrix<4>::Block::Identity();
  if (first_out) *first_out = first;
  return A;
}

}  // namespace hopf
