// hopf march: coupled time-marching responses at one Ubar, or a bisection on Ubar for the flutter speed
// (DESIGN.md s8, s10).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "blocks/error.hpp"
#include "cases/app/aeroelastic_setup.hpp"
#include "io/output.hpp"
#include "src/march/response_fit.hpp"
#include "src/march/time_march.hpp"

namespace hopf {

namespace {

namespace fs = std::filesystem;

struct Response {
  double ubar = 0;
  MarchResult run;
  ResponseFit fit;
};

// One response from the steady state w0 (left unchanged), with a progress line every quarter cycle.
Response respond(AeroSetup& s, const Field& w0, double ubar, int steps, int per_cycle, const Comm& comm) {
  const MarchParams& mp = s.c.march;
  Field wf = w0;
  const Eigen::Vector4d ws0(0.0, 0.0, mp.pitch_deg * M_PI / 180.0, 0.0);
  if (comm.root())
    std::printf("march: Ubar = %.6g, dt = %g, %d steps (%d per cycle), pitch disturbance %g deg\n", ubar, mp.dt, steps,
                per_cycle, mp.pitch_deg);
  const int every = std::max(1, per_cycle / 4);
  const auto t0 = std::chrono::steady_clock::now();
  Response r;
  r.ubar = ubar;
  r.run = time_march(*s.euler, s.problem->structure(), s.grid, wf, ws0, 0.0, ubar, steps, mp, s.c.solver,
                     [&](int step, const MarchSample& m) {
                       if (!comm.root() || step == 0 || (step % every != 0 && step != steps)) return;
                       const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                       std::printf("  step %5d  t %8.3f  alpha %11.4e  h %11.4e  CL %10.3e  inner %2d (%.1f orders)  %7.1f s\n",
                                   step, m.t, m.alpha, m.h, m.CL, m.inner, m.drop, el);
                       std::fflush(stdout);
                     });
  if (!r.run.ok) return r;
  std::vector<std::vector<double>> ch(2);
  for (const MarchSample& m : r.run.history) ch[0].push_back(m.alpha), ch[1].push_back(m.h);
  const double period = mp.dt * per_cycle;
  r.fit = fit_response(ch, mp.dt, 0.0, mp.fit_skip_cycles * period, period);
  if (comm.root())
    std::printf("  response at Ubar = %.6g: growth rate %+.5e, frequency %.6f (%d modes; peaks: %+.5e, %.6f, %d), %s; "
                "%lld inner iterations (%.2f per step), %.1f s\n",
                ubar, r.fit.growth_rate, r.fit.frequency, r.fit.modes, r.fit.growth_rate_peaks, r.fit.frequency_peaks, r.fit.peaks,
                r.fit.ok ? (r.fit.growth_rate < 0 ? "decays" : "grows") : r.fit.reason.c_str(), r.run.inner_iterations,
                double(r.run.inner_iterations) / std::max(1, steps), r.run.wall_s);
  return r;
}

void write_history(const std::string& path, const MarchResult& m) {
  write_file_atomic(path, [&](std::ostream& f) {
    f.precision(12);
    f << "t,h,alpha,CL,CM,inner_iterations,inner_drop_orders\n";
    for (const MarchSample& s : m.history)
      f << s.t << "," << s.h << "," << s.alpha << "," << s.CL << "," << s.CM << "," << s.inner << "," << s.drop << "\n";
  });
}

nlohmann::json run_json(const Response& r) {
  return {{"ubar", r.ubar},
          {"growth_rate", r.fit.growth_rate},
          {"frequency", r.fit.frequency},
          {"growth_rate_peaks", r.fit.growth_rate_peaks},
          {"frequency_peaks", r.fit.frequency_peaks},
          {"fit_ok", r.fit.ok},
          {"fit_reason", r.fit.reason},
          {"stable", r.fit.growth_rate < 0},
          {"march_ok", r.run.ok},
          {"march_reason", r.run.reason},
          {"inner_iterations", r.run.inner_iterations},
          {"linear_iterations", r.run.linear_iterations},
          {"steps_not_converged", r.run.steps_not_converged},
          {"wall_s", r.run.wall_s}};
}

std::vector<PlotSpec> response_plot(const std::vector<Response>& runs, const std::string& title) {
  PlotSpec a{title, "t = U t / c", "alpha (rad)", {}}, h{"Plunge", "t = U t / c", "h / c", {}};
  for (const Response& r : runs) {
    std::ostringstream name;
    name << "Ubar " << r.ubar;
    Series sa{name.str(), {}, {}, "lines"}, sh = sa;
    for (const MarchSample& m : r.run.history) sa.x.push_back(m.t), sa.y.push_back(m.alpha), sh.x.push_back(m.t), sh.y.push_back(m.h);
    a.series.push_back(sa), h.series.push_back(sh);
  }
  return {a, h};
}

}  // namespace

int run_march(const Options& o, const Comm& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  Case c = load_case(o);
  if (o.cycles) c.march.cycles = *o.cycles;
  if (o.dt) c.march.dt = *o.dt;
  try {
    check(c.march);
  } catch (const Error& e) {
    throw Error(std::string("command line: ") + e.what());
  }
  double lo = 0, hi = 0;
  if (o.bracket) {
    char comma = 0;
    std::istringstream in(*o.bracket);
    if (!(in >> lo >> comma >> hi) || comma != ',' || !(in >> std::ws).eof() || !(lo > 0) || !(hi > lo))
      throw Error("--bracket '" + *o.bracket + "': expected LO,HI with 0 < LO < HI");
  } else if (!o.ubar || !(*o.ubar > 0)) {
    throw Error("--ubar must be given and positive (or --bracket LO,HI)");
  }
  const double omega_cycle = c.march.period_omega > 0 ? c.march.period_omega : c.hopf.omega_start;
  if (!(omega_cycle > 0)) throw Error("march.period_omega and hopf.omega_start are 0: one of them sets the cycle length");
  const int per_cycle = int(std::lround(2 * M_PI / omega_cycle / c.march.dt));
  if (per_cycle < 8) throw Error("march.dt = " + std::to_string(c.march.dt) + ": fewer than 8 steps per cycle");
  const int steps = per_cycle * c.march.cycles;
  if (comm.root()) std::cout << c.echo() << std::flush;
  if (comm.root()) prepare_output_dir(o.out);
  AeroSetup s = setup_aeroelastic(c, comm, true);
  const Field w0 = *s.w0;
  std::vector<Response> runs;
  BracketResult br;
  if (o.bracket) {
    br = bisect_flutter(lo, hi, c.march.bracket_width, [&](double u) {
      runs.push_back(respond(s, w0, u, steps, per_cycle, comm));
      const Response& r = runs.back();
      if (comm.root())
        write_history((fs::path(o.out) / ("history_" + std::to_string(runs.size()) + ".csv")).string(), r.run);
      return r.run.ok && r.fit.ok ? r.fit.growth_rate : NAN;
    });
    if (comm.root())
      std::printf("bracket: %s; Ubar_flutter = %.6f in [%.6f, %.6f] after %zu responses\n", br.reason.c_str(),
                  br.ubar_flutter, br.lo, br.hi, runs.size());
  } else {
    runs.push_back(respond(s, w0, *o.ubar, steps, per_cycle, comm));
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Response& last = runs.back();
  const bool ok = o.bracket ? br.ok : (last.run.ok && last.fit.ok);
  if (comm.root()) {
    const fs::path dir(o.out);
    if (!o.bracket) write_history((dir / "history.csv").string(), last.run);
    std::ostringstream title;
    title << "NACA0012, mu_s = " << c.structure.mu_s << ", M = " << c.flow.mach << ", " << c.level << " grid: pitch";
    plot_png((dir / "response.png").string(), response_plot(runs, title.str()));
    nlohmann::json j = {{"command", "march"},
                        {"case", c.path},
                        {"mach", c.flow.mach},
                        {"level", c.level},
                        {"cells", s.layout->cells()},
                        {"ranks", comm.size()},
                        {"ubar", o.bracket ? br.ubar_flutter : last.ubar},
                        {"dt", c.march.dt},
                        {"steps_per_cycle", per_cycle},
                        {"cycles", c.march.cycles},
                        {"steps", steps},
                        {"inner_drop", c.march.inner_drop},
                        {"pitch_deg", c.march.pitch_deg},
                        {"growth_rate", last.fit.growth_rate},
                        {"frequency", last.fit.frequency},
                        {"growth_rate_peaks", last.fit.growth_rate_peaks},
                        {"frequency_peaks", last.fit.frequency_peaks},
                        {"fit_window", {last.fit.t_from, last.fit.t_to}},
                        {"converged", ok},
                        {"reason", o.bracket ? br.reason : (last.run.ok ? last.fit.reason : last.run.reason)},
                        {"steady_wall_s", s.steady.wall_s},
                        {"wall_s", wall_s}};
    if (o.bracket) {
      nlohmann::json list = nlohmann::json::array();
      for (const Response& r : runs) list.push_back(run_json(r));
      j["ubar_flutter"] = br.ubar_flutter;
      j["bracket"] = {br.lo, br.hi};
      j["runs"] = int(runs.size());
      j["run_list"] = list;
    } else {
      j["run"] = run_json(last);
    }
    write_json((dir / "summary.json").string(), j);
    std::printf("hopf march: wrote %s/summary.json, %s, response.png (%.1f s)\n", o.out.c_str(),
                o.bracket ? "history_N.csv" : "history.csv", wall_s);
  }
  return ok ? 0 : 1;
}

}  // namespace hopf
