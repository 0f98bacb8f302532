#include "src/solvers/steady.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "src/discretisation/loads.hpp"
#include "src/linalg/step_control.hpp"
#include "src/solvers/implicit.hpp"

namespace hopf {

double residual_norm(const Euler& E, Field& w, Field& R, bool extended) {
  E.fill_halo(w);
  E.residual(w, R, extended);
  double s = 0;
  for (size_t c : E.cell_slot())
    for (int v = 0; v < 4; ++v) s += R.data()[c * 4 + v] * R.data()[c * 4 + v];
  return std::sqrt(E.comm().sum(s));
}

bool physical(const Euler& E, const Field& w) {
  bool ok = true;
  for (size_t c : E.cell_slot()) {
    Cons<double> u;
    for (int v = 0; v < 4; ++v) u[v] = w.data()[c * 4 + v];
    const Prim<double> q = to_prim(u, E.config().gamma);
    if (!(q[0] > 0.0) || !(q[3] > 0.0)) ok = false;
  }
  return !E.comm().any(!ok);
}

// The cell that `better` picks among every rank's candidate {key, rank, block, i, j, equation, value},
// said in words; "" if the chosen candidate is the no-cell marker (key 1e300 or -1).
template <class Better>
std::string describe_cell(const Euler& E, const std::vector<double>& mine, Better better, bool state) {
  const std::vector<double> all = E.comm().gather_all(mine);
  size_t best = 0;
  for (size_t k = 0; k < all.size(); k += 7)
    if (better(&all[k], &all[best])) best = k;
  if (all[best] == 1e300 || all[best] < 0.0) return "";
  static const char* eq[2][4] = {{"mass", "x-momentum", "y-momentum", "energy"}, {"density", "x-momentum", "y-momentum", "pressure"}};
  char text[200];
  std::snprintf(text, sizeof text, "rank %d, block %d, cell (%d, %d), %s%s: %g", int(all[best + 1]), int(all[best + 2]),
                int(all[best + 3]), int(all[best + 4]), eq[state][int(all[best + 5])], state ? "" : " residual",
                all[best + 6]);
  return text;
}

std::string first_bad_cell(const Euler& E, const Field& f, bool state) {
  std::vector<double> mine{1e300, 0, 0, 0, 0, 0, 0};  // global id, rank, block, i, j, equation, value
  for (int c = 0; c < E.local_cells() && mine[0] == 1e300; ++c) {
    const double* u = f.data() + E.cell_slot()[c] * 4;
    int bad = -1;
    for (int v = 0; v < 4 && bad < 0; ++v)
      if (!std::isfinite(u[v])) bad = v;
    double value = bad >= 0 ? u[bad] : 0.0;
    if (bad < 0 && state) {
      const Prim<double> q = to_prim(Cons<double>{u[0], u[1], u[2], u[3]}, E.config().gamma);
      if (!(q[0] > 0)) bad = 0, value = q[0];
      else if (!(q[3] > 0)) bad = 3, value = q[3];
    }
    if (bad < 0) continue;
    const auto [b, i, j] = E.cell_block_ij(c);
    mine = {double(E.cell_global()[c]), double(E.comm().rank()), double(b), double(i), double(j), double(bad), value};
  }
  return describe_cell(E, mine, [](const double* a, const double* b) { return a[0] < b[0]; }, state);
}

std::string largest_residual_cell(const Euler& E, const Field& R) {
  std::vector<double> mine{-1.0, 0, 0, 0, 0, 0, 0};  // |R|, rank, block, i, j, equation, value
  for (int c = 0; c < E.local_cells(); ++c) {
    const double* r = R.data() + E.cell_slot()[c] * 4;
    for (int v = 0; v < 4; ++v)
      if (std::abs(r[v]) > mine[0]) {
        const auto [b, i, j] = E.cell_block_ij(c);
        mine = {std::abs(r[v]), double(E.comm().rank()), double(b), double(i), double(j), double(v), r[v]};
      }
  }
  return describe_cell(E, mine, [](const double* a, const double* b) { return a[0] > b[0]; }, false);
}

double freestream_residual(const Euler& E) {
  Field w = E.make_field(), R = E.make_field();
  E.fill(w, E.config().inf);
  return residual_norm(E, w, R);
}

SteadyResult solve_steady(Euler& E, Field& w, const SteadyParams& p, const SteadyMonitor& monitor, double reference) {
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const bool second_order = !E.config().muscl.first_order;
  SteadyResult res;
  Field R = E.make_field();
  const int n = E.local_cells() * 4;
  ImplicitSystem sys(E, p);
  std::vector<double> D;
  Eigen::VectorXd b(n), x(n), wv(n);
  E.config().muscl.first_order = second_order ? p.first_order_steps > 0 : true;
  const double alpha_inf = std::atan2(E.config().inf[2], E.config().inf[1]);
  auto update_vortex = [&] {  // lagged by one step: the far field follows the current lift
    if (E.config().farfield_vortex) E.set_farfield_circulation(compute_loads(E, w, alpha_inf, 0.25, 0.0).CL);
  };
  update_vortex();
  double rnorm = residual_norm(E, w, R);
  res.residual_initial = rnorm;
  const double r_target = reference > 0 ? reference : rnorm;  // convergence: r_target * 10^-drop
  double r_ref = reference > 0 ? reference : rnorm;  // SER reference
  // the CFL's damping: a quarter after a rejected update, doubled (to 1) after an accepted one; no
  // update below CFL 0.01
  StepControl damping{1.0, 0.25, 2.0, 1.0, 1e-2};
  int polished = 0;
  bool extended = false;  // the polish's residual in binary128 (physics/quad.hpp, Euler::residual)
  bool landed = false;    // the last extended step's update exact to within an ulp of the state
  int retries = 0;  // rejected updates since the last accepted one
  std::string retry_reason;
  for (int step = 1; step <= p.max_steps; ++step) {
    if (second_order && step == p.first_order_steps + 1 && p.first_order_steps > 0) {
      E.config().muscl.first_order = false;  // switch MUSCL on
      rnorm = residual_norm(E, w, R);
      if (reference <= 0) r_ref = rnorm;
    }
    if (!std::isfinite(rnorm)) {
      res.reason = "residual is not finite at step " + std::to_string(step) + ": " + first_bad_cell(E, R, false);
      break;
    }
    if (rnorm <= r_target * std::pow(10.0, -p.residual_drop) && E.config().muscl.first_order == !second_order) {
      res.converged = true;
      res.reason = "converged";
      // polishing: the Hopf system uses A at w0, so take w0 to the round-off floor. First on in double
      // while a step still halves |R|; then Newton steps (tight linear solves) on the binary128 residual:
      // they end on the double nearest the discrete root, to an ulp in a few entries, whichever Krylov
      // path (and rank count) led there. Without them w0 on two rank counts differs by the double
      // residual's round-off times the Jacobian's conditioning, and Ubar by up to 1.3e-9 (README).
      const size_t n = res.history.size();
      const bool progressing = n < 2 || res.history[n - 1].residual < 0.5 * res.history[n - 2].residual;
      if (!p.polish) break;
      if (!extended && (!progressing || polished >= 10)) {
        if (p.extended_polish_steps <= 0) break;
        extended = true, polished = 0;
        rnorm = residual_norm(E, w, R, true);
        sys.set_tolerance(std::min(p.linear_tolerance, 1e-6));  // each step then lands on the root
      } else if (extended && (landed || ++polished >= p.extended_polish_steps)) {
        break;
      } else if (!extended) {
        ++polished;
      }
    }
    const double cfl = std::min(p.cfl_max, damping.scale * p.cfl_start * std::max(1.0, r_ref / rnorm));
    E.local_timestep(w, cfl, D);
    for (double& d : D) d = 1.0 / d;  // D = I / dt
    E.gather(R, b.data());
    const KrylovResult kr = sys.solve(E, w, D, b, x);
    res.linear_iterations += kr.iterations;
    // update, with a retry at a smaller CFL when the state turns unphysical
    Field wnew = w;
    E.gather(w, wv.data());
    wv += x;
    E.scatter(wv.data(), wnew);
    const bool singular = kr.reason.rfind("breakdown: BILU(0)", 0) == 0;
    const bool admissible = !singular && physical(E, wnew);
    double rnew = admissible ? residual_norm(E, wnew, R, extended) : NAN;
    if (!std::isfinite(rnew)) {
      // say why, for the progress line of the step that is finally taken
      const std::string krylov = kr.reason.rfind("breakdown", 0) == 0 ? "Krylov " + kr.reason + "; " : "";
      retry_reason = singular ? kr.reason.substr(11)
                              : krylov + (admissible ? "residual not finite at " + first_bad_cell(E, R, false)
                                                     : "update not admissible at " + first_bad_cell(E, wnew, true));
      ++retries;
      if (!damping.reject(cfl)) {  // the next try would be below CFL 0.01: give up
        std::string where = singular ? kr.reason.substr(11) : first_bad_cell(E, R, false);  // the residual first: a NaN starts there
        if (where.empty()) where = first_bad_cell(E, wnew, true);
        res.reason = "no admissible step even at CFL 0.01 (step " + std::to_string(step) + ", |R| " +
                     std::to_string(rnorm) + "): " + where;
        break;
      }
      residual_norm(E, w, R, extended);  // restore R for the retry
      --step;
      continue;
    }
    damping.accept();
    w = wnew;
    if (extended) {
      // the update's own error, at most its linear solve's relative residual times its size (times the
      // Jacobian's conditioning, hence the margin of 1e-2), below an ulp of the state: the state is then
      // the double nearest the root to an ulp, and a further step would not move it
      const double ex = E.comm().max(x.lpNorm<Eigen::Infinity>()), ew = E.comm().max(wv.lpNorm<Eigen::Infinity>());
      landed = kr.true_residual * ex <= 1e-2 * std::numeric_limits<double>::epsilon() * ew;
    }
    if (E.config().farfield_vortex) {
      update_vortex();
      rnew = residual_norm(E, w, R, extended);
    }
    rnorm = rnew;
    res.steps = step;
    res.history.push_back({step, cfl, rnorm, kr.true_residual, seconds(), kr.iterations, retries, retry_reason});
    res.retries += retries;
    retries = 0;
    retry_reason.clear();
    if (monitor) monitor(res.history.back(), res.residual_initial);
  }
  if (res.reason.empty()) {
    res.converged = rnorm <= r_target * std::pow(10.0, -p.residual_drop);
    res.reason = res.converged ? "converged" : "max_steps reached";
    if (!res.converged) {  // where it stalled
      residual_norm(E, w, R, extended);
      char norm[32];
      std::snprintf(norm, sizeof norm, "%.4e", rnorm);
      res.reason += std::string(" (|R| ") + norm + ", largest at " + largest_residual_cell(E, R) + ")";
    }
  }
  E.config().muscl.first_order = !second_order;
  res.residual_final = rnorm;
  res.wall_s = seconds();
  return res;
}

}  // namespace hopf
