#pragma once
// Growth rate and frequency of a sampled response (the pitch and plunge histories of a time-marching
// run). Main estimate: the matrix pencil method (Hua & Sarkar 1990) on the histories thinned to
// about 20 samples per cycle: the damped modes e^{s t} shared by the channels, as many as the
// Hankel matrix's singular values above 1e-6 of the largest (at most 10), so the flutter mode is
// separated from the other structural mode and the slow fluid modes the start excites. Reported:
// the oscillating mode largest in the first channel (pitch) at the end of the window. Cross-check:
// the least-squares slope of log(peak) against time over the first channel's maxima, and their
// mean spacing (meaningful when one mode dominates).
#include <string>
#include <vector>

namespace hopf {

struct ResponseFit {
  bool ok = false;
  std::string reason;
  double growth_rate = 0, frequency = 0;  // Re s and |Im s| of the reported mode, per unit time
  double growth_rate_peaks = 0, frequency_peaks = 0;
  int peaks = 0;                          // maxima in the window (the cross-check needs 3)
  int modes = 0;                          // modes the pencil kept
  double t_from = 0, t_to = 0;            // the fit window
};

// The amplitude at the end of a response, for limit cycles: half the peak-to-peak range of each channel
// over the last cycle and over the one before; state "settled" when the pitch amplitude changed by less
// than settle_tol (relative) from one to the other, else "growing" or "decaying".
struct Settling {
  bool ok = false;  // two full cycles in the history
  double pitch_amplitude = 0, plunge_amplitude = 0;  // last cycle (channel 0, 1)
  double change_per_cycle = 0;                        // pitch: last / previous - 1
  std::string state;                                  // settled, growing, decaying
};
Settling settling(const std::vector<std::vector<double>>& channels, double dt, double period, double settle_tol = 0.01);

// channels[c][k] sampled at t0 + k dt (all the same length); the window starts at t_from;
// period: about one cycle (sets the thinning).
ResponseFit fit_response(const std::vector<std::vector<double>>& channels, double dt, double t0, double t_from,
                         double period);

}  // namespace hopf
