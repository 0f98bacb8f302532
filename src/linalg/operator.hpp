#pragma once
// y = A x for a distributed block matrix, with x, y over this rank's cells: x is placed on the
// ghosted slots, its halo exchanged, then the local block rows multiply.
#include <Eigen/Dense>

#include "mpi/halo.hpp"
#include "src/linalg/block_matrix.hpp"

namespace hopf {

template <int B>
class MatrixOperator {
 public:
  MatrixOperator(const BlockMatrix<B>& A, const HaloPlan& halo, const std::vector<size_t>& cell_slot, Field buf)
      : A_(A), halo_(halo), slot_(cell_slot), buf_(std::move(buf)) {}
  void operator()(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
    for (size_t c = 0; c < slot_.size(); ++c)
      for (int k = 0; k < B; ++k) buf_.data()[slot_[c] * B + k] = x[c * B + k];
    exchange_halo(halo_, buf_);
    y.resize(x.size());
    multiply(A_, buf_.data(), y.data());
  }

 private:
  const BlockMatrix<B>& A_;
  const HaloPlan& halo_;
  const std::vector<size_t>& slot_;
  mutable Field buf_;
};

}  // namespace hopf
