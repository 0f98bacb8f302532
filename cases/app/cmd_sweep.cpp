// hopf sweep: the flutter boundary over a Mach list (paper section VII, DESIGN.md s7). Each point
// starts from the last converged one (steady state, Ubar, omega, eigenvector); a point that fails or
// jumps in Ubar by more than sweep.max_ubar_jump is retried from the last good point with the Mach
// step halved, down to sweep.min_mach_step; then a point that does not converge is recorded as failed
// and the sweep carries on, while a converged point that still jumps is kept (flagged in its reason).
// After every finished point the checkpoint is rewritten atomically; --restart continues after it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "blocks/error.hpp"
#include "cases/app/aeroelastic_setup.hpp"
#include "io/checkpoint.hpp"
#include "io/grid_setup.hpp"
#include "io/output.hpp"
#include "io/solution.hpp"
#include "src/hopf/hopf_solver.hpp"

namespace hopf {

namespace {

// What a restart must match: everything the boundary depends on except the Mach list.
std::map<std::string, std::string> sweep_settings(const Case& c) {
  std::ostringstream mesh, st, fl;
  mesh.precision(15), st.precision(15), fl.precision(15);
  mesh << c.mesh.points_airfoil << " " << c.mesh.points_wake << " " << c.mesh.points_normal << " "
       << c.mesh.farfield_radius << " " << c.mesh.wake_length << " " << c.mesh.wall_spacing << " " << c.mesh.le_spacing
       << " " << c.mesh.te_spacing;
  st << "mu_s " << c.structure.mu_s << " r_alpha " << c.structure.r_alpha << " x_alpha " << c.structure.x_alpha
     << " omega_r " << c.structure.omega_r << " x_ea " << c.structure.x_ea << " y_ea " << c.structure.y_ea;
  fl << "gamma " << c.flow.gamma << " kappa " << c.solver.muscl_kappa << " limiter_k " << c.solver.limiter_k;
  return {{"level", c.level}, {"geometry", c.coordinates.empty() ? c.airfoil : c.coordinates}, {"plot3d", c.plot3d},
          {"mesh", mesh.str()}, {"structure", st.str()}, {"flow", fl.str()}};
}



// One Mach number: steady state and Hopf point, from the last good point when there is one.
SweepPoint solve_point(const Case& base, double mach, const SweepPoint* good, const Comm& comm,
                       std::shared_ptr<Layout> layout) {
  const auto t0 = std::chrono::steady_clock::now();
  Case c = base;
  c.flow.mach = mach;
  SweepPoint pt;
  pt.mach = mach;
  try {
    AeroSetup s = setup_aeroelastic(c, comm, false, good ? &good->state : nullptr, layout);
    pt.steady_wall_s = s.steady.wall_s;
    const auto th = std::chrono::steady_clock::now();  // the Hopf point's cost: from here, and the problem's set-up
    HopfState st;
    if (good) {
      st.P1 = scatter_a(s, good->P1), st.P2 = scatter_a(s, good->P2);
      st.mu = good->ubar, st.omega = good->omega;
    } else st = start_state(s, comm, nullptr);
    HopfResult r = solve_hopf(*s.problem, st, c.hopf);
    if (good && !(r.converged && st.mu > 0 && st.omega > 0)) {
      // continuation failed: start again from the least stable mode of the spectrum at the last Ubar
      if (comm.root()) std::printf("sweep M = %.4f: continuation failed (%s); spectral restart\n", mach, r.reason.c_str());
      const double wall = r.wall_s;
      st = spectral_start(s, good->ubar, comm);
      r = solve_hopf(*s.problem, st, c.hopf);
      r.wall_s += wall;
      pt.spectral_restart = true;
    }
    // the lowest crossing? (sweep.check_lowest) a mode already unstable below Ubar* means another mode
    // crossed first: the spectral restart's upward scan from a stable Ubar finds that one
    // (probes at 0.6 .. 0.97 Ubar*: a mode unstable over a band below Ubar* and stable again is found
    // when the band is wider than about 10% of Ubar*)
    if (c.sweep.check_lowest && r.converged && st.omega > 0 && !pt.spectral_restart) {
      double im = 0, re = -1e300, at = 0;
      for (double f : {0.97, 0.9, 0.8, 0.7, 0.6}) {
        re = least_stable_real_part(s, f * st.mu, &im);
        at = f * st.mu;
        if (re > 0) break;
      }
      if (re > 0) {
        if (comm.root())
          std::printf("sweep M = %.4f: at Ubar = %.5f (below Ubar* = %.5f) an eigenvalue %+.3e %+.4f i is unstable: not "
                      "the lowest crossing; spectral restart\n", mach, at, st.mu, re, im);
        HopfState alt = spectral_start(s, st.mu, comm);
        HopfResult r2 = solve_hopf(*s.problem, alt, c.hopf);
        if (r2.converged && alt.mu > 0 && alt.mu < st.mu) {
          st = alt, r = r2;
          pt.spectral_restart = true;
        }
      }
    }
    pt.hopf_wall_s = s.problem_wall_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - th).count();
    pt.newton_iterations = r.iterations;
    for (const HopfStep& h : r.history) pt.residual_history.push_back(h.residual);
    pt.ubar = st.mu, pt.omega = st.omega;
    pt.converged = r.converged && st.mu > 0 && st.omega > 0;
    pt.reason = r.converged && !pt.converged ? "converged to a non-physical point (Ubar or omega <= 0)" : r.reason;
    if (pt.spectral_restart) pt.reason += " (after a spectral restart: a mode switch)";
    if (pt.converged) {
      pt.P1 = gather_a(s, st.P1), pt.P2 = gather_a(s, st.P2);
      pt.state = gather_state(*s.euler, *s.w0);
    }
  } catch (const Error& e) {
    pt.converged = false;
    pt.reason = e.what();
  }
  pt.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return pt;
}

void write_results(const std::string& dir, const Case& c, const Checkpoint& unsorted, int ranks, double wall_s) {
  namespace fs = std::filesystem;
  Checkpoint ck = unsorted;  // in Mach order (the step control finishes inserted points late)
  std::stable_sort(ck.points.begin(), ck.points.end(), [](const SweepPoint& a, const SweepPoint& b) { return a.mach < b.mach; });
  write_file_atomic((fs::path(dir) / "boundary.csv").string(), [&](std::ostream& f) {
    f.precision(15);
    f << "mach,ubar,omega,omega_over_omega_alpha,flutter_speed_index,newton_iterations,converged,seconds\n";
    for (const SweepPoint& p : ck.points)
      f << p.mach << "," << p.ubar << "," << p.omega << "," << p.omega * p.ubar / 2 << "," << p.ubar / std::sqrt(c.structure.mu_s)
        << "," << p.newton_iterations << "," << (p.converged ? 1 : 0) << "," << p.wall_s << "\n";
  });
  Series u{"Ubar (Hopf)", {}, {}, "linespoints"}, w{"omega / omega_alpha", {}, {}, "linespoints"},
      fail{"failed", {}, {}, "points"};
  for (const SweepPoint& p : ck.points) {
    if (!p.converged) {
      fail.x.push_back(p.mach), fail.y.push_back(0.0);
      continue;
    }
    u.x.push_back(p.mach), u.y.push_back(p.ubar);
    w.x.push_back(p.mach), w.y.push_back(p.omega * p.ubar / 2);
  }
  std::vector<Series> top{u};
  if (!fail.x.empty()) top.push_back(fail);
  const std::string title = "NACA0012, mu_s = " + nlohmann::json(c.structure.mu_s).dump() + ", " + c.level + " grid";
  plot_png((fs::path(dir) / "boundary.png").string(),
           std::vector<PlotSpec>{{"Flutter boundary: " + title, "Mach", "Ubar", top}, {"Flutter frequency", "Mach", "omega / omega_alpha", {w}}});
  nlohmann::json pts = nlohmann::json::array();
  for (const SweepPoint& p : ck.points)
    pts.push_back({{"mach", p.mach}, {"ubar", p.ubar}, {"omega", p.omega}, {"converged", p.converged},
                   {"newton_iterations", p.newton_iterations}, {"inserted", p.inserted}, {"reason", p.reason},
                   {"steady_wall_s", p.steady_wall_s}, {"hopf_wall_s", p.hopf_wall_s}, {"wall_s", p.wall_s}});
  write_json((fs::path(dir) / "summary.json").string(),
             {{"command", "sweep"}, {"case", c.path}, {"level", c.level}, {"mu_s", c.structure.mu_s}, {"ranks", ranks},
              {"points", pts}, {"wall_s", wall_s}});
}

}  // namespace

int run_sweep(const Options& o, const Comm& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o);
  if (comm.root()) std::cout << c.echo() << std::flush;
  namespace fs = std::filesystem;
  const std::string ckpath = (fs::path(o.out) / "checkpoint.h5").string();
  Checkpoint ck;
  ck.settings = sweep_settings(c);
  const bool resume = o.restart && fs::exists(ckpath);
  if (o.restart && !resume && comm.root())  // killed before its first point was finished
    std::printf("hopf sweep: --restart, but %s holds no checkpoint yet: starting from the first point\n", o.out.c_str());
  std::fflush(stdout);
  if (resume) {
    const Checkpoint old = read_checkpoint(ckpath);
    for (const auto& [k, v] : ck.settings) {
      auto it = old.settings.find(k);
      if (it == old.settings.end() || it->second != v)
        throw Error("checkpoint '" + ckpath + "' was made with other settings: " + k + " there is '" +
                    (it == old.settings.end() ? std::string("(missing)") : it->second) + "', here '" + v + "'");
    }
    ck.points = old.points;
  }
  // every input is read (the grid too) before anything in the output folder is touched
  const auto layout = std::make_shared<Layout>(case_grid(c), comm.size(), c.partition);
  prepare_output(o, comm, o.restart);  // a folder with results only with --restart or --overwrite
  on_root(comm, [&] {
    if (!o.restart && fs::exists(ckpath)) {
      // --overwrite: keep the old checkpoint beside the new one
      fs::rename(ckpath, ckpath + ".previous");
      std::printf("hopf sweep: the earlier checkpoint was moved to %s.previous\n", ckpath.c_str());
    }
  });
  const SweepPoint* good = nullptr;
  double last_done = -1.0;
  for (const SweepPoint& p : ck.points) {
    last_done = std::max(last_done, p.mach);
    if (p.converged) good = &p;
  }
  SweepPoint good_copy;
  if (good) good_copy = *good;
  bool have_good = good != nullptr;
  if (comm.root() && resume)
    std::printf("hopf sweep: restart after M = %.6g (%zu points in the checkpoint)\n", last_done, ck.points.size());
  std::fflush(stdout);
  auto finish_point = [&](SweepPoint p) {
    if (comm.root())
      std::printf("sweep M = %.4f: %s  Ubar = %.8f  omega = %.8f  (omega/omega_alpha %.5f)  newton %2d  "
                  "steady %.1f s  hopf %.1f s%s\n",
                  p.mach, p.converged ? "converged" : "FAILED   ", p.ubar, p.omega, p.omega * p.ubar / 2, p.newton_iterations,
                  p.steady_wall_s, p.hopf_wall_s, p.converged ? "" : ("  (" + p.reason + ")").c_str());
    std::fflush(stdout);
    ck.points.push_back(std::move(p));
    on_root(comm, [&] {
      write_checkpoint(ckpath, ck);
      write_results(o.out, c, ck, comm.size(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    });
  };
  for (double target : c.sweep.mach) {
    if (target <= last_done + 1e-12) continue;
    double attempt = target;
    while (true) {
      SweepPoint p = solve_point(c, attempt, have_good ? &good_copy : nullptr, comm, layout);
      const double jump = have_good && p.converged ? std::abs(p.ubar - good_copy.ubar) / good_copy.ubar : 0.0;
      // after a spectral restart the jump is the mode switch itself: accept it
      if (p.converged && (jump <= c.sweep.max_ubar_jump || p.spectral_restart)) {
        p.inserted = attempt != target;
        good_copy = p;
        have_good = true;
        finish_point(std::move(p));
        if (attempt == target) break;
        attempt = target;  // the intermediate point is done: on towards the target
        continue;
      }
      const std::string why = p.converged ? "Ubar jumped by " + std::to_string(100 * jump) + "%" : p.reason;
      const double half = have_good ? 0.5 * (attempt - good_copy.mach) : 0.0;
      if (have_good && half >= c.sweep.min_mach_step) {
        if (comm.root()) std::printf("sweep M = %.4f: %s; retrying at M = %.4f\n", attempt, why.c_str(), good_copy.mach + half);
        attempt = good_copy.mach + half;
        continue;
      }
      if (p.converged) {
        // a converged Hopf point that still jumps at the smallest step: a steep or discontinuous part of
        // the boundary (another branch takes over). It solves eq. (19): keep it, say so, go on from it.
        p.reason = "converged; Ubar jumped by " + std::to_string(100 * jump) + "% within the minimum Mach step";
        p.inserted = attempt != target;
        good_copy = p;
        finish_point(std::move(p));
        if (attempt == target) break;
        attempt = target;
        continue;
      }
      SweepPoint failed;
      failed.mach = target;
      failed.reason = why;
      failed.inserted = false;
      failed.ubar = p.ubar, failed.omega = p.omega, failed.newton_iterations = p.newton_iterations;
      failed.wall_s = p.wall_s, failed.steady_wall_s = p.steady_wall_s, failed.hopf_wall_s = p.hopf_wall_s;
      finish_point(std::move(failed));
      break;
    }
    last_done = target;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int ok = 0;
  for (const SweepPoint& p : ck.points) ok += p.converged;
  if (comm.root()) {
    write_results(o.out, c, ck, comm.size(), wall_s);
    std::printf("hopf sweep: %d of %zu points converged, %.1f s on %d rank%s (%.1f s per point)\n  wrote %s/boundary.csv, "
                "boundary.png, checkpoint.h5, summary.json\n",
                ok, ck.points.size(), wall_s, comm.size(), comm.size() > 1 ? "s" : "", wall_s / std::max<size_t>(1, ck.points.size()), o.out.c_str());
  }
  return ok == int(ck.points.size()) ? 0 : 1;
}

}  // namespace hopf
