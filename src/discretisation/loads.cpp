#include "src/discretisation/loads.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace hopf {

namespace {

// Sums per-wall-face contributions (key, a, b, c) over all ranks in the order of the keys, so the
// totals are bitwise the same on any number of ranks.
std::array<double, 3> ordered_sum(const Comm& comm, const std::vector<double>& local) {
  const std::vector<double> all = comm.gather_all(local);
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
  const double pinf = E.config().inf[3];
  std::vector<double> parts;
  for (const Euler::WallFace& wf : E.wall_faces()) {
    const Euler::Face& f = E.faces()[wf.face];
    Cons<double> w0, w1;
    for (int v = 0; v < 4; ++v)
      w0[v] = w.data()[E.cell_slot()[wf.cell0] * 4 + v], w1[v] = w.data()[E.cell_slot()[wf.cell1] * 4 + v];
    const double dp = E.wall_pressure(wf, w0, w1) - pinf;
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
  const double pinf = E.config().inf[3];
  std::vector<double> local;
  for (const Euler::WallFace& wf : E.wall_faces()) {
    const Euler::Face& f = E.faces()[wf.face];
    Cons<double> w0, w1;
    for (int v = 0; v < 4; ++v)
      w0[v] = w.data()[E.cell_slot()[wf.cell0] * 4 + v], w1[v] = w.data()[E.cell_slot()[wf.cell1] * 4 + v];
    // order key: the global id of the wall cell follows the C round the airfoil
    local.insert(local.end(), {f.mx, f.my, (E.wall_pressure(wf, w0, w1) - pinf) / 0.5, double(E.cell_global()[wf.cell0])});
  }
  const std::vector<double> all = E.comm().gather_root(local);
  std::vector<WallPoint> out;
  for (size_t k = 0; k + 3 < all.size(); k += 4) out.push_back({all[k], all[k + 1], all[k + 2], int(all[k + 3])});
  std::sort(out.begin(), out.end(), [](const WallPoint& a, const WallPoint& b) { return a.global_face < b.global_face; });
  return out;
}

}  // namespace hopf
