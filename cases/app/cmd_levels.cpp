// hopf sweep --levels L1,L2,...: the flutter boundary on each grid level (run_level_sweeps,
// src/flutter/levels.hpp) and its grid convergence band. DIR/<level>/ holds each level's boundary.csv,
// boundary.png, summary.json and checkpoint.h5 as a plain sweep writes them; DIR/convergence.csv,
// convergence.png and summary.json the extrapolate and the band. All of it is rewritten after every point;
// --restart goes on after each level's checkpoint.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "blocks/error.hpp"
#include "cases/app/commands.hpp"
#include "io/convergence.hpp"
#include "io/grid_setup.hpp"
#include "io/results.hpp"
#include "src/flutter/flutter.hpp"

namespace hopf {

namespace {

// "medium,fine,xfine" as its list (checked by check_level_list).
std::vector<std::string> parse_levels(const std::string& text) {
  std::vector<std::string> levels;
  std::stringstream in(text);
  for (std::string l; std::getline(in, l, ',');) {
    l.erase(0, l.find_first_not_of(' '));
    l.erase(l.find_last_not_of(' ') + 1);
    levels.push_back(l);
  }
  check_level_list(levels, "command line: --levels '" + text + "'");
  return levels;
}

}  // namespace

int run_sweep_levels(const Options& o, const Comm& comm) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  if (o.level) throw InputError("command line: --level with --levels: give the levels in --levels alone");
  if (o.vg) throw InputError("command line: --vg with --levels is not available (run hopf sweep --vg on one level)");
  const std::vector<std::string> levels = parse_levels(*o.levels);
  const Case base = load_case(o);
  if (comm.root()) std::cout << base.echo() << std::flush;
  std::vector<Case> cases;
  std::vector<std::shared_ptr<const Layout>> layouts;
  std::vector<std::vector<SweepPoint>> done(levels.size());
  std::vector<Checkpoint> ck(levels.size());
  std::vector<std::string> dirs;
  // every input is read (the grids and the checkpoints too) before anything in the output folder is touched
  for (size_t l = 0; l < levels.size(); ++l) {
    Case c = base;
    c.level = levels[l];
    dirs.push_back((fs::path(o.out) / levels[l]).string());
    ck[l].settings = restart_fingerprint(c);
    const std::string path = (fs::path(dirs[l]) / "checkpoint.h5").string();
    if (o.restart && fs::exists(path)) done[l] = ck[l].points = resume_checkpoint(path, ck[l].settings).points;
    for (SweepPoint& p : done[l]) p.max_mach = max_local_mach(p.state, c.flow.gamma);  // not in the checkpoint
    layouts.push_back(make_layout(case_grid(c), comm, c.partition));
    cases.push_back(std::move(c));
  }
  prepare_output(o, comm, o.restart);
  on_root(comm, [&] {
    for (size_t l = 0; l < levels.size(); ++l) {
      fs::create_directories(dirs[l]);
      const std::string path = (fs::path(dirs[l]) / "checkpoint.h5").string();
      if (!o.restart && fs::exists(path)) fs::rename(path, path + ".previous");
      if (o.restart && !done[l].empty())
        std::printf("hopf sweep --levels: %s: restart after the %zu points of its checkpoint\n", levels[l].c_str(), done[l].size());
    }
  });
  std::fflush(stdout);
  const std::string section = section_name(base) + ", mu_s = " + nlohmann::json(base.structure.mu_s).dump();
  auto info_of = [&](size_t l) {
    return SweepInfo{base.path, levels[l], section + ", " + levels[l] + " grid", base.structure.mu_s, comm.size(), seconds_since(t0)};
  };
  LevelSweeps partial;  // what is finished so far, for the convergence files after every point
  partial.levels = levels;
  partial.sweeps = done;
  auto extra = [&] {
    return nlohmann::json{{"case", base.path}, {"mu_s", base.structure.mu_s}, {"ranks", comm.size()}, {"wall_s", seconds_since(t0)},
                          {"level_folders", levels}};
  };
  const LevelSweeps s = run_level_sweeps(model_params(base), base.sweep, levels, layouts, comm, done,
                                         [&](size_t l, const std::vector<SweepPoint>& points) {
    ck[l].points = points;
    partial.sweeps[l] = by_mach(points);
    on_root(comm, [&] {
      write_checkpoint((fs::path(dirs[l]) / "checkpoint.h5").string(), ck[l]);
      write_boundary(dirs[l], ck[l].points, info_of(l));
      write_convergence(o.out, partial, section, extra());
    });
    note_kept(o, levels[l] + "/checkpoint.h5 keeps " + std::to_string(points.size()) + " point" + (points.size() == 1 ? "" : "s") +
                     " of that level");
  });
  int ok = 0, total = 0;
  for (const std::vector<SweepPoint>& pts : s.sweeps)
    for (const SweepPoint& p : pts) ok += p.converged, ++total;
  if (comm.root()) {
    write_convergence(o.out, s, section, extra());
    std::printf("hopf sweep --levels: %s\n", o.levels->c_str());
    std::printf("  %-8s", "mach");
    for (const std::string& l : levels) std::printf(" %12s", l.c_str());
    std::printf(" %12s %7s %10s  %s\n", "extrapolate", "order", "GCI %", "convergence");
    for (const ConvergencePoint& c : convergence_table(s)) {
      std::printf("  %-8.4f", c.mach);
      for (double u : c.ubar) std::printf(" %12.6f", u);
      std::printf(" %12.6f %7.2f %10.3f  %s\n", c.ubar_band.extrapolated, c.ubar_band.observed_order,
                  100 * c.ubar_band.gci / c.ubar.back(), c.ubar_band.kind.c_str());
    }
    std::printf("hopf sweep --levels: %d of %d points converged, %.1f s on %d rank%s\n  wrote %s/convergence.csv, "
                "convergence.png, summary.json and each level's folder\n",
                ok, total, seconds_since(t0), comm.size(), comm.size() > 1 ? "s" : "", o.out.c_str());
  }
  return ok == total ? 0 : 1;
}

}  // namespace hopf
