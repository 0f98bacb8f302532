#pragma once
// The hopf subcommands (DESIGN.md s10): each parses its options into a case, calls the flutter library
// (src/flutter) and writes the results. Each takes the parsed options and returns the exit code.
#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "io/case_file.hpp"
#include "io/checkpoint.hpp"
#include "mpi/comm.hpp"

namespace hopf {

struct Options {
  std::string command, case_path, out;
  std::optional<std::string> level, mach_list;
  std::optional<double> mach, alpha_deg, ubar, shift, dt, period_omega;
  std::optional<int> cycles, count;
  std::optional<std::string> bracket, check, check_mach, ubar_range, vg, levels;
  std::optional<int> modes;
  std::optional<double> margin;
  std::optional<double> from, to;  // hopf trace
  bool restart = false, overwrite = false, lyapunov = false;
  std::string command_line;  // as typed (io/run_guard.hpp: the lock's holder line, the interrupt note)
  std::string restart_line;  // the command that continues it: --restart in place of --overwrite
};

// Reads the case file and applies the command-line overrides, each checked as its case-file key is
// (the error names the option); throws hopf::Error.
Case load_case(const Options& o);

// On rank 0: prepare_output_dir (o.out's lock, o.overwrite), then the holder's line (hold_output_dir);
// the outcome agreed by every rank: throws the error on all of them (the message on rank 0) when it
// fails. The interrupt note then says the folder holds nothing of this run yet. Collective.
void prepare_output(const Options& o, const Comm& comm, bool overwrite_ok = false);

// The interrupt note once `kept` (e.g. "checkpoint.h5 keeps 4 points") is in o.out: how to go on.
void note_kept(const Options& o, const std::string& kept);

// Runs work on rank 0; an exception there is thrown as hopf::Error on every rank (the text on rank 0).
// For files rank 0 writes between collective steps: no rank is left waiting when a write fails.
void on_root(const Comm& comm, const std::function<void()>& work);

int run_mesh(const Options& o, const Comm& comm);
int run_steady(const Options& o, const Comm& comm);
int run_point(const Options& o, const Comm& comm);
int run_spectrum(const Options& o, const Comm& comm);
int run_static(const Options& o, const Comm& comm);
int run_export(const Options& o, const Comm& comm);
int run_sweep(const Options& o, const Comm& comm);
int run_sweep_levels(const Options& o, const Comm& comm);  // hopf sweep --levels
int run_march(const Options& o, const Comm& comm);
int run_vg(const Options& o, const Comm& comm);
int run_check(const Options& o, const Comm& comm, const Case& c);  // hopf march --check
int run_trace(const Options& o, const Comm& comm);

// The checkpoint at path, refused (hopf::Error naming the key) when it was made with other settings.
Checkpoint resume_checkpoint(const std::string& path, const std::map<std::string, std::string>& settings);

}  // namespace hopf
