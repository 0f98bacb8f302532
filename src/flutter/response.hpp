#pragma once
// Time-marching responses of the coupled model (DESIGN.md s8), the baseline the Hopf point is checked
// against: one response from the equilibrium with a small pitch disturbance, its growth rate and
// frequency; a bisection on Ubar for the time-marching flutter speed; responses either side of a
// computed boundary (the paper's Figs. 9 and 11).
#include <string>
#include <vector>

#include "src/flutter/model.hpp"
#include "src/march/march_params.hpp"
#include "src/march/time_march.hpp"

namespace hopf {

struct Response {
  double ubar = 0;
  MarchResult run;  // the pitch / plunge / load history
  ResponseFit fit;  // growth rate and frequency (fit_march)
  Settling settled; // the last two cycles' amplitudes (limit cycles); state "diverged" when the march failed
  bool ok() const { return run.ok && fit.ok; }
  bool decays() const { return fit.growth_rate < 0; }
};

// Real steps per cycle of 2 pi / omega at march.dt. Throws hopf::Error naming the keys for omega <= 0
// or fewer than 8 steps a cycle.
int steps_per_cycle(const MarchParams& march, double omega);

// One response at ubar from w0 (left unchanged; the model's steady state unless given) with the
// pitch disturbance march.pitch_deg, `cycles` cycles of per_cycle steps. progress: a line every
// quarter cycle and one at the end on rank 0. Collective.
Response respond(CoupledModel& m, const MarchParams& march, double ubar, int per_cycle, int cycles, bool progress = true,
                 const Field* w0 = nullptr);

// Bisection on Ubar between lo and hi for the time-marching flutter speed (bisect_flutter), one
// response per evaluation; after_run(response, index) is called after each (e.g. to write it).
struct FlutterSearch {
  BracketResult bracket;
  std::vector<Response> runs;
};
FlutterSearch bracket_flutter(CoupledModel& m, const MarchParams& march, double lo, double hi, int per_cycle, int cycles,
                              const std::function<void(const Response&, int)>& after_run = {}, bool progress = true);

// Responses either side of a computed boundary: at (1 - margin) and (1 + margin) Ubar* of each point.
struct BoundaryPoint {
  double mach, ubar, omega;
};
struct BoundaryCheck {
  BoundaryPoint at;
  double ubar;       // where the response was run
  Response response;
  bool agrees() const { return response.ok() && response.decays() == (ubar < at.ubar); }
};
// The model at each point's Mach number (base's Mach replaced), march.period_omega set to the point's
// omega, march.cycles cycles. Collective.
std::vector<BoundaryCheck> check_boundary(const ModelParams& base, const MarchParams& march,
                                          const std::vector<BoundaryPoint>& points, double margin,
                                          std::shared_ptr<const Layout> layout, const Comm& comm, bool progress = true);

}  // namespace hopf
