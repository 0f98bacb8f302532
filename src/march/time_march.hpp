#pragma once
// Coupled time-accurate responses of the Euler / pitch-plunge system dw/dt = R(w, Ubar) (eq. 11-13)
// by dual time stepping (DESIGN.md s8). Each real step solves the second-order backward difference
//   R*(w) = R(w) - (a0 w + a1 w^n + a2 w^{n-1}) / dt = 0,   (a0, a1, a2) = (3/2, -2, 1/2)
// (backward Euler, (1, -1, 0), for the first step) by pseudo-time iterations until |R*| has fallen by
// MarchParams::inner_drop orders, fluid and structure each. One inner iteration:
//   1. the grid follows the structure (eq. 9-10: positions and speeds from w_s);
//   2. fluid: (a0/dt + 1/dtau_i - A_ff) dw_f = R*_f, exact A_ff (Newton-Krylov), BILU(0) of the
//      modified-order matrix preconditioning (the steady solver's system, implicit.hpp);
//   3. structure: the loads of the new w_f, then (a0/dt - A_ss(w_s)) dw_s = R*_s, a Newton step on eq. (8)
//      (exact in one step when eq. 8 is linear; the cubic pitch spring of structure.k_alpha3 is not).
// The coupling is thus converged by the inner iterations (strongly coupled, partitioned). Grid
// motion is rigid, so cell areas do not change and the geometric conservation law holds exactly.
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "src/march/march_params.hpp"
#include "src/march/response_fit.hpp"
#include "src/discretisation/euler.hpp"
#include "src/solvers/steady_params.hpp"
#include "src/structure/structure_model.hpp"

namespace hopf {

struct MarchSample {
  double t, h, alpha, CL, CM;
  int inner;               // pseudo-time iterations of the step that ended here
  double drop;             // orders the fluid's unsteady residual fell in it
};

struct MarchResult {
  bool ok = false;
  std::string reason;
  std::vector<MarchSample> history;  // t = 0 first
  long long linear_iterations = 0;
  long long inner_iterations = 0;
  int steps_not_converged = 0;       // real steps that reached max_inner before inner_drop
  double wall_s = 0;
};

using MarchMonitor = std::function<void(int step, const MarchSample&)>;

// From the fluid state wf (on the grid at rest, e.g. the steady state) and the structure ws0, march
// `steps` real steps at Ubar. reference: the grid at rest; alpha_inf the free-stream direction.
// Collective; E's grid is left at rest.
MarchResult time_march(Euler& E, const StructureModel& S, const std::vector<Block>& reference, Field& wf,
                       Eigen::Vector4d ws0, double alpha_inf, double ubar, int steps, const MarchParams& p,
                       const SteadyParams& sp, const MarchMonitor& monitor = {});

// The growth rate and frequency of a response: fit_response on its pitch and plunge histories, the
// first p.fit_skip_cycles cycles of length `period` left out.
ResponseFit fit_march(const MarchResult& m, const MarchParams& p, double period);

// Bisection for the flutter speed: growth(ubar) > 0 unstable. The ends are evaluated first and must
// bracket (growth(lo) < 0 < growth(hi)); halves until (hi - lo) / lo < width; ubar_flutter is the
// zero of the straight line through the last bracket's growth rates.
struct BracketRun {
  double ubar, growth;
};
struct BracketResult {
  bool ok = false;
  std::string reason;
  double lo = 0, hi = 0, ubar_flutter = 0;
  std::vector<BracketRun> runs;
};
BracketResult bisect_flutter(double lo, double hi, double width, const std::function<double(double)>& growth);

}  // namespace hopf
