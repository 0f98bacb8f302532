#pragma once
// Free-stream conditions of the Euler flow (case file section [flow]).
namespace hopf {

struct FlowParams {
  double mach = 0.5;             // free-stream Mach number; required in the case file
  double alpha_deg = 0.0;        // mean incidence, degrees (alpha of eq. 9 is measured from it)
  double gamma = 1.4;            // ratio of specific heats
  bool farfield_vortex = false;  // far-field state corrected by the airfoil's point vortex
};

// Throws hopf::Error naming the key ("flow.mach = 1.2: ...") for an impossible value.
void check(const FlowParams& p);

}  // namespace hopf
