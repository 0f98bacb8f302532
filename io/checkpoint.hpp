#pragma once
// The sweep checkpoint (DESIGN.md s7): one HDF5 file holding every finished Mach point: Mach, Ubar,
// omega, P1, P2 and the steady state in global layout (independent of the rank count), convergence
// history, and the settings the sweep depends on. Written whole after every point to a new file,
// flushed, fsync'd and renamed over the old one, so an interrupted write leaves the previous file.
#include <map>
#include <string>
#include <vector>

#include "src/flutter/sweep.hpp"
#include "src/hopf/continuation.hpp"

namespace hopf {

struct Checkpoint {
  std::map<std::string, std::string> settings;  // what a restart must match (grid, structure, ...)
  std::vector<SweepPoint> points;
  std::vector<CurveFold> folds;  // hopf trace: the folds located so far (dataset "folds", 8 numbers each)
};

void write_checkpoint(const std::string& path, const Checkpoint& c);
// Throws hopf::Error naming the file for a missing, truncated or corrupt checkpoint.
Checkpoint read_checkpoint(const std::string& path);

}  // namespace hopf
