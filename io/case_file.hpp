#pragma once
// Case files (TOML). Each section fills the parameter struct of the module that owns it; every key
// has a default there or is required here; unknown keys, wrong types and impossible values are
// errors naming the file and the key.
#include <map>
#include <optional>
#include <string>

#include "blocks/cmesh.hpp"
#include "blocks/partition.hpp"
#include "src/hopf/continuation.hpp"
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
  TraceParams trace;                 // [trace]: hopf trace's continuation

  std::string echo() const;  // the effective values, as TOML
};

// Every key of a case file, section by section (blocks/keys.hpp): the reader, the echo, the restart
// fingerprint and docs/case_keys.md's table all walk this one list.
template <class V>
void visit_case(Case& c, V& v) {
  v.begin("geometry");
  v.text("airfoil", c.airfoil, "NACA 4-digit section (closed trailing edge)");
  v.text("coordinates", c.coordinates, "airfoil coordinate file (Selig order; relative to the case file); overrides airfoil");
  v.begin("mesh");
  v.text("level", c.level, "grid level: vcoarse, coarse, medium, fine, xfine, xxfine (every 8th/4th/2nd/1st fine point; xfine twice fine, xxfine four times)");
  v.text("plot3d", c.plot3d, "a multiblock Plot3D grid (fine level) to read instead of generating the C-mesh");
  visit_keys(c.mesh, v);
  visit_keys(c.partition, v);
  v.begin("flow");
  visit_keys(c.flow, v);
  v.begin("structure");
  visit_keys(c.structure, v);
  v.begin("solver");
  visit_keys(c.solver, v);
  v.begin("sweep");
  visit_keys(c.sweep, v);
  v.begin("hopf");
  visit_keys(c.hopf, v);
  v.begin("march");
  visit_keys(c.march, v);
  v.begin("trace");
  visit_keys(c.trace, v);
}

// The keys as a Markdown table (key, default, allowed values, meaning): docs/case_keys.md's table.
std::string case_keys_markdown();

// Required keys: flow.mach, structure.mu_s. Paths in the file are relative to the file's folder.
Case read_case(const std::string& path);

// Re-checks after command-line overrides; throws naming the option.
void check_case(const Case& c);

// Values that override the case file (command-line options, Python keywords), each checked as its
// case-file key is; the error names the override as `prefix` + name (e.g. "--mach") and its value, after
// `where` (e.g. "command line: ").
struct Overrides {
  std::optional<std::string> level, mach_list;
  std::optional<double> mach, alpha_deg, dt, period_omega;
  std::optional<int> cycles;
};
void apply_overrides(Case& c, const Overrides& o, const std::string& where = "", const std::string& prefix = "");
// A run value that is no case-file key (Ubar, a shift, a count): hopf::Error unless r allows it.
void check_value(const std::string& name, double v, const Range& r, const std::string& where = "");

// What a sweep's restart must match: every setting the steady state or the Hopf point depends on.
std::map<std::string, std::string> restart_fingerprint(const Case& c);

// The parameters of the coupled model at the case's Mach number.
ModelParams model_params(const Case& c);
// The section's name for titles: "NACA0012", or the coordinate file's name.
std::string section_name(const Case& c);

}  // namespace hopf
