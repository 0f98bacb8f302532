// hopf sweep: the flutter boundary over a Mach list (run_sweep, src/flutter/sweep.hpp). After every
// finished point the checkpoint and the result files are rewritten atomically; --restart continues
// after the last point of the checkpoint, whose settings must match the case's (restart_fingerprint).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "blocks/error.hpp"
#include "cases/app/commands.hpp"
#include "io/checkpoint.hpp"
#include "io/grid_setup.hpp"
#include "io/results.hpp"
#include "src/flutter/flutter.hpp"

namespace hopf {

Checkpoint resume_checkpoint(const std::string& path, const std::map<std::string, std::string>& settings) {
  const Checkpoint old = read_checkpoint(path);
  for (const auto& [k, v] : settings) {
    auto it = old.settings.find(k);
    if (it == old.settings.end() || it->second != v)
      throw InputError("checkpoint '" + path + "' was made with other settings: " + k + " there is '" +
                  (it == old.settings.end() ? std::string("(missing)") : it->second) + "', here '" + v + "'");
  }
  for (const auto& [k, v] : old.settings)
    if (!settings.count(k))
      throw InputError("checkpoint '" + path + "' was made with other settings: " + k + " there is '" + v + "', here (missing)");
  return old;
}

namespace {

// --vg LO:HI:N: a damping diagram at each converged point over N values from LO to HI times its Ubar,
// the model rebuilt from the point's steady state: DIR/vg_M<mach>.csv, .png.
void write_sweep_vg(const Options& o, const Case& c, const std::vector<SweepPoint>& points,
                    std::shared_ptr<const Layout> layout, const Comm& comm) {
  const std::vector<double> fraction = parse_range(*o.vg, "command line: --vg");
  for (const SweepPoint& p : by_mach(points)) {
    if (!p.converged) continue;
    ModelParams mp = model_params(c);
    mp.flow.mach = p.mach;
    CoupledModel m = build_model(mp, layout, comm, false, &p.state);
    std::vector<double> ubar;
    for (double f : fraction) ubar.push_back(f * p.ubar);
    if (comm.root()) std::printf("hopf sweep --vg: M = %.6g, Ubar %.6g to %.6g\n", p.mach, ubar.front(), ubar.back());
    const VgDiagram d = damping_diagram(m, ubar, o.modes.value_or(2));
    char name[32];
    std::snprintf(name, sizeof name, "vg_M%.4f", p.mach);
    std::ostringstream title;
    title << section_name(c) << ", mu_s = " << c.structure.mu_s << ", M = " << p.mach << ", " << c.level << " grid";
    on_root(comm, [&] { write_vg((std::filesystem::path(o.out) / name).string(), d, title.str()); });
  }
}

}  // namespace

int run_sweep(const Options& o, const Comm& comm) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o);
  if (comm.root()) std::cout << c.echo() << std::flush;
  const std::string ckpath = (fs::path(o.out) / "checkpoint.h5").string();
  Checkpoint ck;
  ck.settings = restart_fingerprint(c);
  const bool resume = o.restart && fs::exists(ckpath);
  if (o.restart && !resume && comm.root())  // killed before its first point was finished
    std::printf("hopf sweep: --restart, but %s holds no checkpoint yet: starting from the first point\n", o.out.c_str());
  std::fflush(stdout);
  if (resume) ck.points = resume_checkpoint(ckpath, ck.settings).points;
  // every input is read (the grid too) before anything in the output folder is touched
  const auto layout = make_layout(case_grid(c), comm, c.partition);
  prepare_output(o, comm, o.restart);  // a folder with results only with --restart or --overwrite
  on_root(comm, [&] {
    if (!o.restart && fs::exists(ckpath)) {  // --overwrite: keep the old checkpoint beside the new one
      fs::rename(ckpath, ckpath + ".previous");
      std::printf("hopf sweep: the earlier checkpoint was moved to %s.previous\n", ckpath.c_str());
    }
  });
  if (comm.root() && resume) {
    double last = -1;
    for (const SweepPoint& p : ck.points) last = std::max(last, p.mach);
    std::printf("hopf sweep: restart after M = %.6g (%zu points in the checkpoint)\n", last, ck.points.size());
  }
  std::fflush(stdout);
  SweepInfo info{c.path, c.level, section_name(c) + ", mu_s = " + nlohmann::json(c.structure.mu_s).dump() + ", " + c.level + " grid",
                 c.structure.mu_s, comm.size(), 0.0};
  ck.points = run_sweep(model_params(c), c.sweep, layout, comm, ck.points, [&](const std::vector<SweepPoint>& points) {
    ck.points = points;
    info.wall_s = seconds_since(t0);
    on_root(comm, [&] {
      write_checkpoint(ckpath, ck);
      write_boundary(o.out, ck.points, info);
    });
    note_kept(o, "checkpoint.h5 keeps " + std::to_string(points.size()) + " point" + (points.size() == 1 ? "" : "s") +
                     " (boundary.csv has them)");
  });
  if (o.vg) write_sweep_vg(o, c, ck.points, layout, comm);
  info.wall_s = seconds_since(t0);
  int ok = 0;
  for (const SweepPoint& p : ck.points) ok += p.converged;
  if (comm.root()) {
    write_boundary(o.out, ck.points, info);
    std::printf("hopf sweep: %d of %zu points converged, %.1f s on %d rank%s (%.1f s per point)\n  wrote %s/boundary.csv, "
                "boundary.png, checkpoint.h5, summary.json\n",
                ok, ck.points.size(), info.wall_s, comm.size(), comm.size() > 1 ? "s" : "",
                info.wall_s / std::max<size_t>(1, ck.points.size()), o.out.c_str());
  }
  return ok == int(ck.points.size()) ? 0 : 1;
}

}  // namespace hopf
