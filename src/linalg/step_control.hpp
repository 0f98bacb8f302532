#pragma once
// The damped-Newton step control shared by the steady solver (pseudo-time CFL), the inner iterations
// of time marching (pseudo-time CFL) and Newton on the Hopf system (relaxation psi, eq. 26): a scale
// on the step, cut after a rejected step (a non-physical state, a non-finite or much larger residual),
// grown again after an accepted one, and a floor below which the solver gives up and says why.
#include <algorithm>

namespace hopf {

struct StepControl {
  double scale = 1.0;      // multiplies the step: the CFL number's factor, or psi itself
  double shrink = 0.25;    // after a rejected step
  double grow = 1.0;       // after an accepted step, up to max_scale
  double max_scale = 1.0;
  double floor = 0.0;      // the smallest step size worth trying

  // A rejected step of the given size (scale times the solver's base): cut the scale; false when the
  // next try, shrink times that size, would fall below the floor (give up).
  bool reject(double size) {
    scale *= shrink;
    return shrink * size >= floor;
  }
  void accept() { scale = std::min(max_scale, scale * grow); }
};

}  // namespace hopf
