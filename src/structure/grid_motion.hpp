#pragma once
// Rigid grid motion for a structural state (h, hdot, alpha, alphadot): eq. (9) as printed,
//   x = cos(a) (x0 - x_ea) + sin(a) (y0 - y_ea) + x_ea,   y = -sin(a) (x0 - x_ea) + cos(a) (y0 - y_ea) + y_ea + h,
// (alpha > 0 raises the leading edge, h > 0 raises the airfoil) and its time derivative for the speeds
//   xdot = alphadot (y - y_ea - h),   ydot = -alphadot (x - x_ea) + hdot
// (eq. 10 as printed leaves out hdot and the axis offset; DESIGN.md s1).
#include <Eigen/Dense>
#include <vector>

#include "src/physics/grid_state.hpp"

namespace hopf {

GridState moved_grid(const std::vector<Block>& reference, const Eigen::Vector4d& ws, double x_ea, double y_ea);

}  // namespace hopf
