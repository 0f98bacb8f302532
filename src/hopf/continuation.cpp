#include "blocks/error.hpp"
#include "src/hopf/continuation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace hopf {

namespace {
// The divided differences of the parabola through three points: nu = nu0 + f01 (mu - mu0) + f012 (mu - mu0)(mu - mu1).
std::pair<double, double> divided_differences(const double mu[3], const double nu[3]) {
  const double f01 = (nu[1] - nu[0]) / (mu[1] - mu[0]), f12 = (nu[2] - nu[1]) / (mu[2] - mu[1]);
  return {f01, (f12 - f01) / (mu[2] - mu[0])};
}
double parabola_at(const double mu[3], const double nu[3], double x) {
  const auto [f01, f012] = divided_differences(mu, nu);
  return nu[0] + f01 * (x - mu[0]) + f012 * (x - mu[0]) * (x - mu[1]);
}
}  // namespace

double parabola_vertex(const double mu[3], const double nu[3]) {
  // dnu/dmu = 0 at (mu0 + mu1) / 2 - f01 / (2 f012)
  const auto [f01, f012] = divided_differences(mu, nu);
  if (!(std::abs(f012) > 0) || !std::isfinite(f012)) return NAN;
  return 0.5 * (mu[0] + mu[1]) - f01 / (2 * f012);
}

namespace {

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

class Tracer {
 public:
  Tracer(EquilibriumProblem& pb, const HopfParams& hp, const TraceParams& tp, const TraceEvents& ev, const TraceHistory& earlier)
      : pb_(pb), hp_(hp), tp_(tp), ev_(ev), folds_(earlier.folds), curve_(earlier.curve) {}

  void say(const std::string& s) const {
    if (ev_.say) ev_.say(s);
  }
  // omega's weight in the arclength (0: the (nu, mu) plane)
  double omega_weight() const { return tp_.omega_scale > 0 ? 1.0 / tp_.omega_scale : 0.0; }
  // the length of a scaled vector (dnu, dmu, domega): without omega the two-argument hypot (its rounding)
  double length(double dn, double dm, double dw) const { return omega_weight() > 0 ? std::hypot(dn, dm, dw) : std::hypot(dn, dm); }
  double dist(const HopfState& a, const HopfState& b) const {
    return length(a.nu - b.nu, (a.mu - b.mu) / tp_.mu_scale, (a.omega - b.omega) * omega_weight());
  }
  // the scaled component of to - from along the unit secant (tn, tm, tw)
  double along(const HopfState& from, const HopfState& to, double tn, double tm, double tw) const {
    return (to.nu - from.nu) * tn + (to.mu - from.mu) / tp_.mu_scale * tm + (to.omega - from.omega) * omega_weight() * tw;
  }

  // The Hopf point on `line` from s, the problem at nu: first with the equilibrium w0 as given (Newton then
  // keeps to its branch: the steady solver can settle a transonic flow on a neighbouring one), then, where
  // that fails and trace.settle, with w0 (or `fallback`) settled at s.mu by the problem's own solver.
  bool solve_at(HopfState& s, const ParameterLine& line, double nu, const VectorXd& w0, const VectorXd& fallback, HopfResult& r,
                bool may_settle = true) {
    const HopfState s0 = s;
    pb_.set_nu(nu);
    pb_.set_equilibrium(w0);
    HopfParams quick = hp_;  // the first try gives up early
    quick.max_iterations = std::min(hp_.max_iterations, 2 * tp_.newton_target);  // more is refused (run())
    if (correct(s, line, r, quick)) return true;
    if (!tp_.settle || !may_settle) return false;
    s = s0;
    pb_.set_equilibrium(w0);
    if (!pb_.settle(s.mu)) {
      pb_.set_equilibrium(fallback);
      if (!pb_.settle(s.mu)) return false;
    }
    return correct(s, line, r, hp_);
  }

  // The Hopf point on `line` from state s (the problem already placed there); converged with omega > 0.
  bool correct(HopfState& s, const ParameterLine& line, HopfResult& r, const HopfParams& hp) {
    r = solve_hopf_on_line(pb_, s, line, hp);
    return r.converged && s.omega > 0 && s.mu > 0;
  }

  // The modal assurance criterion of the border (structural) parts of a's and b's eigenvectors P1 + i P2:
  // |x^H y|^2 / (|x|^2 |y|^2), 1 for the same mode shape, 0 for orthogonal ones; 1 without a border. Collective
  // (the border lives on rank 0).
  double mode_likeness(const HopfState& a, const HopfState& b) const {
    double m = 1.0;
    const int n = pb_.border_size(), f = pb_.fluid_size();
    if (pb_.comm().root() && n > 0 && a.P1.size() >= f + n && b.P1.size() >= f + n) {
      std::complex<double> xy = 0;
      double xx = 0, yy = 0;
      for (int i = f; i < f + n; ++i) {
        const std::complex<double> x(a.P1[i], a.P2[i]), y(b.P1[i], b.P2[i]);
        xy += std::conj(x) * y, xx += std::norm(x), yy += std::norm(y);
      }
      m = xx > 0 && yy > 0 ? std::norm(xy) / (xx * yy) : 1.0;
    }
    return pb_.comm().sum(pb_.comm().root() ? m : 0.0);
  }

  // A natural step's point keeps b's mode closely enough (kTraceNaturalMode). Collective.
  bool natural_keeps_mode(const HopfState& s, const HopfState& b) const { return mode_likeness(s, b) >= kTraceNaturalMode; }

  // Why s is not on b's mode (its structural mode shape differs: kTraceSameMode), or "".
  std::string other_mode(const HopfState& s, const HopfState& b) const {
    const double m = mode_likeness(s, b);
    if (m >= kTraceSameMode) return "";
    return format("the point found (nu = %.8f, mu = %.8f, omega = %.6g) is another mode: its structural mode shape's MAC with the last "
                  "point's is %.3f", s.nu, s.mu, s.omega, m);
  }

  // The state a fraction f of the way from a to b (P, omega, mu), at nu.
  static HopfState interpolated(const CurvePoint& a, const CurvePoint& b, double f, double nu) {
    HopfState s = a.state;
    s.P1 += f * (b.state.P1 - a.state.P1), s.P2 += f * (b.state.P2 - a.state.P2);
    s.omega += f * (b.state.omega - a.state.omega);
    s.mu += f * (b.state.mu - a.state.mu);
    s.nu = nu;
    return s;
  }

  // A fixed-nu point at nu from the state interpolated between a and b (fraction f from a).
  bool fixed_nu_point(double nu, const CurvePoint& a, const CurvePoint& b, double f, CurvePoint& out) {
    HopfState s = interpolated(a, b, f, nu);
    const VectorXd w0 = a.w0 + f * (b.w0 - a.w0);
    HopfResult r;
    if (!solve_at(s, ParameterLine{nu, s.mu, 0.0, 1.0}, nu, w0, a.w0, r)) return false;
    out.state = s, out.w0 = pb_.equilibrium(), out.newton = r;
    return true;
  }

  // A fixed-mu point at mu from a (nu free: regular where the curve is steep in nu, as near a fold).
  bool fixed_mu_point(double mu, const CurvePoint& a, CurvePoint& out) {
    HopfState s = a.state;
    s.mu = mu;
    HopfResult r;
    if (!solve_at(s, ParameterLine{s.nu, mu, 1.0, 0.0}, s.nu, a.w0, a.w0, r)) return false;
    out.state = s, out.w0 = pb_.equilibrium(), out.newton = r;
    return true;
  }

  // The second point from the first, one step h (scaled) on: at fixed nu towards nu_end, as a sweep steps;
  // where that fails (the first point near a fold: no Hopf point at the next nu on this branch), at fixed mu
  // h below and h above, the one taking nu further towards nu_end kept; each with h, then h / 4, h / 16.
  bool second_point(const CurvePoint& a, double nu_end, double dir, double h, CurvePoint& out) {
    for (int k = 0; k < 3; ++k, h *= 0.25) {
      const double nu1 = dir > 0 ? std::min(a.state.nu + h, nu_end) : std::max(a.state.nu - h, nu_end);
      if (fixed_nu_point(nu1, a, a, 0.0, out)) return true;
      CurvePoint best;
      bool any = false;
      for (double sign : {-1.0, 1.0}) {
        CurvePoint c;
        if (!fixed_mu_point(a.state.mu + sign * h * tp_.mu_scale, a, c)) continue;
        if (!any || (c.state.nu - best.state.nu) * dir > 0) best = c, any = true;
      }
      if (any) {
        say(format("trace: no Hopf point at fixed nu = %.8f from nu = %.8f; the second point at fixed mu = %.8f (nu = %.8f)", nu1, a.state.nu,
                   best.state.mu, best.state.nu));
        out = best;
        return true;
      }
    }
    return false;
  }

  // A located fold at the place of an earlier located one of the same kind: the trace has come back to it
  // (the curve closes on itself, or it turned at a hairpin narrower than the step and runs back along itself:
  // Isogai medium, the fold at M 0.898050837 reached a second time from above). Its index, or -1.
  int earlier_fold_at(const CurveFold& f) const {
    if (!f.located) return -1;
    for (size_t i = 0; i + 1 < folds_.size(); ++i) {
      const CurveFold& g = folds_[i];
      if (g.located && g.maximum == f.maximum && std::hypot(f.nu - g.nu, (f.mu - g.mu) / tp_.mu_scale) <= kTraceSameFold * tp_.fold_tolerance)
        return int(i);
    }
    return -1;
  }

  // The fold near points[k] (the secant's nu changes sign there): successive parabolic interpolation of
  // nu(q) on a triple that brackets the extremum (its middle point has the extremal nu), q = mu, solved at
  // fixed mu (nu free), or, with omega in the arclength and omega spreading more than mu (scaled) over the
  // triple, q = omega, solved at fixed omega (nu and mu free: ParameterLine's plane with tw = 0). Where the
  // mode changes character mu can be extremal at the fold too (medium heavy M 0.82674: the peak of Ubar
  // and the largest Mach in one place, omega moving fast): the fixed-mu system is singular there.
  CurveFold locate_fold(const std::vector<CurvePoint>& pts, size_t k) {
    CurveFold f;
    f.near_point = k;
    f.maximum = pts[k].state.nu > pts[k - 1].state.nu;
    // where no fixed-q solve converges, the turn is reported at the traced point where it turned
    f.nu = pts[k].state.nu, f.mu = pts[k].state.mu, f.omega = pts[k].state.omega;
    std::vector<CurvePoint> three = {pts[k - 1], pts[k], pts[k + 1]};
    auto spread = [&](auto get) {
      const double x0 = get(three[0].state), x1 = get(three[1].state), x2 = get(three[2].state);
      return std::max({x0, x1, x2}) - std::min({x0, x1, x2});
    };
    const bool by_omega = omega_weight() > 0 && spread([](const HopfState& x) { return x.omega; }) * omega_weight() >
                                                    spread([](const HopfState& x) { return x.mu; }) / tp_.mu_scale;
    const double q_scale = by_omega ? tp_.omega_scale : tp_.mu_scale;
    const char* q_name = by_omega ? "omega" : "mu";
    const std::string at = by_omega ? "the fixed-omega solve at omega" : "the fixed-Ubar solve at mu";  // for the reasons
    auto q_of = [by_omega](const HopfState& x) { return by_omega ? x.omega : x.mu; };
    auto by_q = [&](const CurvePoint& a, const CurvePoint& b) { return q_of(a.state) < q_of(b.state); };
    std::sort(three.begin(), three.end(), by_q);
    double vprev = NAN;
    int clamps = 0;
    for (int n = 0; n < tp_.max_fold_solves; ++n) {
      double q[3], nu[3], mu[3];
      for (int i = 0; i < 3; ++i) q[i] = q_of(three[i].state), nu[i] = three[i].state.nu, mu[i] = three[i].state.mu;
      double v = parabola_vertex(q, nu);
      if (!std::isfinite(v)) {
        f.reason = "the three points nearest the fold are collinear";
        break;
      }
      // a vertex outside the triple (clamped to its end), or a parabola curved the wrong way (its vertex a
      // minimum of nu at a fold where nu is largest), twice: nu still grows past the triple, the extremum is
      // not bracketed (the trace turned at a corner of the discrete curve, coarse heavy M 0.87940: 16
      // fixed-Ubar solves had nu rising steadily along the part the trace had turned away from)
      const double curvature = divided_differences(q, nu).second;
      const bool clamped = v <= q[0] || v >= q[2] || (f.maximum ? curvature > 0 : curvature < 0);
      v = std::clamp(v, q[0], q[2]);
      if (clamped && ++clamps >= 2) {
        f.bracketed = false;
        f.reason = format("no fold: nu still grows past the turn (nu = %.10g at mu = %.10g; a corner of the discrete curve)",
                          f.solves > 0 ? f.nu : pts[k].state.nu, f.solves > 0 ? f.mu : pts[k].state.mu);
        break;
      }
      if (n > 0 && !clamped) {
        f.vertex_change = std::abs(v - vprev) / q_scale;
        if (f.vertex_change <= tp_.fold_tolerance) {
          f.located = true;
          break;
        }
      }
      // the parabola's nu (and mu) at v, the start from the point nearest v in q
      const double nu_v = parabola_at(q, nu, v);
      int near = 0;
      for (int i = 1; i < 3; ++i)
        if (std::abs(q[i] - v) < std::abs(q[near] - v)) near = i;
      CurvePoint c = three[near];
      HopfResult r;
      ParameterLine line{nu_v, v, 1.0, 0.0};
      c.state.nu = nu_v;
      if (by_omega) {  // sigma moves nu, tau moves mu, omega stays at v
        c.state.mu = parabola_at(q, mu, v), c.state.omega = v;
        line.mu0 = c.state.mu, line.tnu = 0.0, line.tmu = 1.0, line.tw = 0.0;
      } else {
        c.state.mu = v;
      }
      if (!solve_at(c.state, line, nu_v, three[near].w0, three[near].w0, r)) {
        f.reason = at + format(" = %.10g did not converge", v) + (r.reason.empty() ? "" : ": " + r.reason);
        break;
      }
      ++f.solves;
      // a solve far off the parabola's vertex has left the curve (another branch at this Ubar)
      const double nu_spread = std::max({nu[0], nu[1], nu[2]}) - std::min({nu[0], nu[1], nu[2]});
      if (std::abs(c.state.nu - nu_v) > 2 * nu_spread + 1e-12) {
        f.reason = at + format(" = %.10g landed at nu = %.10g, off the curve (the parabola's %.10g)", v, c.state.nu, nu_v);
        break;
      }
      if (const std::string m = other_mode(c.state, three[near].state); !m.empty()) {
        f.reason = at + format(" = %.10g: ", v) + m;
        break;
      }
      c.w0 = pb_.equilibrium(), c.newton = r;
      f.nu = c.state.nu, f.mu = c.state.mu, f.omega = c.state.omega;
      say(format("trace: fold solve %.0f at ", double(f.solves)) + q_name + format(" = %.12f: nu = %.12f, mu = %.12f (omega %.8f)", v, c.state.nu,
                 c.state.mu, c.state.omega));
      // the new triple: of the four points, the one with the extremal nu and its neighbours in q
      std::vector<CurvePoint> four = three;
      four.push_back(c);
      std::sort(four.begin(), four.end(), by_q);
      int ext = 0;
      for (int i = 1; i < 4; ++i)
        if (f.maximum ? four[i].state.nu > four[ext].state.nu : four[i].state.nu < four[ext].state.nu) ext = i;
      const int lo = std::clamp(ext - 1, 0, 1);
      three.assign(four.begin() + lo, four.begin() + lo + 3);
      vprev = v;
    }
    if (!f.located && f.reason.empty()) f.reason = format("the vertex still moved by %.3e after %.0f solves", f.vertex_change, double(f.solves));
    if (f.located) f.reason = "located";
    return f;
  }

  // The scaled distance from s to the curve traced so far (a restart's earlier curve, then pts) without its
  // last segment (the one s continues), and the nearest segment (index into the whole curve: curve_, then pts).
  struct Nearest {
    double distance = INFINITY;
    size_t segment = 0;
  };
  Nearest distance_to_traced(const std::vector<CurvePoint>& pts, const HopfState& s) const {
    const size_t n = curve_.size() + pts.size();
    const double wz = omega_weight();
    auto at = [&](size_t i) {  // the i-th point of the whole curve, scaled
      const TracedPoint p = i < curve_.size() ? curve_[i]
                                              : TracedPoint{pts[i - curve_.size()].state.nu, pts[i - curve_.size()].state.mu,
                                                            pts[i - curve_.size()].state.omega};
      return std::array<double, 3>{p.nu, p.mu / tp_.mu_scale, p.omega * wz};
    };
    Nearest best;
    const double x = s.nu, y = s.mu / tp_.mu_scale, z = s.omega * wz;
    for (size_t i = 0; i + 2 < n; ++i) {
      const auto [x0, y0, z0] = at(i);
      const auto [x1, y1, z1] = at(i + 1);
      const double dx = x1 - x0, dy = y1 - y0, dz = z1 - z0, l2 = dx * dx + dy * dy + dz * dz;
      const double t = l2 > 0 ? std::clamp(((x - x0) * dx + (y - y0) * dy + (z - z0) * dz) / l2, 0.0, 1.0) : 0.0;
      const double d = length(x - x0 - t * dx, y - y0 - t * dy, z - z0 - t * dz);
      if (d < best.distance) best.distance = d, best.segment = i;
    }
    return best;
  }

  // The stations strictly between nu0 and nu1 (either order), from nu0 towards nu1.
  std::vector<double> stations_between(double nu0, double nu1) const {
    std::vector<double> out;
    const double lo = std::min(nu0, nu1), hi = std::max(nu0, nu1), tol = 1e-12;
    for (double st : tp_.stations)
      if (st > lo + tol && st < hi - tol) out.push_back(st);
    std::sort(out.begin(), out.end());
    if (nu1 < nu0) std::reverse(out.begin(), out.end());
    return out;
  }

  TraceResult run(std::vector<CurvePoint> pts, double nu_end, double nu_begin) {
    TraceResult out;
    if (pts.empty()) throw InternalError("trace_hopf_curve: no start point");
    if (!pb_.has_nu()) throw InternalError("trace_hopf_curve: the problem has no second parameter");
    const double nu_first = std::isfinite(nu_begin) ? nu_begin : pts.front().state.nu;
    const double dir = nu_end >= nu_first ? 1.0 : -1.0;
    auto beyond_end = [&](double nu) { return (nu - nu_end) * dir > -1e-12; };
    auto publish = [&] {
      if (ev_.on_point) ev_.on_point(pts);
    };
    double ds = pts.back().next_step > 0 ? pts.back().next_step : tp_.step;  // a restart goes on with its step
    int retakes = 0;              // loops taken again (below)
    int backtracks = 0;           // dead ends after a natural step taken again (below)
    size_t no_natural_until = 0;  // after a loop or a dead end: no natural step before the curve has this many points
    // The points after pts[j] dropped (and the folds on them), the step taken again from pts[j], a quarter as
    // long as the one that left it, with no natural step for kTraceRetakePoints points
    auto take_again = [&](size_t j, const std::string& what, const std::string& why) {
      say("trace: " + what + format(" to nu = %.8f, mu = %.8f; its %.0f points after point %.0f dropped, the step taken again from there",
                                    pts[j].state.nu, pts[j].state.mu, double(pts.size() - j - 1), double(j + 1)) + " (" + why + ")");
      ds = std::max(tp_.min_step, 0.25 * dist(pts[j + 1].state, pts[j].state));
      pts.resize(j + 1);
      while (!out.folds.empty() && out.folds.back().near_point >= j) out.folds.pop_back(), folds_.pop_back();
      pts.back().next_step = ds;
      no_natural_until = pts.size() + kTraceRetakePoints;
      pb_.set_nu(pts.back().state.nu);
      pb_.set_equilibrium(pts.back().w0);
      if (ev_.on_drop) ev_.on_drop(pts.size(), out.folds.size());
    };
    // the last natural step's point among the last kTraceDeadEndPoints points, taken at a step above the
    // smallest (a step that can jump to another branch; not a corner's natural step), or 0
    auto last_natural = [&](const std::vector<CurvePoint>& p) -> size_t {
      for (size_t i = p.size(); i-- > 0 && i + kTraceDeadEndPoints >= p.size();)
        if (p[i].natural && p[i].step > kTraceCornerSteps * tp_.min_step) return i;
      return 0;
    };
    if (pts.size() == 1 && !beyond_end(pts[0].state.nu)) {  // the second point, a step towards nu_end
      CurvePoint b;
      // (at most a tenth of the range: a fixed-nu step jumps whatever the curve does in between)
      const double h = std::min(ds, 0.1 * std::abs(nu_end - pts[0].state.nu));
      if (!second_point(pts[0], nu_end, dir, h, b)) {
        out.reason = format("the second point, a step of %.3g from nu = %.8g at fixed nu or fixed mu, did not converge", h, pts[0].state.nu);
        out.points = pts;
        return out;
      }
      b.arclength = dist(b.state, pts[0].state);
      b.next_step = ds;
      pts.push_back(b);
      publish();
    }
    while (!beyond_end(pts.back().state.nu)) {
      if (int(pts.size()) >= tp_.max_points) {
        out.reason = "max_points reached";
        break;
      }
      const CurvePoint &a = pts[pts.size() - 2], &b = pts.back();
      const double d = dist(b.state, a.state);
      const double tn = (b.state.nu - a.state.nu) / d, tm = (b.state.mu - a.state.mu) / tp_.mu_scale / d;
      const double tw = (b.state.omega - a.state.omega) * omega_weight() / d;  // 0 without omega in the arclength
      // predictor: along the secant, the vectors extrapolated with it
      const double f = ds / d;
      HopfState s = b.state;
      s.nu = b.state.nu + ds * tn, s.mu = b.state.mu + ds * tm * tp_.mu_scale;
      s.P1 += f * (b.state.P1 - a.state.P1), s.P2 += f * (b.state.P2 - a.state.P2);
      s.omega += f * (b.state.omega - a.state.omega);
      const HopfState predicted = s;
      HopfResult r;
      bool natural = false;  // the point is a natural step's
      // while the step is not yet small a failed corrector is followed by a natural step (below) rather than
      // by settling the equilibrium (a static solve, then Newton again: minutes a step on the medium grid)
      const bool gentle = std::abs(tn) >= kTraceNaturalSlope, small_step = ds <= kTraceCornerSteps * tp_.min_step;
      // corrector: on the line through the predictor normal to the secant (scaled plane); with omega in the
      // arclength on the plane normal to it through (nu, mu, omega), spanned by that line's direction
      // e1 = (-tm, tn, 0) / h and e2 = t x e1 = (-tw tn / h, -tw tm / h, h), h = |(tn, tm)|
      ParameterLine line{s.nu, s.mu, -tm, tn * tp_.mu_scale};
      if (const double h = std::hypot(tn, tm); tw != 0 && h > 0) {
        line.tnu = -tw * tn / h, line.tmu = -tw * tm / h * tp_.mu_scale, line.tw = h * tp_.omega_scale;
      }
      bool ok = solve_at(s, line, s.nu, VectorXd(b.w0 + f * (b.w0 - a.w0)), b.w0, r, small_step);
      std::string why = ok ? "" : "the corrector did not converge (" + r.reason + ")";
      if (ok) {
        const double off = dist(s, predicted), e = dist(s, b.state);
        const double turn = std::acos(std::clamp(along(b.state, s, tn, tm, tw) / e, -1.0, 1.0));
        // at the smallest steps a sharper turn that persists is a corner of the discrete curve (a switch of
        // the scheme as a shock crosses a cell): passed, and said
        // (the corrector then lands up to ds tan(turn) from the predictor)
        const bool corner = small_step && turn > kTraceMaxTurn && turn < kTraceMaxCorner;
        if (off > (small_step ? 2 * ds : ds)) ok = false, why = format("the corrector landed %.3g from the predictor (step %.3g)", off, ds);
        else if (r.iterations > 2 * tp_.newton_target && !small_step)  // a long corrector wanders (Isogai coarse: to a neighbouring branch)
          ok = false, why = format("the corrector needed %.0f Newton steps (trace.newton_target %.0f)", double(r.iterations), double(tp_.newton_target));
        else if (turn > kTraceMaxTurn && !corner) ok = false, why = format("the secant turned by %.3g rad", turn);
        else if (corner) say(format("trace: a corner at nu = %.8f, mu = %.8f: the secant turns by %.3f rad at step %.3g (the discrete curve "
                                    "is not smooth here)", b.state.nu, b.state.mu, turn, ds));
      }
      // A point back inside the nu range of the natural step that reached b: past the bottom of a valley
      // narrower than the step the natural step lands on the far side below b (steeper coming down than the
      // far side is going up), the secant then points down and the corrector's line crosses the far side
      // below b, between the bottom and b (medium light M 0.89869: the trace ran back down to the bottom
      // and up again, two false folds 1.9e-5 apart in Mach where fixed-Mach solves 1e-6 apart find one
      // smooth minimum). Where a fixed-nu solve there from the chord lands on the point, the point lies on
      // the part stepped over: refused, and the last resort's natural step forward from b taken at once.
      bool stepped_over = false;
      if (ok && b.natural && (s.nu - b.state.nu) * (b.state.nu - a.state.nu) < 0 &&
          std::abs(s.nu - b.state.nu) < std::abs(b.state.nu - a.state.nu)) {
        const double th = (s.nu - a.state.nu) / (b.state.nu - a.state.nu);
        const HopfState chord = interpolated(a, b, th, s.nu);
        const VectorXd w_s = pb_.equilibrium();
        CurvePoint chk;
        if (fixed_nu_point(s.nu, a, b, th, chk) && dist(chk.state, s) <= kTraceSteppedOver * dist(chord, s)) {
          ok = false, stepped_over = true;
          why = format("the point found (nu = %.8f, mu = %.8f) lies on the part of the curve the natural step from nu = %.8f stepped "
                       "over (a fixed-nu solve there from the chord lands %.3g from it): a reversal", s.nu, s.mu, a.state.nu,
                       dist(chk.state, s));
        }
        pb_.set_nu(s.nu);
        pb_.set_equilibrium(w_s);
      }
      // at the smallest steps a natural step instead: the point at fixed nu a little further on, as a sweep
      // takes it. Away from a fold (the curve not steep in nu) it is kept (the discrete curve rough: a corner,
      // or the steady solver settling on a neighbouring branch); as the last resort before giving up, whatever
      // the slope, it is kept where it lands within kTraceCornerReach of b (a V-shaped corner: the boundary
      // falls steeply to a minimum and rises steeply from it at the same Mach, coarse light M 0.897767; no
      // point lies beyond a fold). One solve either way.
      // A natural step at the predictor's nu first: the coupled Newton of the
      // corrector, Mach among its unknowns, cycles where the Jacobian of the discrete scheme changes
      // roughly with Mach (a shock crossing cells; Isogai medium M 0.80: Mach cycling between 0.8020 and
      // 0.8036, |R_A| ~ 1e2, with the equilibrium settled at every step too), while at fixed Mach (as a
      // sweep solves) Newton converges. Kept where it lands within 2 ds of the predictor (near a fold, where
      // the curve is steep in nu, the fixed-nu solve fails or lands farther, and the step is halved).
      if (!ok && !small_step && !stepped_over && tn != 0 && pts.size() >= no_natural_until) {
        const double nu_n = dir > 0 ? std::min(predicted.nu, nu_end) : std::max(predicted.nu, nu_end);
        CurvePoint nat;
        if (fixed_nu_point(nu_n, b, b, 0.0, nat) && dist(nat.state, predicted) <= 2 * ds &&
            natural_keeps_mode(nat.state, b.state)) {
          say(format("trace: a natural step at nu = %.8f, mu = %.8f to nu = %.8f, mu = %.8f (", b.state.nu, b.state.mu, nu_n,
                     nat.state.mu) + why + ")");
          s = nat.state, r = nat.newton, ok = true, natural = true;
        }
      }
      const bool last_resort = 0.5 * ds < tp_.min_step && tn != 0;
      // (the last resort towards nu_end first: at the bottom of a V whose falling side leans back, coarse
      // light M 0.897767, the secant points back up that side, and a step along it retraces the curve)
      std::vector<double> sides = {tn > 0 ? 1.0 : -1.0};
      if (!gentle && !stepped_over && sides[0] != dir) sides.insert(sides.begin(), dir);  // (past a chord: on along it only)
      // As the last resort the natural step's offset in nu shrinks (kTraceCornerShrink) where it lands too far:
      // past a sharp peak's top the falling side is far steeper than the rising one (medium light M 0.8989097:
      // Ubar rises by 3.5e-3 and falls by 1.8e-2 per 1e-6 in Mach), so only an offset well below min_step lands
      // within kTraceCornerReach of b. A shrunk offset's point is kept only where the chord to it turns from the
      // secant by more than kTraceMaxCorner (a corner the arclength steps could not pass), never to creep along
      // the curve by tiny fixed-nu steps where the trace is at a dead end.
      const int offsets = gentle ? 1 : kTraceCornerOffsets;
      auto sharp_corner = [&](const HopfState& x) { return along(b.state, x, tn, tm, tw) < std::cos(kTraceMaxCorner) * dist(x, b.state); };
      for (size_t i = 0; i < sides.size() && !ok && ((small_step && (gentle || last_resort)) || stepped_over); ++i) {
        double h = kTraceCornerSteps * tp_.min_step;
        for (int o = 0; o < offsets && !ok; ++o, h *= kTraceCornerShrink) {
          const double nu_n = b.state.nu + sides[i] * h;
          CurvePoint nat;
          if (!beyond_end(nu_n) && fixed_nu_point(nu_n, b, b, 0.0, nat) &&
              (gentle || dist(nat.state, b.state) <= kTraceCornerReach) && (o == 0 || sharp_corner(nat.state)) &&
              natural_keeps_mode(nat.state, b.state)) {
            say(format(gentle         ? "trace: a natural step at nu = %.8f, mu = %.8f to nu = %.10f, mu = %.8f ("
                       : stepped_over ? "trace: past a natural step's chord at nu = %.8f, mu = %.8f: a natural step on to nu = %.10f, mu = %.8f ("
                                      : "trace: a V-shaped corner at nu = %.8f, mu = %.8f: a natural step to nu = %.10f, mu = %.8f (",
                       b.state.nu, b.state.mu, nu_n, nat.state.mu) + why + ")");
            s = nat.state, r = nat.newton, ok = true, natural = true;
          }
        }
      }
      // a point on the part of the curve already traced (within kTraceRetrace ds, its omega within the nearest
      // segment's: kTraceSameOmega) is a reversal (at a V-shaped minimum the corrector's line crosses the
      // branch that came down as well as the one going up: Isogai medium M 0.8175); one as near with another
      // omega is another part of the curve passing close (the far side of a peak narrower than the step:
      // coarse heavy M 0.8271, the sides 1.6e-4 apart in Mach, omega 0.20 and 0.25), kept. A point whose
      // structural mode shape differs from b's lies on another mode's curve (coarse heavy M 0.82692: a natural
      // step from the plunge-like mode, omega 0.196, to a pitch-like one, omega 0.276, MAC 0.62)
      // A reversal onto a segment of this run's curve that the trace runs back along (the secant against the
      // segment's direction), the segment followed by a natural step, is a loop: the trace has gone round a
      // closed part of the curve and come back to where a natural step left it (coarse light M 0.89074: a
      // natural step there, then 40 points round a loop of the curve through M 0.8942 and back). The loop's
      // points are dropped and the step is taken again from where the loop began, a quarter as long, with no
      // natural step for kTraceRetakePoints points; kTraceMaxRetakes times at most in a run.
      size_t retake_from = 0;
      if (ok) {
        const Nearest back = distance_to_traced(pts, s);
        // the nearest segment in this run's points (pts[i], pts[i + 1]); a restart's earlier curve has no
        // omega and no natural-step marks: taken as the same part, never as a loop
        const bool own = back.segment >= curve_.size();
        const size_t i = own ? back.segment - curve_.size() : 0;
        bool same_part = true;
        if (own) {
          const double w0 = pts[i].state.omega, w1 = pts[i + 1].state.omega;
          same_part = s.omega >= std::min(w0, w1) - kTraceSameOmega * s.omega && s.omega <= std::max(w0, w1) + kTraceSameOmega * s.omega;
        }
        if (back.distance < kTraceRetrace * ds && same_part) {
          ok = false, why = format("the point found (nu = %.8f, mu = %.8f) lies %.3g from the curve already traced: a reversal", s.nu, s.mu,
                                   back.distance);
          if (own && retakes < kTraceMaxRetakes) {
            const HopfState &p0 = pts[i].state, &p1 = pts[i + 1].state;
            if (along(p0, p1, tn, tm, tw) / dist(p1, p0) < -0.5 && i + 3 < pts.size() && pts[i + 2].natural) retake_from = i + 1;
          }
        } else if (const std::string m = other_mode(s, b.state); !m.empty()) {
          ok = false, why = m;
        }
      }
      if (retake_from > 0) {
        take_again(retake_from, "a loop: the trace runs back along its curve", why);
        ++retakes;
        continue;
      }
      if (!ok) {
        ds *= 0.5;
        if (ds < tp_.min_step) {
          // a dead end soon after a natural step: that step landed on a neighbouring branch of the discrete
          // curve, a spur that turns where the trace cannot follow (medium heavy M 0.83036: a natural step
          // from M 0.82866 to Ubar 4.3105, omega 0.4230, where the curve passes 4.27, 0.4256; the spur turns
          // near M 0.8324 and the trace ran back onto it). Taken again from where the natural step left the
          // curve, as a loop is; kTraceMaxBacktracks times at most in a run
          const size_t k = last_natural(pts);
          if (k >= 2 && backtracks < kTraceMaxBacktracks) {
            take_again(k - 1, "a dead end after a natural step: the trace goes back", "the step fell below trace.min_step: " + why);
            ++backtracks;
            continue;
          }
          out.reason = "the step fell below trace.min_step at nu = " + format("%.8g", b.state.nu) + ": " + why;
          break;
        }
        say(format("trace: step rejected at nu = %.8f, mu = %.8f; the step halved to %.4g", b.state.nu, b.state.mu, ds) + " (" + why + ")");
        continue;
      }
      CurvePoint c;
      c.state = s, c.w0 = pb_.equilibrium(), c.newton = r, c.step = ds, c.natural = natural;
      c.arclength = b.arclength + dist(s, b.state);
      if (beyond_end(s.nu)) {  // past the end: the last point at nu_end exactly
        const double th = (nu_end - b.state.nu) / (s.nu - b.state.nu);
        CurvePoint e;
        if (std::abs(s.nu - nu_end) <= 1e-12 * std::abs(nu_end)) {
          e = c;
        } else if (!fixed_nu_point(nu_end, b, c, th, e)) {
          out.reason = format("the last point, at fixed nu = %.8g, did not converge", nu_end);
          break;
        }
        e.arclength = b.arclength + dist(e.state, b.state);
        e.step = ds, e.next_step = ds;
        pts.push_back(e);
        publish();
        out.reached_end = true;
        out.reason = "reached the end";
        break;
      }
      // the stations crossed between b and c: points at fixed nu there, in order along the curve. A station
      // must lie on the step (its distances to the ends at most kTraceStationReach times the chord): a
      // fixed-nu solve may converge on a neighbouring branch (Isogai coarse M 0.825: Ubar 5.21 between
      // points at 4.86 and 4.56). One that fails or lands off the step rejects the step while it can shrink.
      std::vector<CurvePoint> found;
      std::string station_why;
      bool moved = false;  // a station solve leaves the problem at its point
      for (double st : stations_between(b.state.nu, c.state.nu)) {
        CurvePoint sp;
        moved = true;
        const CurvePoint& last = found.empty() ? b : found.back();
        const double chord = dist(last.state, c.state);
        if (!fixed_nu_point(st, last, c, (st - last.state.nu) / (c.state.nu - last.state.nu), sp)) {
          station_why = format("the station at nu = %.8g did not converge", st);
        } else if (dist(sp.state, last.state) + dist(sp.state, c.state) > kTraceStationReach * chord) {
          station_why = format("the station at nu = %.8g landed off the step, at mu = %.8g", st, sp.state.mu);
        } else if (const std::string m = other_mode(sp.state, last.state); !m.empty()) {
          station_why = format("the station at nu = %.8g: ", st) + m;
        } else {
          sp.station = true, sp.step = ds;
          found.push_back(sp);
          continue;
        }
        if (!small_step) break;
        say("trace: " + station_why + "; passed by");
        station_why.clear();
      }
      if (moved) {  // c's own equilibrium back in the problem (b's where the step is rejected)
        pb_.set_nu(station_why.empty() ? c.state.nu : b.state.nu);
        pb_.set_equilibrium(station_why.empty() ? c.w0 : b.w0);
      }
      if (!station_why.empty()) {
        ds *= 0.5;
        say(format("trace: step rejected at nu = %.8f, mu = %.8f; the step halved to %.4g", b.state.nu, b.state.mu, ds) + " (" + station_why + ")");
        continue;
      }
      const int n = r.iterations;
      if (n <= tp_.newton_target - 2) ds = std::min(tp_.max_step, 2.0 * ds);
      else if (n <= tp_.newton_target) ds = std::min(tp_.max_step, 1.25 * ds);
      else if (n > tp_.newton_target + 2) ds = std::max(tp_.min_step, 0.6 * ds);
      c.next_step = ds;
      for (CurvePoint& sp : found) {
        sp.next_step = ds;
        sp.arclength = pts.back().arclength + dist(sp.state, pts.back().state);
        pts.push_back(sp);  // published with c: a restart goes on from c, as the run itself does
      }
      c.arclength = pts.back().arclength + dist(c.state, pts.back().state);
      pts.push_back(c);
      publish();
      // a fold: the secant's nu changed sign at the point before this one
      const size_t k = pts.size() - 2;
      if (k >= 1) {
        const double d1 = pts[k].state.nu - pts[k - 1].state.nu, d2 = pts[k + 1].state.nu - pts[k].state.nu;
        if (d1 * d2 < 0) {
          say(format("trace: a fold near nu = %.8f, mu = %.8f: locating it", pts[k].state.nu, pts[k].state.mu));
          CurveFold fold = locate_fold(pts, k);
          pb_.set_nu(pts.back().state.nu);
          pb_.set_equilibrium(pts.back().w0);
          int again = -1;
          if (!fold.bracketed) {
            say(format("trace: no fold near nu = %.8f, mu = %.8f: ", pts[k].state.nu, pts[k].state.mu) + fold.reason);
          } else {
            out.folds.push_back(fold);
            folds_.push_back(fold);
            say(format("trace: fold at nu = %.12f, mu = %.12f, omega = %.10f", fold.nu, fold.mu, fold.omega) +
                (fold.maximum ? " (nu largest: the curve turns back)" : " (nu smallest: the curve turns forward)") + ", " + fold.reason);
            if (ev_.on_fold) ev_.on_fold(fold);
            again = earlier_fold_at(fold);
          }
          if (again >= 0) {
            out.reason = format("the trace came back to fold %.0f (nu = %.10f, mu = %.10f): the curve closes on itself or runs back along itself",
                                double(again + 1), folds_[again].nu, folds_[again].mu);
            break;
          }
        }
      }
      if (tp_.max_mu > 0 && pts.back().state.mu > tp_.max_mu) {
        out.reason = format("the curve rose past trace.max_ubar = %.6g (mu = %.8g at nu = %.8g)", tp_.max_mu, pts.back().state.mu,
                            pts.back().state.nu);
        break;
      }
      if ((pts.back().state.nu - nu_first) * dir < 0) {
        out.reason = format("the curve turned back and left the range at nu = %.8g", pts.back().state.nu);
        break;
      }
    }
    if (out.reason.empty()) out.reached_end = true, out.reason = "reached the end";
    pb_.set_nu(pts.back().state.nu);
    pb_.set_equilibrium(pts.back().w0);
    out.points = std::move(pts);
    return out;
  }

 private:
  EquilibriumProblem& pb_;
  const HopfParams& hp_;
  const TraceParams& tp_;
  const TraceEvents& ev_;
  std::vector<CurveFold> folds_;  // before a restart, then this run's
  const std::vector<TracedPoint> curve_;  // before a restart's start points
};

}  // namespace

TraceResult trace_hopf_curve(EquilibriumProblem& pb, std::vector<CurvePoint> start, double nu_end, const HopfParams& hp,
                             const TraceParams& tp, const TraceEvents& ev, double nu_begin, const TraceHistory& earlier) {
  Tracer t(pb, hp, tp, ev, earlier);
  return t.run(std::move(start), nu_end, nu_begin);
}

}  // namespace hopf
