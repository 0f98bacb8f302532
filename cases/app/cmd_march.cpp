// hopf march: coupled time-marching responses at one Ubar, or a bisection on Ubar for the flutter speed
// (DESIGN.md s8, s10).
#include <algorithm>
#include <chrono>
#include <fstream>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "blocks/error.hpp"
#include "cases/app/aeroelastic_setup.hpp"
#include "io/output.hpp"
#include "src/march/response_fit.hpp"
#include "src/hopf/sweep_params.hpp"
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
  r.fit = fit_march(r.run, mp, mp.dt * per_cycle);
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

namespace {

struct BoundaryPoint {
  double mach, ubar, omega;
};

// The converged points of a hopf sweep boundary.csv (columns by name).
std::vector<BoundaryPoint> read_boundary(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("--check '" + path + "': cannot open");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> cols;
  {
    std::istringstream h(line);
    for (std::string c; std::getline(h, c, ',');) cols.push_back(c);
  }
  auto col = [&](const char* name) {
    for (size_t k = 0; k < cols.size(); ++k)
      if (cols[k] == name) return int(k);
    throw Error("--check '" + path + "': no column '" + name + "' (not a hopf sweep boundary.csv)");
  };
  const int cm = col("mach"), cu = col("ubar"), co = col("omega"), cc = col("converged");
  std::vector<BoundaryPoint> pts;
  for (int row = 2; std::getline(in, line); ++row) {
    std::vector<double> v;
    std::istringstream r(line);
    for (std::string f; std::getline(r, f, ',');) {
      try {
        v.push_back(std::stod(f));
      } catch (...) {
        throw Error("--check '" + path + "': line " + std::to_string(row) + ": '" + f + "' is not a number");
      }
    }
    if (int(v.size()) != int(cols.size()))
      throw Error("--check '" + path + "': line " + std::to_string(row) + " has " + std::to_string(v.size()) +
                  " fields, the header " + std::to_string(cols.size()));
    if (v[cc] == 1 && v[cu] > 0 && v[co] > 0) pts.push_back({v[cm], v[cu], v[co]});
  }
  if (pts.empty()) throw Error("--check '" + path + "': no converged point");
  return pts;
}

// Time-marching responses either side of a computed boundary: the paper's Figs. 9 and 11.
int run_check(const Options& o, const Comm& comm, Case c) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<BoundaryPoint> all = read_boundary(*o.check);
  const double margin = o.margin.value_or(0.05);
  if (!(margin > 0 && margin < 0.5)) throw Error("--margin " + std::to_string(margin) + ": must be in (0, 0.5)");
  std::vector<BoundaryPoint> at;
  if (o.check_mach) {
    for (double m : parse_mach_list(*o.check_mach)) {
      auto it = std::find_if(all.begin(), all.end(), [&](const BoundaryPoint& p) { return std::abs(p.mach - m) < 1e-9; });
      if (it == all.end()) throw Error("--check-mach: M = " + std::to_string(m) + " is not a converged point of " + *o.check);
      at.push_back(*it);
    }
  } else {
    const size_t n = std::min<size_t>(5, all.size());
    for (size_t k = 0; k < n; ++k) at.push_back(all[n == 1 ? 0 : k * (all.size() - 1) / (n - 1)]);
  }
  if (comm.root()) std::cout << c.echo() << std::flush;
  prepare_output(o, comm);
  struct Row {
    BoundaryPoint b;
    double ubar;
    Response r;
  };
  std::vector<Row> rows;
  std::shared_ptr<Layout> layout;
  for (const BoundaryPoint& b : at) {
    c.flow.mach = b.mach;
    c.march.period_omega = b.omega;
    const int per_cycle = int(std::lround(2 * M_PI / b.omega / c.march.dt));
    if (comm.root()) std::printf("check at M = %g: Hopf Ubar = %.6f, omega = %.6f\n", b.mach, b.ubar, b.omega);
    AeroSetup s = setup_aeroelastic(c, comm, false, nullptr, layout);
    layout = s.layout;
    const Field w0 = *s.w0;
    for (double f : {1 - margin, 1 + margin})
      rows.push_back({b, f * b.ubar, respond(s, w0, f * b.ubar, per_cycle * c.march.cycles, per_cycle, comm)});
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!comm.root()) return 0;
  const fs::path dir(o.out);
  int agree = 0, failed = 0;
  write_file_atomic((dir / "check.csv").string(), [&](std::ostream& f) {
    f.precision(10);
    f << "mach,ubar_hopf,omega_hopf,ubar,growth_rate,frequency,stable,agrees_with_hopf,fit_ok\n";
    for (const Row& r : rows) {
      const bool ok = r.r.run.ok && r.r.fit.ok, stable = r.r.fit.growth_rate < 0;
      const bool agrees = ok && stable == (r.ubar < r.b.ubar);
      agree += agrees, failed += !ok;
      f << r.b.mach << "," << r.b.ubar << "," << r.b.omega << "," << r.ubar << "," << r.r.fit.growth_rate << ","
        << r.r.fit.frequency << "," << stable << "," << agrees << "," << ok << "\n";
    }
  });
  Series line{"Hopf boundary (" + c.level + " grid)", {}, {}, "linespoints"};
  for (const BoundaryPoint& b : all) line.x.push_back(b.mach), line.y.push_back(b.ubar);
  Series st{"time marching: decays", {}, {}, "points pt 6 ps 2"}, un{"time marching: grows", {}, {}, "points pt 2 ps 2"};
  for (const Row& r : rows)
    if (r.r.fit.ok) (r.r.fit.growth_rate < 0 ? st : un).x.push_back(r.b.mach), (r.r.fit.growth_rate < 0 ? st : un).y.push_back(r.ubar);
  std::ostringstream title;
  title << "NACA0012, mu_s = " << c.structure.mu_s << ": Hopf boundary and time-marching responses at (1 -+ " << margin
        << ") Ubar";
  plot_png((dir / "check.png").string(), PlotSpec{title.str(), "Mach", "Ubar", {line, st, un}});
  nlohmann::json list = nlohmann::json::array();
  for (const Row& r : rows) {
    nlohmann::json e = run_json(r.r);
    e["mach"] = r.b.mach, e["ubar_hopf"] = r.b.ubar, e["omega_hopf"] = r.b.omega;
    list.push_back(e);
  }
  write_json((dir / "summary.json").string(), {{"command", "march"}, {"mode", "check"}, {"case", c.path},
                                              {"level", c.level}, {"boundary", *o.check}, {"margin", margin},
                                              {"dt", c.march.dt}, {"cycles", c.march.cycles}, {"ranks", comm.size()},
                                              {"responses", list}, {"agreeing", agree}, {"failed", failed},
                                              {"wall_s", wall_s}});
  std::printf("hopf march --check: %d of %zu responses agree with the Hopf boundary (decay below, growth above), "
              "%d failed; wrote %s/check.csv, check.png, summary.json (%.1f s)\n",
              agree, rows.size(), failed, o.out.c_str(), wall_s);
  return agree == int(rows.size()) ? 0 : 1;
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
  if (o.check) {
    if (o.bracket || o.ubar) throw Error("--check runs its own Ubar values: leave out --ubar and --bracket");
    return run_check(o, comm, c);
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
  prepare_output(o, comm);
  AeroSetup s = setup_aeroelastic(c, comm, true);
  const Field w0 = *s.w0;
  std::vector<Response> runs;
  BracketResult br;
  if (o.bracket) {
    br = bisect_flutter(lo, hi, c.march.bracket_width, [&](double u) {
      runs.push_back(respond(s, w0, u, steps, per_cycle, comm));
      const Response& r = runs.back();
      on_root(comm, [&] { write_history((fs::path(o.out) / ("history_" + std::to_string(runs.size()) + ".csv")).string(), r.run); });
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
                        {"fit_window", {last.fit.t_from, last.fit.t_to}},
                        {"converged", ok},
                        {"reason", o.bracket ? br.reason : (last.run.ok ? last.fit.reason : last.run.reason)},
                        {"steady_wall_s", s.steady.wall_s},
                        {"wall_s", wall_s}};
    const nlohmann::json lj = run_json(last);  // the (last) response's figures at the top level too
    for (const char* k : {"growth_rate", "frequency", "growth_rate_peaks", "frequency_peaks"}) j[k] = lj[k];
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
