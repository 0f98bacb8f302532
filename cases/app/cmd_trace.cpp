// hopf trace: the flutter boundary followed by arclength through the (Mach, Ubar) plane (run_trace,
// src/flutter/trace.hpp). After every point and fold the checkpoint and the result files (boundary.csv in
// trace order, boundary.png, folds.csv, summary.json) are rewritten atomically; --restart continues from
// the checkpoint's last points, whose settings must match the case's and the trace's start.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "blocks/error.hpp"
#include "cases/app/commands.hpp"
#include "io/checkpoint.hpp"
#include "io/grid_setup.hpp"
#include "io/results.hpp"
#include "src/flutter/flutter.hpp"

namespace hopf {

int run_trace(const Options& o, const Comm& comm) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o);
  const double from = o.from.value_or(c.sweep.mach.front()), to = o.to.value_or(c.sweep.mach.back());
  if (from == to)
    throw InputError("hopf trace: --from and --to are both " + std::to_string(from) + " (the case's sweep.mach has one number): give --from and --to");
  if (comm.root()) std::cout << c.echo() << std::flush;
  const std::string ckpath = (fs::path(o.out) / "checkpoint.h5").string();
  Checkpoint ck;
  ck.settings = restart_fingerprint(c);
  char start[32];
  std::snprintf(start, sizeof start, "%.17g", from);
  ck.settings["trace.from"] = start;  // a trace's checkpoint (a sweep's has no such setting)
  const bool resume = o.restart && fs::exists(ckpath);
  if (o.restart && !resume && comm.root())
    std::printf("hopf trace: --restart, but %s holds no checkpoint yet: starting from the first point\n", o.out.c_str());
  FlutterTrace done;
  if (resume) {
    const Checkpoint old = resume_checkpoint(ckpath, ck.settings);
    done.points = old.points, done.folds = old.folds;
  }
  const auto layout = make_layout(case_grid(c), comm, c.partition);
  prepare_output(o, comm, o.restart);
  on_root(comm, [&] {
    if (!o.restart && fs::exists(ckpath)) {
      fs::rename(ckpath, ckpath + ".previous");
      std::printf("hopf trace: the earlier checkpoint was moved to %s.previous\n", ckpath.c_str());
    }
  });
  std::fflush(stdout);
  SweepInfo info{c.path, c.level, section_name(c) + ", mu_s = " + nlohmann::json(c.structure.mu_s).dump() + ", " + c.level + " grid (trace)",
                 c.structure.mu_s, comm.size(), 0.0};
  info.trace = true;
  auto write = [&](const FlutterTrace& t) {
    ck.points = t.points, ck.folds = t.folds;
    info.folds = t.folds, info.reached_end = t.reached_end, info.reason = t.reason;
    info.wall_s = seconds_since(t0);
    on_root(comm, [&] {
      write_checkpoint(ckpath, ck);
      write_boundary(o.out, ck.points, info);
    });
    note_kept(o, "checkpoint.h5 keeps " + std::to_string(t.points.size()) + " traced point" + (t.points.size() == 1 ? "" : "s") +
                     " (boundary.csv has them)");
  };
  TraceParams tp = c.trace;
  tp.stations = c.sweep.mach;  // points at the sweep's Mach numbers too, for the comparison
  const FlutterTrace t = run_trace(model_params(c), tp, from, to, layout, comm, done, write);
  write(t);
  if (comm.root()) {
    std::printf("hopf trace: %zu points, %zu fold%s, %s; %.1f s on %d rank%s\n  wrote %s/boundary.csv, boundary.png, folds.csv, "
                "checkpoint.h5, summary.json\n", t.points.size(), t.folds.size(), t.folds.size() == 1 ? "" : "s", t.reason.c_str(),
                info.wall_s, comm.size(), comm.size() > 1 ? "s" : "", o.out.c_str());
    for (const CurveFold& f : t.folds)
      std::printf("  fold at M = %.10f, Ubar = %.10f, omega = %.8f (%s; %s)\n", f.nu, f.mu, f.omega,
                  f.maximum ? "the boundary turns back" : "the boundary turns forward", f.reason.c_str());
  }
  return t.reached_end ? 0 : 1;
}

}  // namespace hopf
