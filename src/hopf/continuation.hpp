#pragma once
// Following the Hopf curve of a two-parameter problem through the (nu, mu) plane (the flutter boundary
// Ubar(Mach) with Mach = nu, Ubar = mu) by pseudo-arclength continuation, so that a curve turning back
// on itself (several flutter speeds at one Mach number) is followed rather than jumped:
//   predictor  (nu, mu)_p = x_k + ds t_k,   t_k = (x_k - x_{k-1}) / |x_k - x_{k-1}|  (the secant),
//              P, omega, w0 extrapolated along the same secant;
//   corrector  the general Hopf system with the point on the line through (nu, mu)_p normal to t_k
//              (solve_hopf_on_line): t_k . (x - x_p) = 0, the arclength equation; first from the extrapolated
//              equilibrium (Newton keeps to its branch), where that fails from it settled by the problem's
//              own solver (EquilibriumProblem::settle: robust, but it may land on a neighbouring branch);
// lengths in the scaled plane (nu, mu / mu_scale). The step ds adapts to the corrector's Newton count n
// (x2 for n <= newton_target - 2, x1.25 up to newton_target, x0.6 above newton_target + 2); a corrector
// that fails, needs more than 2 newton_target steps, lands farther than ds from the predictor, turns the
// secant by more than kTraceMaxTurn, or puts a station crossed off the step (kTraceStationReach) is
// retried with half the step, down to min_step (corners and natural steps: kTraceCornerSteps). A point on
// another mode (kTraceSameMode) or a reversal onto the curve already traced (kTraceRetrace) is refused
// too; a reversal that runs back to where a natural step left the curve is a loop, taken again from there.
// A fold, where dnu/ds changes sign between two secants, is located by the fixed-mu solves
// (solve_hopf_on_line with nu free, which is regular there) at the vertex mu of the parabola nu(mu)
// through the three points nearest it, the farthest replaced by each new one, until the vertex moves
// by less than fold_tolerance (relative to mu_scale).
#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "blocks/keys.hpp"
#include "src/hopf/hopf_solver.hpp"

namespace hopf {

struct TraceParams {
  double step = 0.01;        // the first arclength step (scaled plane)
  double min_step = 1e-5;    // a step below which the trace gives up
  double max_step = 0.05;
  double mu_scale = 10.0;    // mu's unit in the arclength (nu's is 1): Ubar(Mach) rises by O(10) per Mach in the transonic range
  // omega's unit in the arclength (0: omega not in it, the arclength in the (nu, mu) plane). Where the
  // flutter mode changes its character along the curve omega can change quickly while (nu, mu) hardly
  // move (medium heavy M 0.8267: d omega / ds ~ 50 in the plane): the corrector's line system is
  // nearly singular there, and with omega in the arclength the corrector solves on a plane through
  // (nu, mu, omega) instead (solve_hopf_on_line, ParameterLine::plane)
  double omega_scale = 0.0;
  int newton_target = 7;     // the corrector's Newton steps aimed at: grow the step at or below it, cut it above
  int max_points = 400;
  double max_mu = 0;         // the trace stops past this mu (0: no limit): the part of the curve of interest lies below
  double fold_tolerance = 1e-8;  // the fold's vertex mu, relative to mu_scale, between two solves
  int max_fold_solves = 16;
  bool settle = true;        // where Newton fails from the extrapolated equilibrium: again from it settled (settle)
  // nu values where a point at fixed nu is solved whenever a step crosses one (hopf trace: the case's
  // sweep.mach, so the trace can be compared with the sweep there); the continuation goes on through them
  std::vector<double> stations;
};

template <class V>
void visit_keys(TraceParams& p, V& v) {  // [trace]
  v.real("step", p.step, "the first arclength step in the (Mach, Ubar / trace.ubar_scale) plane", positive(), kNoFingerprint);
  v.real("min_step", p.min_step, "the trace gives up below this step", positive(), kNoFingerprint);
  v.real("max_step", p.max_step, "the largest arclength step", positive(), kNoFingerprint);
  v.real("ubar_scale", p.mu_scale, "Ubar's unit in the arclength (Mach's is 1)", positive(), kNoFingerprint);
  v.real("omega_scale", p.omega_scale, "omega's unit in the arclength (0: the arclength in the (Mach, Ubar) plane only)", at_least(0),
         kNoFingerprint);
  v.integer("newton_target", p.newton_target, "corrector Newton steps aimed at: the step grows below, shrinks above", at_least(2), kNoFingerprint);
  v.integer("max_points", p.max_points, "points at most", at_least(2), kNoFingerprint);
  v.real("max_ubar", p.max_mu, "the trace stops at the first point above this Ubar (0: no limit)", at_least(0), kNoFingerprint);
  v.real("fold_tolerance", p.fold_tolerance, "a fold is located when its Ubar moves by less than this (relative to ubar_scale)", positive(), kNoFingerprint);
  v.integer("max_fold_solves", p.max_fold_solves, "fixed-Ubar Hopf solves at most to locate one fold", at_least(1), kNoFingerprint);
}

// The most the secant may turn from one step to the next (radians): a sharper turn is a step too long.
constexpr double kTraceMaxTurn = 0.5;
// Below this many times min_step a turn up to pi / 2 is accepted as a corner of the curve (a discretised
// flow's curve need not be smooth: coarse grid, light case, M 0.861, a turn of 0.75 rad persisting down to
// steps of 2e-5).
constexpr double kTraceCornerSteps = 16;
constexpr double kTraceMaxCorner = 1.1;  // radians (the corrector's offset then up to 2 ds)
// Where the arclength step fails at the smallest steps and the secant's nu part is at least this (no fold
// near), a natural step: the point at fixed nu kTraceCornerSteps min_step further on.
constexpr double kTraceNaturalSlope = 0.3;
// Before giving up (the step below 2 min_step) the natural step is tried whatever the slope, and kept
// where it lands within this (scaled) distance: a V-shaped corner.
constexpr double kTraceCornerReach = 0.01;
// ... its offset in nu kTraceCornerSteps min_step first, then shrunk by kTraceCornerShrink, kTraceCornerOffsets tries
// in all on each side (down to min_step / 16).
constexpr double kTraceCornerShrink = 0.25;
constexpr int kTraceCornerOffsets = 5;
// A station (a fixed-nu point inside a step) is kept when its distances to the step's ends add up to at
// most this many times the step's chord: one farther off lies on another branch.
constexpr double kTraceStationReach = 1.5;
// A point found closer than this many steps to the curve already traced (all but the last segment) is a
// reversal onto it, refused (Isogai medium, M 0.8166: 2e-4 steps from it; the two sides of a sharp peak
// near M 0.8130 lie 0.2 steps apart).
constexpr double kTraceRetrace = 0.02;
// ... and only where its omega lies within the nearest segment's omega range widened by this (relative).
constexpr double kTraceSameOmega = 0.02;
// A point back inside the nu range of a natural step just taken (the chord a -> b, the curve between them
// stepped over) lies on the part stepped over where a fixed-nu solve there from the chord lands within this
// fraction of the chord's distance from it: the trace would run back over that part (a reversal, not a fold).
constexpr double kTraceSteppedOver = 0.1;

// A point whose structural mode shape (the border part of P) has a modal assurance criterion below this
// with the last point's lies on another mode's Hopf curve: refused (coarse heavy M 0.82692: 0.62 where a
// natural step jumped from the plunge-like mode to a pitch-like one; along a curve, every trace of the
// NACA0012 and Isogai cases: 0.94 and above).
constexpr double kTraceSameMode = 0.8;
// A natural step (fixed nu, no arclength equation) may land anywhere on the curve's part that crosses its
// line, past a peak the arclength step would go round: kept only where its mode shape's MAC with the last
// point's is at least this (coarse heavy M 0.82700: 0.90 to the far side of a peak of width 2e-4 in Mach,
// where the mode turns from plunge-like to pitch-like; every natural step the NACA0012 and Isogai traces
// kept: 0.987 and above).
constexpr double kTraceNaturalMode = 0.95;

// A loop (the trace runs back along its own curve to where a natural step left it) is taken again from
// there at most this many times in a run, with no natural step for the next kTraceRetakePoints points.
constexpr int kTraceMaxRetakes = 4;
constexpr size_t kTraceRetakePoints = 8;
// Where the step falls below min_step within this many points after a natural step (one taken at a step
// above kTraceCornerSteps min_step: one that can jump to a neighbouring branch), the trace is taken
// again from where that step left the curve (a dead end: the natural step landed on a neighbouring
// branch), at most kTraceMaxBacktracks times in a run; then it gives up there.
constexpr size_t kTraceDeadEndPoints = 48;
constexpr int kTraceMaxBacktracks = 4;

// A located fold within this many fold_tolerance (scaled) of an earlier located fold of the same kind is
// the same fold reached again: the trace stops there.
constexpr double kTraceSameFold = 1e3;

struct CurvePoint {
  HopfState state;  // nu, mu, omega and the eigenvector (A layout)
  VectorXd w0;      // the equilibrium (A layout)
  HopfResult newton;
  double arclength = 0;  // from the first point, scaled plane
  double step = 0;       // the step ds that predicted it (0: a start or a fixed-nu point)
  double next_step = 0;  // the step the next prediction takes (after the step control); 0: trace.step
  bool station = false;  // solved at one of TraceParams::stations
  bool natural = false;  // a natural step's (fixed nu; not kept in a checkpoint)
};

struct CurveFold {
  double nu = 0, mu = 0, omega = 0;  // the fold; where not located, the last solve's point or the turning point
  bool located = false;    // the vertex settled to fold_tolerance
  bool bracketed = true;   // false: nu grew past the turn's triple (no fold there: not reported)
  int solves = 0;          // fixed-mu Hopf solves spent locating it
  double vertex_change = 0;  // the vertex's last move (scaled)
  bool maximum = true;     // nu is largest at the fold (the curve turns back towards smaller nu)
  size_t near_point = 0;   // the traced point the fold is nearest (index into the points)
  std::string reason;
};

struct TraceEvents {
  std::function<void(const std::vector<CurvePoint>&)> on_point;  // after each new point (all so far)
  std::function<void(const CurveFold&)> on_fold;
  // after a loop is dropped (run()): this run keeps its first `points` points and its first `folds` folds
  std::function<void(size_t points, size_t folds)> on_drop;
  std::function<void(const std::string&)> say;                   // progress lines (every rank calls)
};

struct TraceResult {
  std::vector<CurvePoint> points;
  std::vector<CurveFold> folds;
  bool reached_end = false;  // the last point lies at nu_end
  std::string reason;        // why the trace stopped
};

// What a restarted trace knows of the run before it: the folds it located and the curve it traced up to
// the restart's start points ((nu, mu, omega) in trace order), so that its fold and reversal tests see what an
// uninterrupted run sees.
struct TracedPoint {
  double nu = 0, mu = 0, omega = 0;
};
struct TraceHistory {
  std::vector<CurveFold> folds;
  std::vector<TracedPoint> curve;
};

// From the converged points `start` (one or more, in trace order; the problem at the last one's nu and
// equilibrium), on towards nu_end; with one start point the second is a fixed-nu point one step (at most a
// tenth of the range) towards nu_end, or where none converges there a fixed-mu point one step either side. The trace stops at nu_end (its last point solved there at fixed nu), when it leaves the range
// back past nu_begin (NaN: the first start point's nu; a restart passes the whole trace's), after
// max_points, past max_mu, when the step falls below min_step, or when it locates a fold it had located before
// (a restart's `earlier` included). The problem is left at the last point. Collective.
TraceResult trace_hopf_curve(EquilibriumProblem& pb, std::vector<CurvePoint> start, double nu_end, const HopfParams& hp,
                             const TraceParams& tp, const TraceEvents& ev = {}, double nu_begin = NAN,
                             const TraceHistory& earlier = {});

// The parabola nu = a + b mu + c mu^2 through three points: its vertex mu (the fold's estimate); NaN
// where the points are collinear.
double parabola_vertex(const double mu[3], const double nu[3]);

}  // namespace hopf
