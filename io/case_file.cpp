#include "io/case_file.hpp"

#include <toml++/toml.h>

#include <cctype>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "blocks/error.hpp"

namespace hopf {
namespace {

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date or time";
  }
}

// Reads keys out of the parsed file and remembers which were read, so the rest can be reported.
class Reader {
 public:
  Reader(const toml::table& root, std::string file) : root_(root), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error("case file '" + file_ + "': " + key + ": " + what);
  }
  const toml::node* find(const std::string& sec, const std::string& key, bool required) {
    known_[sec].insert(key);
    const toml::node* n = root_.at_path(sec + "." + key).node();
    if (!n && required) fail(sec + "." + key, "required key is missing");
    return n;
  }
  void get(const std::string& sec, const std::string& key, double& v, bool required = false) {
    const toml::node* n = find(sec, key, required);
    if (!n) return;
    if (auto d = n->value_exact<double>()) v = *d;
    else if (auto i = n->value_exact<int64_t>()) v = double(*i);
    else fail(sec + "." + key, std::string("expected a number, got ") + type_name(*n));
  }
  void get(const std::string& sec, const std::string& key, int& v) {
    const toml::node* n = find(sec, key, false);
    if (!n) return;
    if (auto i = n->value_exact<int64_t>()) v = int(*i);
    else fail(sec + "." + key, std::string("expected an integer, got ") + type_name(*n));
  }
  void get(const std::string& sec, const std::string& key, bool& v) {
    const toml::node* n = find(sec, key, false);
    if (!n) return;
    if (auto b = n->value_exact<bool>()) v = *b;
    else fail(sec + "." + key, std::string("expected true or false, got ") + type_name(*n));
  }
  void get(const std::string& sec, const std::string& key, std::string& v) {
    const toml::node* n = find(sec, key, false);
    if (!n) return;
    if (auto s = n->value_exact<std::string>()) v = *s;
    else fail(sec + "." + key, std::string("expected a string, got ") + type_name(*n));
  }
  void get_mach_list(const std::string& sec, const std::string& key, std::vector<double>& v) {
    const toml::node* n = find(sec, key, false);
    if (!n) return;
    try {
      if (auto s = n->value_exact<std::string>()) v = parse_mach_list(*s);
      else if (const toml::array* a = n->as_array()) {
        v.clear();
        for (const toml::node& e : *a) {
          if (auto d = e.value<double>()) v.push_back(*d);
          else fail(sec + "." + key, "array entries must be numbers");
        }
        check_mach_list(v);
      } else fail(sec + "." + key, std::string("expected a string or an array, got ") + type_name(*n));
    } catch (const Error& e) {
      const std::string w = e.what();
      if (w.rfind("case file", 0) == 0) throw;
      fail(sec + "." + key, w);
    }
  }
  // Any section or key not asked for is an error (a misspelt key must not be silently ignored).
  void reject_unknown() const {
    for (const auto& [sec, node] : root_) {
      const std::string s(sec.str());
      auto it = known_.find(s);
      if (it == known_.end()) {
        std::string allowed;
        for (const auto& [k, _] : known_) allowed += (allowed.empty() ? "" : ", ") + k;
        fail("[" + s + "]", "unknown section (allowed: " + allowed + ")");
      }
      const toml::table* t = node.as_table();
      if (!t) fail(s, "expected a [" + s + "] table");
      for (const auto& [key, _] : *t)
        if (!it->second.count(std::string(key.str()))) {
          std::string allowed;
          for (const auto& k : it->second) allowed += (allowed.empty() ? "" : ", ") + k;
          fail(s + "." + std::string(key.str()), "unknown key (allowed in [" + s + "]: " + allowed + ")");
        }
    }
  }

 private:
  const toml::table& root_;
  std::string file_;
  std::map<std::string, std::set<std::string>> known_;
};

}  // namespace

Case read_case(const std::string& path) {
  namespace fs = std::filesystem;
  if (!fs::exists(path)) throw Error("case file '" + path + "': no such file");
  if (fs::is_directory(path)) throw Error("case file '" + path + "': is a folder, not a file");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << "case file '" << path << "': line " << e.source().begin.line << ", column " << e.source().begin.column
      << ": malformed TOML: " << e.description();
    throw Error(m.str());
  }
  Case c;
  c.path = path;
  Reader r(root, path);
  r.get("geometry", "airfoil", c.airfoil);
  r.get("geometry", "coordinates", c.coordinates);
  r.get("mesh", "level", c.level);
  r.get("mesh", "plot3d", c.plot3d);
  r.get("mesh", "points_airfoil", c.mesh.points_airfoil);
  r.get("mesh", "points_wake", c.mesh.points_wake);
  r.get("mesh", "points_normal", c.mesh.points_normal);
  r.get("mesh", "farfield_radius", c.mesh.farfield_radius);
  r.get("mesh", "wake_length", c.mesh.wake_length);
  r.get("mesh", "wall_spacing", c.mesh.wall_spacing);
  r.get("mesh", "le_spacing", c.mesh.le_spacing);
  r.get("mesh", "te_spacing", c.mesh.te_spacing);
  r.get("mesh", "subblocks_per_rank", c.partition.subblocks_per_rank);
  r.get("flow", "mach", c.flow.mach, true);
  r.get("flow", "alpha_deg", c.flow.alpha_deg);
  r.get("flow", "gamma", c.flow.gamma);
  r.get("flow", "farfield_vortex", c.flow.farfield_vortex);
  r.get("structure", "mu_s", c.structure.mu_s, true);
  r.get("structure", "r_alpha", c.structure.r_alpha);
  r.get("structure", "x_alpha", c.structure.x_alpha);
  r.get("structure", "omega_r", c.structure.omega_r);
  r.get("structure", "x_ea", c.structure.x_ea);
  r.get("structure", "y_ea", c.structure.y_ea);
  r.get("solver", "cfl_start", c.solver.cfl_start);
  r.get("solver", "cfl_max", c.solver.cfl_max);
  r.get("solver", "residual_drop", c.solver.residual_drop);
  r.get("solver", "max_steps", c.solver.max_steps);
  r.get("solver", "krylov", c.solver.krylov);
  r.get("solver", "linear_tolerance", c.solver.linear_tolerance);
  r.get("solver", "max_linear_iterations", c.solver.max_linear_iterations);
  r.get("solver", "muscl_kappa", c.solver.muscl_kappa);
  r.get("solver", "limiter_k", c.solver.limiter_k);
  r.get("solver", "first_order_steps", c.solver.first_order_steps);
  r.get("solver", "newton_krylov", c.solver.newton_krylov);
  c.sweep.mach = {c.flow.mach};
  r.get_mach_list("sweep", "mach", c.sweep.mach);
  r.get("sweep", "max_ubar_jump", c.sweep.max_ubar_jump);
  r.get("sweep", "min_mach_step", c.sweep.min_mach_step);
  r.get("sweep", "check_lowest", c.sweep.check_lowest);
  r.get("hopf", "ubar_start", c.hopf.ubar_start);
  r.get("hopf", "omega_start", c.hopf.omega_start);
  r.get("hopf", "max_iterations", c.hopf.max_iterations);
  r.get("hopf", "residual_drop", c.hopf.residual_drop);
  r.get("hopf", "relaxation", c.hopf.relaxation);
  r.get("hopf", "lhs", c.hopf.lhs);
  r.get("hopf", "products", c.hopf.products);
  r.get("hopf", "linear_tolerance", c.hopf.linear_tolerance);
  r.get("hopf", "max_linear_iterations", c.hopf.max_linear_iterations);
  r.get("hopf", "krylov", c.hopf.krylov);
  r.get("hopf", "power_iterations", c.hopf.power_iterations);
  r.get("hopf", "power_tolerance", c.hopf.power_tolerance);
  r.get("hopf", "omit_upper", c.hopf.omit_upper);
  r.get("hopf", "omit_lower", c.hopf.omit_lower);
  r.get("march", "dt", c.march.dt);
  r.get("march", "inner_drop", c.march.inner_drop);
  r.get("march", "max_inner", c.march.max_inner);
  r.get("march", "pseudo_cfl", c.march.pseudo_cfl);
  r.get("march", "linear_tolerance", c.march.linear_tolerance);
  r.get("march", "pitch_deg", c.march.pitch_deg);
  r.get("march", "cycles", c.march.cycles);
  r.get("march", "period_omega", c.march.period_omega);
  r.get("march", "fit_skip_cycles", c.march.fit_skip_cycles);
  r.get("march", "bracket_width", c.march.bracket_width);
  r.reject_unknown();
  const fs::path dir = fs::path(path).parent_path();
  if (!c.coordinates.empty() && fs::path(c.coordinates).is_relative()) c.coordinates = (dir / c.coordinates).string();
  if (!c.plot3d.empty() && fs::path(c.plot3d).is_relative()) c.plot3d = (dir / c.plot3d).string();
  try {
    check_case(c);
  } catch (const Error& e) {
    throw Error("case file '" + path + "': " + e.what());
  }
  return c;
}

void check_case(const Case& c) {
  level_stride(c.level);
  check(c.flow);
  check(c.structure);
  check(c.solver);
  check(c.sweep);
  check(c.hopf);
  check(c.march);
  if (c.partition.subblocks_per_rank < 1)
    throw Error("mesh.subblocks_per_rank = " + std::to_string(c.partition.subblocks_per_rank) + ": must be at least 1");
}

std::map<std::string, std::string> restart_fingerprint(const Case& c) {
  std::ostringstream mesh, st, fl;
  mesh.precision(15), st.precision(15), fl.precision(15);
  mesh << c.mesh.points_airfoil << " " << c.mesh.points_wake << " " << c.mesh.points_normal << " "
       << c.mesh.farfield_radius << " " << c.mesh.wake_length << " " << c.mesh.wall_spacing << " " << c.mesh.le_spacing
       << " " << c.mesh.te_spacing;
  st << "mu_s " << c.structure.mu_s << " r_alpha " << c.structure.r_alpha << " x_alpha " << c.structure.x_alpha
     << " omega_r " << c.structure.omega_r << " x_ea " << c.structure.x_ea << " y_ea " << c.structure.y_ea;
  fl << "gamma " << c.flow.gamma << " kappa " << c.solver.muscl_kappa << " limiter_k " << c.solver.limiter_k;
  return {{"level", c.level}, {"geometry", c.coordinates.empty() ? c.airfoil : c.coordinates}, {"plot3d", c.plot3d},
          {"mesh", mesh.str()}, {"structure", st.str()}, {"flow", fl.str()}};
}

ModelParams model_params(const Case& c) { return ModelParams{c.flow, c.structure, c.solver, c.hopf}; }

std::string section_name(const Case& c) {
  if (!c.coordinates.empty()) return std::filesystem::path(c.coordinates).stem().string();
  std::string n = c.airfoil;
  for (char& ch : n) ch = char(std::toupper((unsigned char)ch));
  return n;
}

std::string Case::echo() const {
  std::ostringstream s;
  s.precision(10);
  s << "# effective settings of " << path << "\n"
    << "[geometry]\nairfoil = \"" << airfoil << "\"\ncoordinates = \"" << coordinates << "\"\n"
    << "[mesh]\nlevel = \"" << level << "\"\nplot3d = \"" << plot3d << "\"\npoints_airfoil = " << mesh.points_airfoil
    << "\npoints_wake = " << mesh.points_wake << "\npoints_normal = " << mesh.points_normal
    << "\nfarfield_radius = " << mesh.farfield_radius << "\nwake_length = " << mesh.wake_length
    << "\nwall_spacing = " << mesh.wall_spacing << "\nle_spacing = " << mesh.le_spacing
    << "\nte_spacing = " << mesh.te_spacing << "\nsubblocks_per_rank = " << partition.subblocks_per_rank << "\n"
    << "[flow]\nmach = " << flow.mach << "\nalpha_deg = " << flow.alpha_deg << "\ngamma = " << flow.gamma
    << "\nfarfield_vortex = " << (flow.farfield_vortex ? "true" : "false") << "\n"
    << "[structure]\nmu_s = " << structure.mu_s << "\nr_alpha = " << structure.r_alpha
    << "\nx_alpha = " << structure.x_alpha << "\nomega_r = " << structure.omega_r << "\nx_ea = " << structure.x_ea
    << "\ny_ea = " << structure.y_ea << "\n"
    << "[solver]\ncfl_start = " << solver.cfl_start << "\ncfl_max = " << solver.cfl_max
    << "\nresidual_drop = " << solver.residual_drop << "\nmax_steps = " << solver.max_steps << "\nkrylov = \""
    << solver.krylov << "\"\nlinear_tolerance = " << solver.linear_tolerance
    << "\nmax_linear_iterations = " << solver.max_linear_iterations << "\nmuscl_kappa = " << solver.muscl_kappa
    << "\nlimiter_k = " << solver.limiter_k
    << "\nfirst_order_steps = " << solver.first_order_steps
    << "\nnewton_krylov = " << (solver.newton_krylov ? "true" : "false") << "\n"
    << "[sweep]\nmach = [";
  for (size_t k = 0; k < sweep.mach.size(); ++k) s << (k ? ", " : "") << sweep.mach[k];
  s << "]\nmax_ubar_jump = " << sweep.max_ubar_jump << "\nmin_mach_step = " << sweep.min_mach_step
    << "\ncheck_lowest = " << (sweep.check_lowest ? "true" : "false") << "\n";
  s << "[hopf]\nubar_start = " << hopf.ubar_start << "\nomega_start = " << hopf.omega_start
    << "\nmax_iterations = " << hopf.max_iterations << "\nresidual_drop = " << hopf.residual_drop
    << "\nrelaxation = " << hopf.relaxation << "\nlhs = \"" << hopf.lhs << "\"\nproducts = \"" << hopf.products
    << "\"\nlinear_tolerance = " << hopf.linear_tolerance << "\nmax_linear_iterations = " << hopf.max_linear_iterations
    << "\nkrylov = \"" << hopf.krylov << "\"\npower_iterations = " << hopf.power_iterations << "\npower_tolerance = " << hopf.power_tolerance
    << "\nomit_upper = " << (hopf.omit_upper ? "true" : "false") << "\nomit_lower = " << (hopf.omit_lower ? "true" : "false") << "\n";
  s << "[march]\ndt = " << march.dt << "\ninner_drop = " << march.inner_drop << "\nmax_inner = " << march.max_inner
    << "\npseudo_cfl = " << march.pseudo_cfl << "\nlinear_tolerance = " << march.linear_tolerance
    << "\npitch_deg = " << march.pitch_deg << "\ncycles = " << march.cycles << "\nperiod_omega = " << march.period_omega
    << "\nfit_skip_cycles = " << march.fit_skip_cycles << "\nbracket_width = " << march.bracket_width << "\n";
  return s.str();
}

}  // namespace hopf
