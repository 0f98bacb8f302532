// hopf: direct flutter (Hopf bifurcation) analysis of a pitch-plunge airfoil in Euler flow.
// Command-line contract: DESIGN.md section 10. Exit codes: 0 done, 1 a solve failed, 2 bad input,
// 130 / 143 interrupted (SIGINT / SIGTERM), 3 anything else (blocks/error.hpp).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "blocks/error.hpp"
#include "cases/app/commands.hpp"
#include "src/discretisation/euler.hpp"
#include "io/output.hpp"
#include "io/run_guard.hpp"
#include "src/flutter/sweep_params.hpp"
#include "src/flutter/vg.hpp"

namespace hopf {

Case load_case(const Options& o) {
  Case c = read_case(o.case_path);
  apply_overrides(c, Overrides{o.level, o.mach_list, o.mach, o.alpha_deg, o.dt, o.period_omega, o.cycles}, "command line: ", "--");
  const std::string where = "command line: ";
  if (o.vg) parse_range(*o.vg, "command line: --vg");  // before any work
  if (o.lyapunov && o.command == "sweep") c.sweep.lyapunov = true;
  if (o.ubar_range) parse_range(*o.ubar_range, "command line: --ubar");
  if (o.ubar) check_value("--ubar", *o.ubar, positive("must be a positive number"), where);
  if (c.flow.alpha_deg != 0 && (o.vg || o.check || o.lyapunov || c.sweep.lyapunov))
    throw InputError("flow.alpha_deg = " + std::to_string(c.flow.alpha_deg) + ": hopf " + o.command + (o.lyapunov ? " --lyapunov" : "") +
                (o.check ? " --check" : "") + (o.vg ? " --vg" : "") +
                " at mean incidence is not available yet (static, point, sweep, march, spectrum and vg are)");
  if (o.from) check_value("--from", *o.from, open(0.0, 1.0, "must be a Mach number in (0, 1)"), where);
  if (o.to) check_value("--to", *o.to, open(0.0, 1.0, "must be a Mach number in (0, 1)"), where);
  if (o.from && o.to && *o.from == *o.to) throw InputError("command line: --from and --to are both " + std::to_string(*o.to) + ": nothing to trace");
  if (o.shift) check_value("--shift", *o.shift, positive("must be a positive number"), where);
  if (o.margin) check_value("--margin", *o.margin, open(0.0, 0.5), where);
  if (o.count) check_value("--count", *o.count, at_least(1), where);
  if (o.modes) check_value("--modes", *o.modes, at_least(1), where);
  return c;
}

void on_root(const Comm& comm, const std::function<void()>& work) {
  std::exception_ptr failure;
  if (comm.root()) {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
  }
  comm.rethrow_if_any(failure, "failed on rank 0");  // reported by rank 0 only
}

void prepare_output(const Options& o, const Comm& comm, bool overwrite_ok) {
  on_root(comm, [&] {
    prepare_output_dir(o.out, o.overwrite || overwrite_ok);  // takes the folder's lock first
    hold_output_dir(o.command_line);
  });
  set_interrupt_note(o.out + " holds nothing complete of this run yet; run it again: " + o.command_line);
}

void note_kept(const Options& o, const std::string& kept) {
  set_interrupt_note(o.out + "/" + kept + "; continue with: " + o.restart_line);
}

// Input errors are found identically on every rank before any collective work, and the solvers agree
// on a failure before they throw: then every rank arrives here, rank 0 says it once and all return.
// An error on some ranks only (a file rank 0 cannot write, an internal fault) leaves the others in a
// collective: after a short wait the rank that failed says what and where, and ends the whole job.
int exit_code(ErrorKind k) {
  switch (k) {
    case ErrorKind::input: return 2;
    case ErrorKind::solve: return 1;
    case ErrorKind::interrupted: return 143;  // an interrupt caught by the handler exits with its own signal's code (io/run_guard.hpp)
    case ErrorKind::internal: break;
  }
  return 3;
}

int fail(const Comm& comm, const std::string& command, const std::string& what, int code) {
  if (comm.size() == 1 || comm.all_arrive_within(5.0)) {
    if (comm.root()) std::cerr << "hopf " << command << ": " << what << "\n";
    return code;
  }
  std::cerr << "hopf " << command << ": rank " << comm.rank() << " of " << comm.size() << ": " << what
            << " (the other ranks are ended)\n";
  std::cerr.flush();
  MPI_Abort(comm.raw(), code);
  return code;
}

}  // namespace hopf

namespace {

struct Command {
  const char* name;
  const char* help;
  const char* issue;  // for commands not built yet: what will bring them
};

const Command kCommands[] = {
    {"mesh", "Generate (or read) the C-mesh at a level, write grid.xyz (Plot3D) and its quality", nullptr},
    {"steady", "Steady Euler solution at one Mach number and incidence", nullptr},
    {"point", "Steady state, then the Hopf (flutter) point at one Mach number", nullptr},
    {"sweep", "Flutter boundary over a Mach list, with continuation and checkpoints", nullptr},
    {"trace", "Flutter boundary followed by arclength in (Mach, Ubar): boundaries that turn back, their folds", nullptr},
    {"march", "Coupled time-marching response at a given Ubar (or a bisection on Ubar)", nullptr},
    {"spectrum", "Eigenvalues of the coupled Jacobian nearest the imaginary axis", nullptr},
    {"static", "The static aeroelastic equilibrium at a given Ubar: deflections, loads, aerodynamic stiffness", nullptr},
    {"vg", "Damping and frequency of the aeroelastic modes along a list of Ubar values (V-g diagram)", nullptr},
    {"export", "Jacobians and the Hopf system as MatrixMarket files", nullptr},
};

}  // namespace

namespace {

// The fault-handling tests' hook (tests/test_cli.sh, test_bad_input.sh): HOPF_INJECT_NAN=RANK:CALL puts a
// NaN into the residual from its CALL-th evaluation on, HOPF_INJECT_THROW=RANK:CALL throws there.
void inject_faults_from_environment() {
  hopf::FaultInjection f;
  if (const char* e = std::getenv("HOPF_INJECT_NAN")) std::sscanf(e, "%d:%ld", &f.rank, &f.call);
  if (const char* e = std::getenv("HOPF_INJECT_THROW")) {
    std::sscanf(e, "%d:%ld", &f.rank, &f.call);
    f.throw_instead = true;
  }
  hopf::inject_faults(f);
}

// The command line that continues this one: --restart in place of --overwrite.
std::string restart_command(int argc, char** argv) {
  std::vector<char*> again;
  bool has_restart = false;
  for (int k = 0; k < argc; ++k) {
    if (std::string(argv[k]) == "--overwrite") continue;
    has_restart = has_restart || std::string(argv[k]) == "--restart";
    again.push_back(argv[k]);
  }
  static char restart_flag[] = "--restart";
  if (!has_restart) again.push_back(restart_flag);
  return hopf::shell_command(int(again.size()), again.data());
}

}  // namespace

int main(int argc, char** argv) {
  hopf::MpiSession mpi(argc, argv);
  inject_faults_from_environment();
  const hopf::Comm comm;
  hopf::install_interrupt_handlers(comm.root());
  CLI::App app{"hopf: flutter boundaries as Hopf bifurcation points of the coupled Euler / pitch-plunge system"};
  app.require_subcommand(1);
  CLI::App* keys = app.add_subcommand("keys", "The case-file keys with their defaults, ranges and meaning (Markdown)");
  app.set_version_flag("--version", "hopf 0.1.0");
  hopf::Options o;
  std::map<std::string, CLI::App*> sub;
  for (const Command& c : kCommands) {
    CLI::App* s = app.add_subcommand(c.name, c.help);
    sub[c.name] = s;
    s->add_option("CASE", o.case_path, "case file (TOML), e.g. cases/naca0012_light.toml")->required();
    s->add_option("--level", o.level, "grid level: vcoarse, coarse, medium, fine, xfine, xxfine (default: the case file's)");
    s->add_option("--out", o.out, "output folder (default: out/<case>_<command>)");
    s->add_flag("--overwrite", o.overwrite, "replace the results of an earlier run in the output folder");
  }
  for (const char* n : {"steady", "point", "march", "spectrum", "vg", "export", "static"})
    sub[n]->add_option("--mach", o.mach, "free-stream Mach number (default: the case file's)");
  for (const char* n : {"steady", "point", "march", "spectrum", "vg", "export", "static", "sweep"})
    sub[n]->add_option("--alpha", o.alpha_deg, "mean incidence in degrees (default: the case file's flow.alpha_deg)");
  sub["static"]->add_option("--ubar", o.ubar, "reduced velocity Ubar")->required();
  sub["point"]->add_flag("--lyapunov", o.lyapunov,
                         "also the first Lyapunov coefficient (criticality, limit-cycle amplitude): a direct solve, experimental");
  sub["sweep"]->add_flag("--lyapunov", o.lyapunov, "also l1 at every point (sweep.lyapunov: criticality, limit-cycle amplitudes)");
  sub["sweep"]->add_option("--mach", o.mach_list, "Mach list: 0.5:0.95:0.05 or 0.8,0.81,0.82");
  sub["sweep"]->add_option("--vg", o.vg, "LO:HI:N: after the sweep, a damping diagram at each point over LO..HI times its Ubar");
  sub["sweep"]->add_option("--modes", o.modes, "with --vg: modes to follow (default 2)");
  sub["sweep"]->add_flag("--restart", o.restart, "continue after the last point of DIR/checkpoint.h5");
  sub["sweep"]->add_option("--levels", o.levels, "L1,L2,...: every Mach number on each grid level (coarsest first, e.g. "
                                                 "medium,fine,xfine), with the Richardson extrapolate and GCI band (DIR/convergence.csv)");
  sub["trace"]->add_option("--from", o.from, "the Mach number to start at (default: the first of sweep.mach)");
  sub["trace"]->add_option("--to", o.to, "the Mach number to end at (default: the last of sweep.mach)");
  sub["trace"]->add_option("--alpha", o.alpha_deg, "mean incidence in degrees (default: the case file's flow.alpha_deg)");
  sub["trace"]->add_flag("--restart", o.restart, "continue after the last point of DIR/checkpoint.h5");
  sub["march"]->add_option("--ubar", o.ubar, "reduced velocity Ubar (not with --bracket)");
  sub["march"]->add_option("--cycles", o.cycles, "cycles of 2 pi / march.period_omega to march (default march.cycles = 4)");
  sub["march"]->add_option("--dt", o.dt, "real time step in U t / c (default march.dt = 0.125)");
  sub["march"]->add_option("--omega", o.period_omega, "the frequency whose cycle sets --cycles' length (default march.period_omega, "
                                                      "0: hopf.omega_start; --check: each point's Hopf frequency)");
  sub["march"]->add_option("--bracket", o.bracket, "LO,HI: bisect on Ubar for the flutter speed");
  sub["march"]->add_option("--check", o.check, "BOUNDARY.csv of hopf sweep: responses either side of it (Figs. 9, 11)");
  sub["march"]->add_option("--check-mach", o.check_mach, "with --check: the Mach numbers (default: 5 of the boundary's points)");
  sub["march"]->add_option("--margin", o.margin, "with --check: responses at (1 -+ MARGIN) Ubar of the boundary (default 0.05)");
  sub["spectrum"]->add_option("--ubar", o.ubar, "reduced velocity Ubar")->required();
  sub["spectrum"]->add_option("--count", o.count, "eigenvalues to report (default 10)");
  sub["spectrum"]->add_option("--shift", o.shift, "grids over 6000 unknowns: eigenvalues nearest i*SHIFT (default hopf.omega_start)");
  sub["vg"]->add_option("--ubar", o.ubar_range, "LO:HI:N: N reduced velocities from LO to HI")->required();
  sub["vg"]->add_option("--modes", o.modes, "modes to follow (default 2: the plunge- and pitch-like modes)");
  sub["export"]->add_option("--ubar", o.ubar, "reduced velocity Ubar (default: the converged Hopf point)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return comm.root() ? app.exit(e) : 0;
  } catch (const CLI::CallForAllHelp& e) {
    return comm.root() ? app.exit(e) : 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return comm.root() ? app.exit(e) : 0;  // --version
    if (comm.root()) std::cerr << "hopf: " << e.what() << " (hopf --help lists the commands and options)\n";
    return 2;
  }
  if (keys->parsed()) {  // the case-file keys (docs/case_keys.md)
    if (comm.root()) std::cout << hopf::case_keys_markdown();
    return 0;
  }
  for (const Command& c : kCommands)
    if (sub[c.name]->parsed()) o.command = c.name;
  if (o.out.empty())
    o.out = "out/" + std::filesystem::path(o.case_path).stem().string() + "_" + o.command;
  const std::string ranks = comm.size() > 1 ? "mpirun -n " + std::to_string(comm.size()) + " " : "";
  o.command_line = ranks + hopf::shell_command(argc, argv);
  o.restart_line = ranks + restart_command(argc, argv);
  hopf::set_interrupt_note("nothing was written; run it again: " + o.command_line);
  for (const Command& c : kCommands)
    if (o.command == c.name && c.issue) {
      if (comm.root())
        std::cerr << "hopf " << c.name << ": not built yet; it arrives with " << c.issue
                  << ". Available now: hopf mesh, steady, static, point, sweep, trace, march, spectrum, vg, export.\n";
      return 3;
    }
  try {
    if (o.command == "mesh") return hopf::run_mesh(o, comm);
    if (o.command == "steady") return hopf::run_steady(o, comm);
    if (o.command == "point") return hopf::run_point(o, comm);
    if (o.command == "spectrum") return hopf::run_spectrum(o, comm);
    if (o.command == "static") return hopf::run_static(o, comm);
    if (o.command == "export") return hopf::run_export(o, comm);
    if (o.command == "sweep") return o.levels ? hopf::run_sweep_levels(o, comm) : hopf::run_sweep(o, comm);
    if (o.command == "trace") return hopf::run_trace(o, comm);
    if (o.command == "march") return hopf::run_march(o, comm);
    if (o.command == "vg") return hopf::run_vg(o, comm);
  } catch (const hopf::Error& e) {
    return hopf::fail(comm, o.command, e.what(), hopf::exit_code(e.kind()));
  } catch (const std::exception& e) {
    return hopf::fail(comm, o.command, std::string("internal error: ") + e.what(), hopf::exit_code(hopf::ErrorKind::internal));
  }
  return 3;
}
