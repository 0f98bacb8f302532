#include "io/case_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <filesystem>
#include <iterator>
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
    throw InputError("case file '" + file_ + "': " + key + ": " + what);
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

  // the visitor of visit_case (blocks/keys.hpp)
  std::string section;
  void begin(const char* name) { section = name; }
  void real(const char* key, double& x, const char*, Range = {}, unsigned flags = 0) { get(section, key, x, flags & kRequired); }
  void integer(const char* key, int& x, const char*, Range = {}, unsigned = 0) { get(section, key, x); }
  void boolean(const char* key, bool& x, const char*, unsigned = 0) { get(section, key, x); }
  void text(const char* key, std::string& x, const char*, unsigned = 0) { get(section, key, x); }
  template <class E, size_t N>
  void choice(const char* key, E& x, const char*, const char* const (&names)[N], unsigned = 0) {
    std::string name;
    const toml::node* n = find(section, key, false);
    if (!n) return;
    if (auto b = n->value_exact<bool>(); b && std::find(std::begin(names), std::end(names), std::string(*b ? "true" : "false")) != std::end(names))
      name = *b ? "true" : "false";  // a choice among "true", "false", ... takes the booleans too (hopf.sequenced)
    else
      get(section, key, name);
    for (size_t k = 0; k < N; ++k)
      if (name == names[k]) {
        x = E(k);
        return;
      }
    fail(section + "." + key, "unknown choice '" + name + "' (allowed: " + choice_list(names) + ")");
  }
  void numbers(const char* key, std::vector<double>& x, const char*, unsigned = 0) {
    if (find(section, key, false)) given_numbers_ = true;
    get_mach_list(section, key, x);
  }
  bool given_numbers() const { return given_numbers_; }

 private:
  bool given_numbers_ = false;
  const toml::table& root_;
  std::string file_;
  std::map<std::string, std::set<std::string>> known_;
};

}  // namespace

Case read_case(const std::string& path) {
  namespace fs = std::filesystem;
  if (!fs::exists(path)) throw InputError("case file '" + path + "': no such file");
  if (fs::is_directory(path)) throw InputError("case file '" + path + "': is a folder, not a file");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << "case file '" << path << "': line " << e.source().begin.line << ", column " << e.source().begin.column
      << ": malformed TOML: " << e.description();
    throw InputError(m.str());
  }
  Case c;
  c.path = path;
  Reader r(root, path);
  visit_case(c, r);
  if (!r.given_numbers()) c.sweep.mach = {c.flow.mach};
  r.reject_unknown();
  const fs::path dir = fs::path(path).parent_path();
  if (!c.coordinates.empty() && fs::path(c.coordinates).is_relative()) c.coordinates = (dir / c.coordinates).string();
  if (!c.plot3d.empty() && fs::path(c.plot3d).is_relative()) c.plot3d = (dir / c.plot3d).string();
  try {
    check_case(c);
  } catch (const Error& e) {
    throw InputError("case file '" + path + "': " + e.what());
  }
  return c;
}

void check_case(const Case& c) {
  level_stride(c.level);
  check_keys(c.mesh, "mesh");
  check_keys(c.partition, "mesh");
  check(c.flow);
  check(c.structure);
  check(c.solver);
  check(c.sweep);
  check(c.hopf);
  check(c.march);
  check_keys(c.trace, "trace");
  if (c.trace.min_step > c.trace.max_step)
    throw InputError("trace.min_step " + std::to_string(c.trace.min_step) + " is above trace.max_step " + std::to_string(c.trace.max_step));
}

void apply_overrides(Case& c, const Overrides& o, const std::string& where, const std::string& prefix) {
  auto fail = [&](const char* name, const std::string& value, const std::string& what) {
    throw InputError(where + prefix + name + " " + value + ": " + what);
  };
  auto apply = [&](const char* name, const std::string& value, const std::function<void()>& set) {
    set();
    try {
      check_case(c);
    } catch (const Error& e) {
      fail(name, value, e.what());
    }
  };
  auto text = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  if (o.level) apply("level", *o.level, [&] { c.level = *o.level; });
  if (o.mach) apply("mach", text(*o.mach), [&] { c.flow.mach = *o.mach; });
  if (o.alpha_deg) apply("alpha", text(*o.alpha_deg), [&] { c.flow.alpha_deg = *o.alpha_deg; });
  if (o.mach_list) {
    try {
      c.sweep.mach = parse_mach_list(*o.mach_list);
    } catch (const Error& e) {
      fail("mach", *o.mach_list, e.what());
    }
  }
  if (o.cycles) apply("cycles", std::to_string(*o.cycles), [&] { c.march.cycles = *o.cycles; });
  if (o.dt) apply("dt", text(*o.dt), [&] { c.march.dt = *o.dt; });
  if (o.period_omega) apply("omega", text(*o.period_omega), [&] { c.march.period_omega = *o.period_omega; });
}

void check_value(const std::string& name, double v, const Range& r, const std::string& where) {
  if (r.allows(v)) return;
  std::ostringstream m;
  m << where << name << " " << v << ": " << r.rule();
  throw InputError(m.str());
}

ModelParams model_params(const Case& c) { return ModelParams{c.flow, c.structure, c.solver, c.hopf}; }

std::string section_name(const Case& c) {
  if (!c.coordinates.empty()) return std::filesystem::path(c.coordinates).stem().string();
  std::string n = c.airfoil;
  for (char& ch : n) ch = char(std::toupper((unsigned char)ch));
  return n;
}

namespace {

template <class T>
std::string value_text(const T& x, int precision) {
  std::ostringstream s;
  s.precision(precision);
  s << x;
  return s.str();
}
std::string value_text(bool x, int) { return x ? "true" : "false"; }
std::string value_text(const std::string& x, int) { return "\"" + x + "\""; }
std::string value_text(const std::vector<double>& x, int precision) {
  std::string s = "[";
  for (size_t k = 0; k < x.size(); ++k) s += (k ? ", " : "") + value_text(x[k], precision);
  return s + "]";
}

// Every key's value as text, in visit order: the echo, the fingerprint and the table use it.
struct Values : KeyVisitor {
  struct Entry {
    std::string section, key, value, doc, rule;
    unsigned flags;
  };
  int precision = 10;
  std::vector<Entry> entries;
  template <class T>
  void add(const char* key, const T& x, const char* doc, const std::string& rule, unsigned flags) {
    entries.push_back({section, key, value_text(x, precision), doc, rule, flags});
  }
  void real(const char* key, double& x, const char* doc, Range r = {}, unsigned f = 0) { add(key, x, doc, r.rule(), f); }
  void integer(const char* key, int& x, const char* doc, Range r = {}, unsigned f = 0) { add(key, x, doc, r.rule(), f); }
  void boolean(const char* key, bool& x, const char* doc, unsigned f = 0) { add(key, x, doc, "true or false", f); }
  void text(const char* key, std::string& x, const char* doc, unsigned f = 0) { add(key, x, doc, "a string", f); }
  template <class E, size_t N>
  void choice(const char* key, E& x, const char* doc, const char* const (&names)[N], unsigned f = 0) {
    add(key, std::string(choice_name(x, names)), doc, "one of " + choice_list(names), f);
  }
  void numbers(const char* key, std::vector<double>& x, const char* doc, unsigned f = 0) {
    add(key, x, doc, "increasing, each in (0, 1)", f);
  }
};

std::vector<Values::Entry> values_of(const Case& c, int precision) {
  Case copy = c;
  Values v;
  v.precision = precision;
  visit_case(copy, v);
  return v.entries;
}

}  // namespace

std::string Case::echo() const {
  std::ostringstream s;
  s << "# effective settings of " << path << "\n";
  std::string section;
  for (const auto& e : values_of(*this, 10)) {
    if (e.section != section) s << "[" << (section = e.section) << "]\n";
    s << e.key << " = " << e.value << "\n";
  }
  return s.str();
}

std::map<std::string, std::string> restart_fingerprint(const Case& c) {
  std::map<std::string, std::string> f;
  for (const auto& e : values_of(c, 17))
    if (!(e.flags & kNoFingerprint)) f[e.section + "." + e.key] = e.value;
  return f;
}

std::string case_keys_markdown() {
  Case defaults;
  std::ostringstream s;
  s << "| key | default | allowed | restart | meaning |\n| --- | --- | --- | --- | --- |\n";
  for (const auto& e : values_of(defaults, 10))
    s << "| `" << e.section << "." << e.key << "` | " << ((e.flags & kRequired) ? "required" : "`" + e.value + "`") << " | "
      << e.rule << " | " << ((e.flags & kNoFingerprint) ? "free" : "match") << " | " << e.doc << " |\n";
  return s.str();
}

}  // namespace hopf
