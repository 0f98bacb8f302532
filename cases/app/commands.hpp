#pragma once
// The hopf subcommands (DESIGN.md s10). Each takes the parsed options and returns the exit code.
#include <optional>
#include <functional>
#include <string>

#include "io/case_file.hpp"
#include "mpi/comm.hpp"

namespace hopf {

struct Options {
  std::string command, case_path, out;
  std::optional<std::string> level, mach_list;
  std::optional<double> mach, alpha_deg, ubar, shift, dt;
  std::optional<int> cycles, count;
  std::optional<std::string> bracket, check, check_mach;
  std::optional<double> margin;
  bool restart = false, overwrite = false;
};

// Reads the case file and applies the command-line overrides; throws hopf::Error.
Case load_case(const Options& o);

// prepare_output_dir on rank 0 (o.out; o.overwrite), the outcome agreed by every rank: throws
// hopf::Error on all of them (the message on rank 0) when it fails. Collective.
void prepare_output(const Options& o, const Comm& comm, bool overwrite_ok = false);

// Runs work on rank 0; an exception there is thrown as hopf::Error on every rank (the text on rank 0).
// For files rank 0 writes between collective steps: no rank is left waiting when a write fails.
void on_root(const Comm& comm, const std::function<void()>& work);

int run_mesh(const Options& o, const Comm& comm);
int run_steady(const Options& o, const Comm& comm);
int run_point(const Options& o, const Comm& comm);
int run_spectrum(const Options& o, const Comm& comm);
int run_export(const Options& o, const Comm& comm);
int run_sweep(const Options& o, const Comm& comm);
int run_march(const Options& o, const Comm& comm);

}  // namespace hopf
