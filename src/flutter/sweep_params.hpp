#pragma once
// Mach sweep settings (case file section [sweep]) and the Mach list syntax shared with --mach.
#include <string>
#include <vector>

#include "blocks/keys.hpp"

namespace hopf {

struct SweepParams {
  std::vector<double> mach;      // the Mach list; "0.5:0.95:0.05" or "0.5,0.55" or a TOML array
  double max_ubar_jump = 0.15;   // relative Ubar change between points that triggers a step halving
  double min_mach_step = 0.0025; // halving stops here; the point is then recorded as failed
  bool check_lowest = false;     // after each point: is any mode unstable at 0.6 .. 0.97 Ubar*? then the
                                 // spectral restart finds the lower crossing (up to 10 Arnoldi runs a point)
  bool lyapunov = false;         // the first Lyapunov coefficient at every converged point (a direct solve)
};

// "0.5:0.95:0.05" (first:last:step, last included), "0.8,0.81,0.82" or a single number.
// Throws hopf::Error with the text for malformed, empty, non-increasing or out-of-(0,1) lists.
std::vector<double> parse_mach_list(const std::string& text);
void check_mach_list(const std::vector<double>& mach);  // increasing, each in (0, 1)

template <class V>
void visit_keys(SweepParams& p, V& v) {  // [sweep]
  v.numbers("mach", p.mach, "the Mach list: an array, \"0.5:0.95:0.05\" or \"0.5,0.55\" (default: flow.mach)",
            kNoFingerprint);
  v.real("max_ubar_jump", p.max_ubar_jump, "relative Ubar change between points that halves the Mach step", positive());
  v.real("min_mach_step", p.min_mach_step, "the halving stops here", positive());
  v.boolean("check_lowest", p.check_lowest, "after each point: is a mode unstable at 0.6 .. 0.97 Ubar*? (spectral restart)");
  v.boolean("lyapunov", p.lyapunov, "l1, criticality and limit-cycle amplitudes at every point (also --lyapunov)");
}

void check(const SweepParams& p);

}  // namespace hopf
