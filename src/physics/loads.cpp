#include "src/physics/loads.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace hopf {

namespace {

// Sums per-wall-face contributions (key, a, b, c) over all ranks in the order of the keys, so the
// totals are bitwise the same on any number of ranks.
std::array<double, 3> ordered_sum(const Comm& comm, const std::vector<double>& local) {
  int n = int(local.size());
  std::vector<int> counts(comm.size()), displs(comm.size(), 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm.raw());
  for (int r = 1; r < comm.size(); ++r) displs[r] = displs[r - 1] + counts[r - 1];
  std::vector<double> all(size_t(displs.back()) + counts.back());
  MPI_Allgatherv(local.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, comm.raw());
  std::vector<size_t> order(all.size() / 4);
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return all[4 * a] < all[4 * b]; });
  std::array<double, 3> s{0, 0, 0};
  for (size_t k : order)
    for (int m = 0; m < 3; ++m) s[m] += all[4 * k + 1 + m];
  return s;
}

}  // namespace

Loads compute_loads(const Euler& E, const Field& w, double alpha_inf, double x_ea, double y_ea) {
  const double g = E.config().gamma, pinf = E.config().inf[3];
  std::vector<double> parts;
  for (const Euler::WallFace& wf : E.wall_faces()) {
    const Euler::Face& f = E.faces()[wf.face];
    Cons<double> w0, w1;
    for (int v = 0; v < 4; ++v)
      w0[v] = w.data()[E.cell_slot()[wf.cell0] * 4 + v], w1[v] = w.data()[E.cell_slot()[wf.cell1] * 4 + v];
    const double dp = wall_pressure(w0, w1, g) - pinf;
    // pressure pushes the body along minus its outward normal (the normal into the fluid)
    const double dfx = -dp * wf.sign * f.nx * f.S, dfy = -dp * wf.sign * f.ny * f.S;
    const double key = 2.0 * E.cell_global()[wf.cell0] + (wf.sign > 0 ? 0 : 1);
    parts.insert(parts.end(), {key, dfx, dfy, (f.mx - x_ea) * dfy - (f.my - y_ea) * dfx});  // moment counter-clockwise
  }
  const auto [fx, fy, mz] = ordered_sum(E.comm(), parts);
  const double q = 0.5;  // 1/2 rho U^2 c with rho = U = c = 1
  Loads L;
  L.CL = (-fx * std::sin(alpha_inf) + fy * std::cos(alpha_inf)) / q;
  L.CD = (fx * std::cos(alpha_inf) + fy * std::sin(alpha_inf)) / q;
  L.CM = -mz / q;  // nose-up (clockwise, raising the leading edge) positive
  return L;
}

std::vector<WallPoint> wall_cp(const Euler& E, const Field& w) {
  const double g = E.config().gamma, pinf = E.config().inf[3];
  std::vector<double> local;
  for (const Euler::WallFace& wf : E.wall_faces()) {
    const Euler::Face& f = E.faces()[wf.face];
    Cons<double> w0, w1;
    for (int v = 0; v < 4; ++v)
      w0[v] = w.data()[E.cell_slot()[wf.cell0] * 4 + v], w1[v] = w.data()[E.cell_slot()[wf.cell1] * 4 + v];
    // order key: the global id of the wall cell follows the C round the airfoil
    local.insert(local.end(), {f.mx, f.my, (wall_pressure(w0, w1, g) - pinf) / 0.5, double(E.cell_global()[wf.cell0])});
  }
  // gather on rank 0
  const MPI_Comm c = E.comm().raw();
  int n = int(local.size());
  std::vector<int> counts(E.comm().size()), displs(E.comm().size(), 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, c);
  std::vector<double> all;
  if (E.comm().root()) {
    for (int r = 1; r < E.comm().size(); ++r) displs[r] = displs[r - 1] + counts[r - 1];
    all.resize(displs.back() + counts.back());
  }
  MPI_Gatherv(local.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, c);
  std::vector<WallPoint> out;
  for (size_t k = 0; k + 3 < all.size(); k += 4) out.push_back({all[k], all[k + 1], all[k + 2], int(all[k + 3])});
  std::sort(out.begin(), out.end(), [](const WallPoint& a, const WallPoint& b) { return a.global_face < b.global_face; });
  return out;
}

}  // namespace hopf
