#pragma once
// The flutter library: what the command line, the Python module, the tests and the benchmarks call.
//   model.hpp     the coupled model at one Mach number (steady state w0 + the problem linearised about it)
//   start.hpp     the Hopf start (linear theory + inverse power, eq. 29-30) and the spectral restart
//   point.hpp     the Hopf point at one Mach number (Newton on R_A, eq. 26-28)
//   spectrum.hpp  eigenvalues of the coupled Jacobian (dense, shift-invert Arnoldi)
//   sweep.hpp     the flutter boundary over a Mach list (continuation, step control, check_lowest)
//   levels.hpp    the boundary on several grid levels, Richardson extrapolation and the GCI error band
//   trace.hpp     the flutter boundary followed by arclength in (Mach, Ubar): folds, boundaries that turn back
//   response.hpp  time-marching responses, the bracket search on Ubar, the boundary check
//   vg.hpp        damping diagrams: the aeroelastic modes followed along Ubar
//   criticality.hpp  the first Lyapunov coefficient: super- or subcritical, limit-cycle amplitudes
#include "src/flutter/criticality.hpp"
#include "src/flutter/levels.hpp"
#include "src/flutter/model.hpp"
#include "src/flutter/point.hpp"
#include "src/flutter/response.hpp"
#include "src/flutter/spectrum.hpp"
#include "src/flutter/start.hpp"
#include "src/flutter/sweep.hpp"
#include "src/flutter/trace.hpp"
#include "src/flutter/vg.hpp"
