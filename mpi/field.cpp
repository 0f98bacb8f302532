#include "mpi/field.hpp"

#include <algorithm>
#include <cmath>

namespace hopf {

Field::Field(const Layout& layout, const Comm& comm, int nvar) : layout_(&layout), comm_(comm), nvar_(nvar) {
  for (int s = 0; s < int(layout.subs().size()); ++s)
    if (layout.subs()[s].rank == comm.rank()) {
      local_.push_back(s);
      subs_.emplace_back(layout.subs()[s].nci(), layout.subs()[s].ncj(), nvar);
    }
}

long long Field::local_cells() const {
  long long n = 0;
  for (const SubField& s : subs_) n += s.nci() * s.ncj();
  return n;
}

double Field::dot(const Field& o) const {
  double local = 0.0;
  for (int k = 0; k < local_count(); ++k) {
    const SubField &a = subs_[k], &b = o.subs_[k];
    for (int lj = 0; lj < a.ncj(); ++lj) {
      const double *pa = a.at(0, lj), *pb = b.at(0, lj);
      for (int m = 0; m < a.nci() * nvar_; ++m) local += pa[m] * pb[m];
    }
  }
  return comm_.sum(local);
}

double Field::norm2() const { return std::sqrt(dot(*this)); }

double Field::norm_inf() const {
  double m = 0.0;
  for (const SubField& a : subs_)
    for (int lj = 0; lj < a.ncj(); ++lj) {
      const double* p = a.at(0, lj);
      for (int q = 0; q < a.nci() * nvar_; ++q) m = std::max(m, std::abs(p[q]));
    }
  return comm_.max(m);
}

}  // namespace hopf
