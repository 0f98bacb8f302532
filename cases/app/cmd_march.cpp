// hopf march: a coupled time-marching response at one Ubar, or a bisection on Ubar for the flutter
// speed (DESIGN.md s8, s10); with --check, responses either side of a boundary (cmd_check.cpp).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "blocks/error.hpp"
#include "cases/app/commands.hpp"
#include "io/grid_setup.hpp"
#include "io/results.hpp"
#include "src/flutter/flutter.hpp"

namespace hopf {

int run_march(const Options& o, const Comm& comm) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o);
  if (o.check) {
    if (o.bracket || o.ubar) throw InputError("--check runs its own Ubar values: leave out --ubar and --bracket");
    return run_check(o, comm, c);
  }
  double lo = 0, hi = 0;
  if (o.bracket) {
    char comma = 0;
    std::istringstream in(*o.bracket);
    if (!(in >> lo >> comma >> hi) || comma != ',' || !(in >> std::ws).eof() || !(lo > 0) || !(hi > lo) || !std::isfinite(hi))
      throw InputError("--bracket '" + *o.bracket + "': expected LO,HI with 0 < LO < HI");
  } else if (!o.ubar) {
    throw InputError("--ubar must be given (or --bracket LO,HI)");
  }
  const int per_cycle = steps_per_cycle(c.march, c.march.period_omega > 0 ? c.march.period_omega : c.hopf.omega_start);
  const int steps = per_cycle * c.march.cycles;
  if (comm.root()) std::cout << c.echo() << std::flush;
  prepare_output(o, comm);
  EquilibriumStart eq;  // at incidence: the static equilibrium, first at the run's Ubar
  eq.ubar = o.ubar ? *o.ubar : lo;
  CoupledModel m = build_model(model_params(c), make_layout(case_grid(c), comm, c.partition), comm, true, nullptr, eq);
  std::vector<Response> runs;
  FlutterSearch search;
  if (o.bracket) {
    search = bracket_flutter(m, c.march, lo, hi, per_cycle, c.march.cycles, [&](const Response& r, int k) {
      on_root(comm, [&] { write_history((fs::path(o.out) / ("history_" + std::to_string(k) + ".csv")).string(), r.run); });
    });
    runs = search.runs;
  } else {
    runs.push_back(respond(m, c.march, *o.ubar, per_cycle, c.march.cycles));
  }
  const BracketResult& br = search.bracket;
  const double wall_s = seconds_since(t0);
  const Response& last = runs.back();
  const bool ok = o.bracket ? br.ok : last.ok();
  if (!comm.root()) return ok ? 0 : 1;
  const fs::path dir(o.out);
  if (!o.bracket) write_history((dir / "history.csv").string(), last.run);
  std::ostringstream title;
  title << section_name(c) << ", mu_s = " << c.structure.mu_s << ", M = " << c.flow.mach << ", " << c.level << " grid: pitch";
  plot_png((dir / "response.png").string(), response_plot(runs, title.str()));
  nlohmann::json j = {{"command", "march"}, {"case", c.path}, {"mach", c.flow.mach}, {"level", c.level},
                      {"cells", m.cells()}, {"ranks", comm.size()}, {"ubar", o.bracket ? br.ubar_flutter : last.ubar},
                      {"dt", c.march.dt}, {"steps_per_cycle", per_cycle}, {"cycles", c.march.cycles}, {"steps", steps},
                      {"inner_drop", c.march.inner_drop}, {"pitch_deg", c.march.pitch_deg},
                      {"fit_window", {last.fit.t_from, last.fit.t_to}}, {"converged", ok},
                      {"reason", o.bracket ? br.reason : (last.run.ok ? last.fit.reason : last.run.reason)},
                      {"steady_wall_s", m.steady.wall_s}, {"wall_s", wall_s}};
  const nlohmann::json lj = response_json(last);  // the (last) response's figures at the top level too
  for (const char* k : {"growth_rate", "frequency", "growth_rate_peaks", "frequency_peaks", "pitch_amplitude_deg",
                        "plunge_amplitude", "amplitude_change_per_cycle", "settling"})
    j[k] = lj[k];
  if (o.bracket) {
    nlohmann::json list = nlohmann::json::array();
    for (const Response& r : runs) list.push_back(response_json(r));
    j["ubar_flutter"] = br.ubar_flutter;
    j["bracket"] = {br.lo, br.hi};
    j["runs"] = int(runs.size());
    j["run_list"] = list;
  } else {
    j["run"] = lj;
  }
  write_json((dir / "summary.json").string(), j);
  std::printf("hopf march: wrote %s/summary.json, %s, response.png (%.1f s)\n", o.out.c_str(),
              o.bracket ? "history_N.csv" : "history.csv", wall_s);
  return ok ? 0 : 1;
}

}  // namespace hopf
