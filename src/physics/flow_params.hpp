#pragma once
// Free-stream conditions of the Euler flow (case file section [flow]).
#include "blocks/keys.hpp"

namespace hopf {

struct FlowParams {
  double mach = 0.5;             // free-stream Mach number; required in the case file
  double alpha_deg = 0.0;        // mean incidence, degrees (alpha of eq. 9 is measured from it)
  double gamma = 1.4;            // ratio of specific heats
  bool farfield_vortex = false;  // far-field state corrected by the airfoil's point vortex
};

template <class V>
void visit_keys(FlowParams& p, V& v) {  // [flow]
  v.real("mach", p.mach, "free-stream Mach number (a sweep takes sweep.mach)", open(0, 5), kRequired | kNoFingerprint);
  v.real("alpha_deg", p.alpha_deg, "mean incidence, degrees (--vg, march --check, l1 need 0)", closed(-20, 20));
  v.real("gamma", p.gamma, "ratio of specific heats", open(1, 2));
  v.boolean("farfield_vortex", p.farfield_vortex, "far-field state corrected by the point vortex of the airfoil's lift");
}

// Throws hopf::Error naming the key ("flow.mach = 1.2: ...") for an impossible value.
void check(const FlowParams& p);

}  // namespace hopf
