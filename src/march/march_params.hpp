#pragma once
// Time-marching settings (case file section [march]; DESIGN.md s8).
#include "blocks/keys.hpp"

namespace hopf {

struct MarchParams {
  double dt = 0.125;              // real time step, in the time U t / c of DESIGN.md s1
  double inner_drop = 3.0;        // orders the unsteady residual falls in each real step (dual time)
  int max_inner = 25;             // pseudo-time iterations per real step at most
  double pseudo_cfl = 1e4;        // local pseudo-time step CFL (large: Newton on the BDF2 residual)
  double linear_tolerance = 0.01; // relative tolerance of each inner linear solve
  double pitch_deg = 0.001;       // initial pitch disturbance (small: the linear regime of the limiter; README)
  int cycles = 4;                 // length of a response, in cycles of 2 pi / period_omega
  double period_omega = 0.0;      // the frequency that defines a cycle; 0: hopf.omega_start
  double fit_skip_cycles = 1.0;   // cycles left out of the fit at the start (the impulsive transient)
  double bracket_width = 0.005;   // --bracket: bisect until (HI - LO) / LO is below this
};

template <class V>
void visit_keys(MarchParams& p, V& v) {  // [march]: not used by a sweep
  const unsigned f = kNoFingerprint;
  v.real("dt", p.dt, "real time step, in U t / c", positive(), f);
  v.real("inner_drop", p.inner_drop, "orders the unsteady residual falls in each real step (dual time)", positive(), f);
  v.integer("max_inner", p.max_inner, "pseudo-time iterations per real step at most", at_least(1), f);
  v.real("pseudo_cfl", p.pseudo_cfl, "pseudo-time CFL of the inner iterations", positive(), f);
  v.real("linear_tolerance", p.linear_tolerance, "relative tolerance of each inner linear solve", open(0, 1), f);
  v.real("pitch_deg", p.pitch_deg, "initial pitch disturbance, degrees (non-zero)",
         closed(-5, 5, "must be non-zero and within +-5 degrees"), f);
  v.integer("cycles", p.cycles, "length of a response, cycles of 2 pi / period_omega",
            at_least(2, "must be at least 2 (one is left out of the fit)"), f);
  v.real("period_omega", p.period_omega, "the frequency that defines a cycle; 0: hopf.omega_start",
         at_least(0, "must be >= 0 (0: hopf.omega_start)"), f);
  v.real("fit_skip_cycles", p.fit_skip_cycles, "cycles left out of the fit at the start", at_least(0), f);
  v.real("bracket_width", p.bracket_width, "--bracket: bisect until (HI - LO) / LO is below this", positive(), f);
}

void check(const MarchParams& p);  // throws hopf::Error naming the key

}  // namespace hopf
