#include "blocks/prolong.hpp"

#include <string>

#include "blocks/error.hpp"

namespace hopf {

std::vector<double> prolong_cells(const std::vector<Block>& coarse, const std::vector<Block>& fine,
                                  const std::vector<double>& v, int per_cell) {
  if (coarse.size() != fine.size())
    throw InternalError("prolongation: " + std::to_string(coarse.size()) + " coarse blocks, " + std::to_string(fine.size()) + " fine");
  size_t nc = 0, nf = 0;
  for (size_t b = 0; b < coarse.size(); ++b) {
    if (fine[b].nci() != 2 * coarse[b].nci() || fine[b].ncj() != 2 * coarse[b].ncj())
      throw InternalError("prolongation: block " + std::to_string(b) + " has " + std::to_string(fine[b].nci()) + " x " +
                  std::to_string(fine[b].ncj()) + " cells, not twice " + std::to_string(coarse[b].nci()) + " x " +
                  std::to_string(coarse[b].ncj()));
    nc += size_t(coarse[b].cells()), nf += size_t(fine[b].cells());
  }
  if (v.size() != nc * size_t(per_cell))
    throw InternalError("prolongation: " + std::to_string(v.size()) + " numbers for " + std::to_string(nc) + " coarse cells");
  std::vector<double> out(nf * size_t(per_cell), 0.0);
  size_t c0 = 0, f0 = 0;  // first cell of the block in each order
  for (size_t b = 0; b < coarse.size(); ++b) {
    const int ni = coarse[b].nci(), nj = coarse[b].ncj();
    auto at = [&](int i, int j) { return (c0 + size_t(j) * ni + i) * per_cell; };
    for (int J = 0; J < 2 * nj; ++J)
      for (int I = 0; I < 2 * ni; ++I) {
        const int i = I / 2, j = J / 2, in = I % 2 ? i + 1 : i - 1, jn = J % 2 ? j + 1 : j - 1;
        const bool hi = in >= 0 && in < ni, hj = jn >= 0 && jn < nj;
        const double wi = hi ? 0.75 : 1.0, wj = hj ? 0.75 : 1.0;
        const size_t o = (f0 + size_t(J) * 2 * ni + I) * per_cell;
        for (int k = 0; k < per_cell; ++k) {
          double s = wi * wj * v[at(i, j) + k];
          if (hi) s += (1 - wi) * wj * v[at(in, j) + k];
          if (hj) s += wi * (1 - wj) * v[at(i, jn) + k];
          if (hi && hj) s += (1 - wi) * (1 - wj) * v[at(in, jn) + k];
          out[o + k] = s;
        }
      }
    c0 += size_t(coarse[b].cells()), f0 += size_t(fine[b].cells());
  }
  return out;
}

}  // namespace hopf
