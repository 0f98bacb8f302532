#include "src/discretisation/global_state.hpp"

namespace hopf {

std::vector<double> gather_state(const Euler& E, const Field& w) {
  const int n = E.local_cells();
  std::vector<double> local(size_t(n) * 5);
  for (int c = 0; c < n; ++c) {
    local[5 * c] = E.cell_global()[c];
    for (int v = 0; v < 4; ++v) local[5 * c + 1 + v] = w.data()[E.cell_slot()[c] * 4 + v];
  }
  const Comm& comm = E.comm();
  const std::vector<double> all = comm.gather_root(local);
  std::vector<double> state;
  if (comm.root()) {
    state.assign(size_t(E.layout().cells()) * 4, 0.0);
    for (size_t k = 0; k < all.size(); k += 5)
      for (int v = 0; v < 4; ++v) state[size_t(all[k]) * 4 + v] = all[k + 1 + v];
  }
  return state;
}

void scatter_state(const Euler& E, const std::vector<double>& global, Field& w) {
  std::vector<double> g = global;
  g.resize(size_t(E.layout().cells()) * 4);
  E.comm().broadcast(g);
  for (int c = 0; c < E.local_cells(); ++c)
    for (int v = 0; v < 4; ++v) w.data()[E.cell_slot()[c] * 4 + v] = g[size_t(E.cell_global()[c]) * 4 + v];
}

}  // namespace hopf
