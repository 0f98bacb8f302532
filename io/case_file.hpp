#pragma once
// Case files (TOML). Each section fills the parameter struct of the module that owns it; every key
// has a default there or is required here; unknown keys, wrong types and impossible values are
// errors naming the file and the key.
#include <map>
#include <string>

#include "blocks/cmesh.hpp"
#include "blocks/partition.hpp"
#include "src/hopf/hopf_params.hpp"
#include "src/flutter/model.hpp"
#include "src/flutter/sweep_params.hpp"
#include "src/march/march_params.hpp"
#include "src/physics/flow_params.hpp"
#include "src/solvers/steady_params.hpp"
#include "src/structure/structure_params.hpp"

namespace hopf {

struct Case {
  std::string path;  // the case file as given
  // [geometry]
  std::string airfoil = "naca0012";  // NACA 4-digit name
  std::string coordinates;           // airfoil coordinate file (relative to the case file); overrides airfoil
  // [mesh]
  std::string level = "medium";      // vcoarse | coarse | medium | fine
  std::string plot3d;                // read this multiblock Plot3D grid (fine level) instead of generating
  MeshParams mesh;
  PartitionParams partition;
  FlowParams flow;                   // [flow]
  StructureParams structure;         // [structure]
  SteadyParams solver;               // [solver]
  SweepParams sweep;                 // [sweep]
  HopfParams hopf;                   // [hopf]
  MarchParams march;                 // [march]

  std::string echo() const;  // the effective values, as TOML
};

// Required keys: flow.mach, structure.mu_s. Paths in the file are relative to the file's folder.
Case read_case(const std::string& path);

// Re-checks after command-line overrides; throws naming the option.
void check_case(const Case& c);

// What a sweep's restart must match: every setting the steady state or the Hopf point depends on.
std::map<std::string, std::string> restart_fingerprint(const Case& c);

// The parameters of the coupled model at the case's Mach number.
ModelParams model_params(const Case& c);
// The section's name for titles: "NACA0012", or the coordinate file's name.
std::string section_name(const Case& c);

}  // namespace hopf
