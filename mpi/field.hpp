#pragma once
// Distributed cell fields: for each sub-block this rank owns, nvar values per cell with kGhosts
// ghost layers on every side (corner ghosts unused). Interior cells are the unknowns. All local
// sub-blocks share one contiguous array, so a cell (interior or ghost) is one "slot" index.
#include <vector>

#include "blocks/layout.hpp"
#include "mpi/comm.hpp"

namespace hopf {

// Index arithmetic of one sub-block's ghosted array (no data).
struct SubShape {
  int nci = 0, ncj = 0;
  int row() const { return nci + 2 * kGhosts; }
  size_t slots() const { return size_t(nci + 2 * kGhosts) * (ncj + 2 * kGhosts); }
  // cell (li, lj), li in [-kGhosts, nci + kGhosts)
  size_t slot(int li, int lj) const { return size_t(lj + kGhosts) * row() + (li + kGhosts); }
};

// A view of one sub-block's values inside a Field.
class SubField {
 public:
  SubField(SubShape s, int nvar, double* base) : shape_(s), nvar_(nvar), base_(base) {}
  int nci() const { return shape_.nci; }
  int ncj() const { return shape_.ncj; }
  int nvar() const { return nvar_; }
  const SubShape& shape() const { return shape_; }
  size_t offset(int li, int lj) const { return shape_.slot(li, lj) * nvar_; }
  double* at(int li, int lj) { return base_ + offset(li, lj); }
  const double* at(int li, int lj) const { return base_ + offset(li, lj); }
  double* data() { return base_; }
  const double* data() const { return base_; }

 private:
  SubShape shape_;
  int nvar_;
  double* base_;
};

class Field {
 public:
  Field(const Layout& layout, const Comm& comm, int nvar);
  Field(const Field& o);
  Field& operator=(const Field& o);
  const Layout& layout() const { return *layout_; }
  const Comm& comm() const { return comm_; }
  int nvar() const { return nvar_; }
  // This rank's sub-blocks, in layout order: local index k <-> global sub-block local_subs()[k].
  const std::vector<int>& local_subs() const { return local_; }
  SubField sub(int k) { return SubField(shapes_[k], nvar_, data_.data() + base_[k] * nvar_); }
  const SubField sub(int k) const {
    return SubField(shapes_[k], nvar_, const_cast<double*>(data_.data()) + base_[k] * nvar_);
  }
  int local_count() const { return int(shapes_.size()); }
  long long local_cells() const;
  // Absolute slot of cell (li, lj) of local sub-block k; values at data() + slot * nvar.
  size_t slot(int k, int li, int lj) const { return base_[k] + shapes_[k].slot(li, lj); }
  size_t slots() const { return data_.size() / nvar_; }
  double* data() { return data_.data(); }
  const double* data() const { return data_.data(); }

  template <class F>  // f(k, li, lj, double* values) over interior cells of every local sub-block
  void for_each_cell(F&& f) {
    for (int k = 0; k < local_count(); ++k)
      for (int lj = 0; lj < shapes_[k].ncj; ++lj)
        for (int li = 0; li < shapes_[k].nci; ++li) f(k, li, lj, data_.data() + slot(k, li, lj) * nvar_);
  }

  double dot(const Field& o) const;  // over interior cells of all ranks
  double norm2() const;              // sqrt(dot(*this))
  double norm_inf() const;

 private:
  const Layout* layout_;
  Comm comm_;
  int nvar_;
  std::vector<int> local_;
  std::vector<SubShape> shapes_;
  std::vector<size_t> base_;  // first slot of each local sub-block
  std::vector<double> data_;
};

}  // namespace hopf
