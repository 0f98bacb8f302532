#pragma once
// Block ILU(0) of this rank's part of a block matrix: block Jacobi across ranks (off-rank columns
// are dropped), no fill inside. A true block factorisation: pivots are dense B x B inverses.
//   for each row i, for each k < i in row i:   A_ik <- A_ik D_k^-1
//                   for each j > k in row i also in row k:   A_ij <- A_ij - A_ik A_kj
//   D_i = A_ii (updated), stored inverted.
// Apply: forward solve with unit lower L, backward with U (D^-1 on the diagonal).
// Scalar: double, or std::complex<double> for ComplexFormBILU0 below.
#include <complex>
#include <stdexcept>
#include <string>

#include "blocks/error.hpp"
#include "src/linalg/block_matrix.hpp"

namespace hopf {

// Thrown by the factorisation when a pivot block is singular: the local row where it happened.
struct SingularPivot : SolveError {
  explicit SingularPivot(int r, const std::string& what = "")
      : SolveError(what.empty() ? "BILU0: singular pivot block at local row " + std::to_string(r) : what), row(r) {}
  int row;
};

template <int B, class Scalar = double>
class BILU0 {
 public:
  using Block = Eigen::Matrix<Scalar, B, B, Eigen::RowMajor>;
  using Vec = Eigen::Matrix<Scalar, B, 1>;

  BILU0() = default;
  explicit BILU0(const BlockMatrix<B>& A) { factor(A); }

  void factor(const BlockMatrix<B>& A) {
    factor(A, [&](int, int k) { return Block(A.val[k]); });
  }
  // The factorisation of the matrix on A's pattern whose block k (of row r) is block_of(r, k), B x B of Scalar.
  template <int BA, class F>
  void factor(const BlockMatrix<BA>& A, F&& block_of) {
    n_ = A.rows;
    row_ptr_.assign(n_ + 1, 0);
    col_.clear();
    val_.clear();
    for (int r = 0; r < n_; ++r) {  // keep the local columns only
      for (int k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k)
        if (A.col_local[k] >= 0) col_.push_back(A.col_local[k]), val_.push_back(block_of(r, k));
      row_ptr_[r + 1] = int(col_.size());
    }
    diag_.assign(n_, -1);
    for (int r = 0; r < n_; ++r)
      for (int k = row_ptr_[r]; k < row_ptr_[r + 1]; ++k)
        if (col_[k] == r) diag_[r] = k;
    for (int i = 0; i < n_; ++i) {
      if (diag_[i] < 0) throw InternalError("BILU0: row " + std::to_string(i) + " has no diagonal block");
      for (int p = row_ptr_[i]; p < diag_[i]; ++p) {
        const int k = col_[p];
        val_[p] = val_[p].lazyProduct(val_[diag_[k]]).eval();  // A_ik D_k^-1 (D_k stored inverted); eval: aliasing
        // A_ij -= A_ik A_kj for j > k present in both rows (both sorted by column)
        int q = diag_[k] + 1, s = p + 1;
        while (q < row_ptr_[k + 1] && s < row_ptr_[i + 1]) {
          if (col_[q] < col_[s]) ++q;
          else if (col_[q] > col_[s]) ++s;
          else val_[s].noalias() -= val_[p].lazyProduct(val_[q]), ++q, ++s;
        }
      }
      const Block d = val_[diag_[i]];
      Eigen::FullPivLU<Block> lu(d);
      // Eigen's default threshold, set: inverse() copies the decomposition, threshold member and all (unset, GCC
      // warns that it may be read uninitialised)
      lu.setThreshold(Eigen::NumTraits<typename Block::RealScalar>::epsilon() * B);
      if (!lu.isInvertible())
        throw SingularPivot(i);
      val_[diag_[i]] = lu.inverse();
    }
  }

  // z = (LU)^-1 r, on local cells
  void apply(const Scalar* r, Scalar* z) const {
    for (int i = 0; i < n_; ++i) {  // L y = r
      Vec acc = Eigen::Map<const Vec>(r + size_t(i) * B);
      for (int p = row_ptr_[i]; p < diag_[i]; ++p) acc.noalias() -= val_[p].lazyProduct(Eigen::Map<const Vec>(z + size_t(col_[p]) * B));
      Eigen::Map<Vec>(z + size_t(i) * B) = acc;
    }
    for (int i = n_ - 1; i >= 0; --i) {  // U z = y
      Vec acc = Eigen::Map<const Vec>(z + size_t(i) * B);
      for (int p = diag_[i] + 1; p < row_ptr_[i + 1]; ++p)
        acc.noalias() -= val_[p].lazyProduct(Eigen::Map<const Vec>(z + size_t(col_[p]) * B));
      Eigen::Map<Vec>(z + size_t(i) * B) = val_[diag_[i]].lazyProduct(acc);
    }
  }

  // For tests: the factor blocks of row i (L below the diagonal, D^-1 on it, U above).
  const Block& block(int i, int j) const {
    for (int p = row_ptr_[i]; p < row_ptr_[i + 1]; ++p)
      if (col_[p] == j) return val_[p];
    throw InternalError("BILU0: no block there");
  }
  int rows() const { return n_; }
  // The factors' structure and blocks (row by row, local columns sorted; D^-1 at diag(i)).
  const std::vector<int>& row_ptr() const { return row_ptr_; }
  const std::vector<int>& col() const { return col_; }
  const std::vector<int>& diag() const { return diag_; }
  const Block& value(int p) const { return val_[size_t(p)]; }
  // Frees the blocks (a caller that has copied them in another layout).
  void release_values() { val_ = {}; }

 private:
  int n_ = 0;
  std::vector<int> row_ptr_, col_, diag_;
  std::vector<Block, Eigen::aligned_allocator<Block>> val_;
};

// BILU(0) of a real-form matrix whose 8x8 blocks all have the form [[X, Y], [-Y, X]] (the bordered Hopf
// systems' fluid block, A - i omega I in real form, and any shift of its diagonal): such blocks form an
// algebra isomorphic to the complex 4x4 matrices, [[X, Y], [-Y, X]] (u, v) = (X u + Y v, X v - Y u) being
// (X - i Y)(u + i v), so its ILU(0) is the complex ILU(0) of the blocks X - i Y, the same map in exact
// arithmetic in half the memory (32 doubles a block, not 64) at the same number of operations: the
// triangular solves, which read every factor block once, move half the bytes. Vectors as BlockMatrix<8>'s:
// per cell the real half (4 values), then the imaginary half (4).
class ComplexFormBILU0 {
 public:
  using Complex = std::complex<double>;
  // Whether every block of A has that form (exactly: the bordered systems build it so).
  static bool has_complex_form(const BlockMatrix<8>& A) {
    for (const BlockMatrix<8>::Block& b : A.val)
      if (b.topLeftCorner<4, 4>() != b.bottomRightCorner<4, 4>() || b.topRightCorner<4, 4>() != -b.bottomLeftCorner<4, 4>())
        return false;
    return true;
  }
  void factor(const BlockMatrix<8>& A) {
    re_ = {}, im_ = {};  // the last factors freed first
    ilu_.factor(A, [&](int, int k) {
      const BlockMatrix<8>::Block& b = A.val[k];
      return BILU0<4, Complex>::Block(b.topLeftCorner<4, 4>().cast<Complex>() - Complex(0, 1) * b.topRightCorner<4, 4>().cast<Complex>());
    });
    split();
  }
  // The same for the blocks A_ij - d I delta_ij (d = s + i w: the real form [[A - s I, w I], [-w I, A - s I]] on
  // the diagonal), from the 4x4 matrix A without the 8x8 one.
  // (weight: row r's diagonal takes d weight[r], a multilevel cycle's coarse levels; empty: 1)
  void factor(const BlockMatrix<4>& A, Complex d, const std::vector<double>& weight = {}) {
    re_ = {}, im_ = {};  // the last factors freed first
    ilu_.factor(A, [&](int r, int k) {
      BILU0<4, Complex>::Block b = A.val[k].cast<Complex>();
      if (k == A.diag[r]) b.diagonal().array() -= weight.empty() ? d : d * weight[size_t(r)];
      return b;
    });
    split();
  }
  // z = (LU)^-1 r, on local cells (8 values each: the real half u, then the imaginary half v). The
  // complex block products in real arithmetic on the blocks' real and imaginary parts, which the
  // pairs' layout needs no conversion for: (Re + i Im)(u + i v) = (Re u - Im v) + i (Re v + Im u).
  void apply(const double* r, double* z) const {
    using Vec4 = Eigen::Vector4d;
    const int n = ilu_.rows();
    const std::vector<int>&row_ptr = ilu_.row_ptr(), &col = ilu_.col(), &diag = ilu_.diag();
    for (int i = 0; i < n; ++i) {  // L y = r
      Vec4 au = Eigen::Map<const Vec4>(r + size_t(i) * 8), av = Eigen::Map<const Vec4>(r + size_t(i) * 8 + 4);
      for (int p = row_ptr[i]; p < diag[i]; ++p) subtract_product(p, z + size_t(col[p]) * 8, au, av);
      Eigen::Map<Vec4>(z + size_t(i) * 8) = au, Eigen::Map<Vec4>(z + size_t(i) * 8 + 4) = av;
    }
    for (int i = n - 1; i >= 0; --i) {  // U z = y
      Vec4 au = Eigen::Map<const Vec4>(z + size_t(i) * 8), av = Eigen::Map<const Vec4>(z + size_t(i) * 8 + 4);
      for (int p = diag[i] + 1; p < row_ptr[i + 1]; ++p) subtract_product(p, z + size_t(col[p]) * 8, au, av);
      const int d = diag[i];
      Eigen::Map<Vec4>(z + size_t(i) * 8) = re_[d].lazyProduct(au) - im_[d].lazyProduct(av);
      Eigen::Map<Vec4>(z + size_t(i) * 8 + 4) = re_[d].lazyProduct(av) + im_[d].lazyProduct(au);
    }
  }
  int rows() const { return ilu_.rows(); }

 private:
  // (au, av) -= block p times the pair x (its real half, then its imaginary half)
  void subtract_product(int p, const double* x, Eigen::Vector4d& au, Eigen::Vector4d& av) const {
    const Eigen::Map<const Eigen::Vector4d> u(x), v(x + 4);
    au.noalias() -= re_[p].lazyProduct(u) - im_[p].lazyProduct(v);
    av.noalias() -= re_[p].lazyProduct(v) + im_[p].lazyProduct(u);
  }
  // The factor blocks split into real and imaginary parts (column-major: a product is four columns'
  // multiply-adds) and the complex ones freed. (Rewriting each complex block in its own place as the two
  // parts, which saves the moment both are held, ran 1.4x slower: measured, not understood.)
  void split() {
    const size_t nb = ilu_.col().size();
    re_.resize(nb), im_.resize(nb);
    for (size_t p = 0; p < nb; ++p) re_[p] = ilu_.value(int(p)).real(), im_[p] = ilu_.value(int(p)).imag();
    ilu_.release_values();
  }
  BILU0<4, Complex> ilu_;  // the factorisation (its structure; the blocks are in re_, im_)
  std::vector<Eigen::Matrix4d, Eigen::aligned_allocator<Eigen::Matrix4d>> re_, im_;
};

}  // namespace hopf
