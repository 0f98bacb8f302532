#include "src/structure/grid_motion.hpp"

#include <cmath>

#include "src/structure/structure_model.hpp"

namespace hopf {

GridState moved_grid(const std::vector<Block>& reference, const Eigen::Vector4d& ws, double x_ea, double y_ea) {
  GridState g = GridState::at_rest(reference);
  if (ws == Eigen::Vector4d::Zero()) return g;  // the points as they are (the rotation by 0 would round them)
  const double h = ws[kH], hd = ws[kHdot], a = ws[kAlpha], ad = ws[kAlphadot];
  const double c = std::cos(a), s = std::sin(a);
  for (size_t b = 0; b < reference.size(); ++b) {
    const Block& R = reference[b];
    Block& P = g.points[b];
    for (size_t k = 0; k < R.x.size(); ++k) {
      const double dx = R.x[k] - x_ea, dy = R.y[k] - y_ea;
      P.x[k] = c * dx + s * dy + x_ea;
      P.y[k] = -s * dx + c * dy + y_ea + h;
      g.xdot[b][k] = ad * (P.y[k] - y_ea - h);
      g.ydot[b][k] = -ad * (P.x[k] - x_ea) + hd;
    }
  }
  return g;
}

}  // namespace hopf
