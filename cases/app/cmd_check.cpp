// hopf march --check BOUNDARY.csv: time-marching responses either side of a computed flutter boundary
// (check_boundary, the paper's Figs. 9 and 11): decay below it, growth above it.
#include <algorithm>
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

int run_check(const Options& o, const Comm& comm, const Case& c) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<BoundaryPoint> all = read_boundary(*o.check);
  const double margin = o.margin.value_or(0.05);
  std::vector<BoundaryPoint> at;
  if (o.check_mach) {
    for (double mach : parse_mach_list(*o.check_mach)) {
      auto it = std::find_if(all.begin(), all.end(), [&](const BoundaryPoint& p) { return std::abs(p.mach - mach) < 1e-9; });
      if (it == all.end()) throw InputError("--check-mach: M = " + std::to_string(mach) + " is not a converged point of " + *o.check);
      at.push_back(*it);
    }
  } else {  // five of the boundary's points, evenly spread
    const size_t n = std::min<size_t>(5, all.size());
    for (size_t k = 0; k < n; ++k) at.push_back(all[n == 1 ? 0 : k * (all.size() - 1) / (n - 1)]);
  }
  if (comm.root()) std::cout << c.echo() << std::flush;
  prepare_output(o, comm);
  const std::vector<BoundaryCheck> rows =
      check_boundary(model_params(c), c.march, at, margin, make_layout(case_grid(c), comm, c.partition), comm);
  const double wall_s = seconds_since(t0);
  int agree = 0, failed = 0;
  for (const BoundaryCheck& r : rows) agree += r.agrees(), failed += !r.response.ok();
  if (!comm.root()) return agree == int(rows.size()) ? 0 : 1;
  const std::filesystem::path dir(o.out);
  write_file_atomic((dir / "check.csv").string(), [&](std::ostream& f) {
    f.precision(10);
    f << "mach,ubar_hopf,omega_hopf,ubar,growth_rate,frequency,stable,agrees_with_hopf,fit_ok\n";
    for (const BoundaryCheck& r : rows)
      f << r.at.mach << "," << r.at.ubar << "," << r.at.omega << "," << r.ubar << "," << r.response.fit.growth_rate << ","
        << r.response.fit.frequency << "," << r.response.decays() << "," << r.agrees() << "," << r.response.ok() << "\n";
  });
  Series line{"Hopf boundary (" + c.level + " grid)", {}, {}, "linespoints"};
  for (const BoundaryPoint& b : all) line.x.push_back(b.mach), line.y.push_back(b.ubar);
  Series st{"time marching: decays", {}, {}, "points pt 6 ps 2"}, un{"time marching: grows", {}, {}, "points pt 2 ps 2"};
  for (const BoundaryCheck& r : rows)
    if (r.response.fit.ok) (r.response.decays() ? st : un).x.push_back(r.at.mach), (r.response.decays() ? st : un).y.push_back(r.ubar);
  std::ostringstream title;
  title << section_name(c) << ", mu_s = " << c.structure.mu_s << ": Hopf boundary and time-marching responses at (1 -+ "
        << margin << ") Ubar";
  plot_png((dir / "check.png").string(), PlotSpec{title.str(), "Mach", "Ubar", {line, st, un}});
  nlohmann::json list = nlohmann::json::array();
  for (const BoundaryCheck& r : rows) {
    nlohmann::json e = response_json(r.response);
    e["mach"] = r.at.mach, e["ubar_hopf"] = r.at.ubar, e["omega_hopf"] = r.at.omega;
    list.push_back(e);
  }
  write_json((dir / "summary.json").string(),
             {{"command", "march"}, {"mode", "check"}, {"case", c.path}, {"level", c.level}, {"boundary", *o.check},
              {"margin", margin}, {"dt", c.march.dt}, {"cycles", c.march.cycles}, {"ranks", comm.size()},
              {"responses", list}, {"agreeing", agree}, {"failed", failed}, {"wall_s", wall_s}});
  std::printf("hopf march --check: %d of %zu responses agree with the Hopf boundary (decay below, growth above), "
              "%d failed; wrote %s/check.csv, check.png, summary.json (%.1f s)\n",
              agree, rows.size(), failed, o.out.c_str(), wall_s);
  return agree == int(rows.size()) ? 0 : 1;
}

}  // namespace hopf
