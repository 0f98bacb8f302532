#pragma once
// Time-marching settings (case file section [march]; DESIGN.md s8).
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

void check(const MarchParams& p);  // throws hopf::Error naming the key

}  // namespace hopf
