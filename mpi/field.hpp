#pragma once
// Distributed cell fields: for each sub-block this rank owns, nvar values per cell with kGhosts
// ghost layers on every side (corner ghosts unused). Interior cells are the unknowns.
#include <vector>

#include "blocks/layout.hpp"
#include "mpi/comm.hpp"

namespace hopf {

class SubField {
 public:
  SubField(int nci, int ncj, int nvar)
      : nci_(nci), ncj_(ncj), nvar_(nvar), data_(size_t(nci + 2 * kGhosts) * (ncj + 2 * kGhosts) * nvar, 0.0) {}
  int nci() const { return nci_; }
  int ncj() const { return ncj_; }
  int nvar() const { return nvar_; }
  // offset of cell (li, lj), li in [-kGhosts, nci + kGhosts)
  size_t offset(int li, int lj) const {
    return (size_t(lj + kGhosts) * (nci_ + 2 * kGhosts) + (li + kGhosts)) * nvar_;
  }
  double* at(int li, int lj) { return data_.data() + offset(li, lj); }
  const double* at(int li, int lj) const { return data_.data() + offset(li, lj); }
  double* data() { return data_.data(); }
  const double* data() const { return data_.data(); }

 private:
  int nci_, ncj_, nvar_;
  std::vector<double> data_;
};

class Field {
 public:
  Field(const Layout& layout, const Comm& comm, int nvar);
  const Layout& layout() const { return *layout_; }
  const Comm& comm() const { return comm_; }
  int nvar() const { return nvar_; }
  // This rank's sub-blocks, in layout order: local index k <-> global sub-block local_subs()[k].
  const std::vector<int>& local_subs() const { return local_; }
  SubField& sub(int k) { return subs_[k]; }
  const SubField& sub(int k) const { return subs_[k]; }
  int local_count() const { return int(subs_.size()); }
  long long local_cells() const;

  template <class F>  // f(k, li, lj, double* values) over interior cells of every local sub-block
  void for_each_cell(F&& f) {
    for (int k = 0; k < local_count(); ++k)
      for (int lj = 0; lj < subs_[k].ncj(); ++lj)
        for (int li = 0; li < subs_[k].nci(); ++li) f(k, li, lj, subs_[k].at(li, lj));
  }

  double dot(const Field& o) const;  // over interior cells of all ranks
  double norm2() const;              // sqrt(dot(*this))
  double norm_inf() const;

 private:
  const Layout* layout_;
  Comm comm_;
  int nvar_;
  std::vector<int> local_;
  std::vector<SubField> subs_;
};

}  // namespace hopf
