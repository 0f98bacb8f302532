#include "mpi/field.hpp"

#include <algorithm>
#include <cmath>

namespace hopf {

Field::Field(const Layout& layout, const Comm& comm, int nvar) : layout_(&layout), comm_(comm), nvar_(nvar) {
  size_t n = 0;
  for (int s = 0; s < int(layout.subs().size()); ++s)
    if (layout.subs()[s].rank == comm.rank()) {
      local_.push_back(s);
      shapes_.push_back({layout.subs()[s].nci(), layout.subs()[s].ncj()});
      base_.push_back(n);
      n += shapes_.back().slots();
    }
  data_.assign(n * nvar, 0.0);
}

Field::Field(const Field& o) = default;
Field& Field::operator=(const Field& o) = default;

long long Field::local_cells() const {
  long long n = 0;
  for (const SubShape& s : shapes_) n += (long long)s.nci * s.ncj;
  return n;
}

double Field::dot(const Field& o) const {
  double local = 0.0;
  for (int k = 0; k < local_count(); ++k)
    for (int lj = 0; lj < shapes_[k].ncj; ++lj) {
      const double *pa = data_.data() + slot(k, 0, lj) * nvar_, *pb = o.data_.data() + slot(k, 0, lj) * nvar_;
      for (int m = 0; m < shapes_[k].nci * nvar_; ++m) local += pa[m] * pb[m];
    }
  return comm_.sum(local);
}

double Field::norm2() const { return std::sqrt(dot(*this)); }

double Field::norm_inf() const {
  double m = 0.0;
  for (int k = 0; k < local_count(); ++k)
    for (int lj = 0; lj < shapes_[k].ncj; ++lj) {
      const double* p = data_.data() + slot(k, 0, lj) * nvar_;
      for (int q = 0; q < shapes_[k].nci * nvar_; ++q) m = std::max(m, std::abs(p[q]));
    }
  return comm_.max(m);
}

}  // namespace hopf
