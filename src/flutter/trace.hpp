#pragma once
// hopf trace: the flutter boundary followed through the (Mach, Ubar) plane by pseudo-arclength
// continuation of the general Hopf system with Mach as its second parameter (src/hopf/continuation.hpp;
// MovingEquilibrium's Mach derivatives), so that a boundary turning back on itself (several flutter
// speeds at one Mach number) is followed, its folds (where dMach/ds changes sign) located and reported,
// where a Mach sweep can only jump. The first point is solve_point's at mach_from (inverse power start);
// every point after it continues from the ones before. Zero incidence runs the general system too
// (it reproduces the reduced one's Ubar to 1e-10: tests/test_general_hopf.cpp).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "src/flutter/model.hpp"
#include "src/flutter/sweep.hpp"
#include "src/hopf/continuation.hpp"

namespace hopf {

struct FlutterTrace {
  std::vector<SweepPoint> points;  // in trace order (arclength), a restart's earlier points first
  std::vector<CurveFold> folds;    // nu = Mach, mu = Ubar
  bool reached_end = false;        // the last point lies at mach_to
  std::string reason;              // why the trace stopped
  double wall_s = 0;
};

// Called on every rank after each new point and each fold.
using TraceCallback = std::function<void(const FlutterTrace&)>;

// From mach_from towards mach_to (either order), or on from the points of `done` (a restart: the trace
// continues from its last three points with its last step). progress: lines on rank 0. Throws hopf::Error
// where the first point does not converge or the settings cannot be traced (flow.farfield_vortex).
// Collective.
FlutterTrace run_trace(const ModelParams& base, const TraceParams& tp, double mach_from, double mach_to,
                       std::shared_ptr<const Layout> layout, const Comm& comm, FlutterTrace done = {},
                       const TraceCallback& on_change = {}, bool progress = true);

}  // namespace hopf
