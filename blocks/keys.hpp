#pragma once
// Parameters declared once. Each parameter struct has a function
//   template <class V> void visit_keys(Params& p, V& v)
// beside it that names every key of its case-file section once: name, member, doc, allowed range and
// flags (the default is the member's initial value). Visitors do the rest: the case reader (io/), the
// range check (check_keys, below), the echoed settings, the restart fingerprint and docs/case_keys.md's table
// of keys all come from that one list.
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "blocks/error.hpp"

namespace hopf {

// The allowed values of a number. text: the rule in words (default: "must lie in [lo, hi]").
struct Range {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  const char* text = nullptr;
  bool allows(double x) const {
    return std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  std::string rule() const {
    if (text) return text;
    std::ostringstream s;
    if (std::isinf(hi)) {
      s << "must be " << (lo_open ? "above " : "at least ") << lo;
    } else {
      s << "must lie in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    }
    return s.str();
  }
};
inline Range any_number() { return {}; }
inline Range positive(const char* text = "must be positive") {
  return {0.0, std::numeric_limits<double>::infinity(), true, false, text};
}
inline Range at_least(double lo, const char* text = nullptr) {
  return {lo, std::numeric_limits<double>::infinity(), false, false, text};
}
inline Range open(double lo, double hi, const char* text = nullptr) { return {lo, hi, true, true, text}; }
inline Range closed(double lo, double hi, const char* text = nullptr) { return {lo, hi, false, false, text}; }
inline Range half_open(double lo, double hi, const char* text = nullptr) { return {lo, hi, true, false, text}; }  // (lo, hi]

enum KeyFlag : unsigned {
  kRequired = 1,       // the case file must give it
  kNoFingerprint = 2,  // a sweep's restart need not match it (it changes neither w0 nor the Hopf point)
};

// The name of an enum class value whose names are listed in its order.
template <class E, size_t N>
const char* choice_name(E e, const char* const (&names)[N]) {
  return names[size_t(e)];
}
// "a, b, c"
template <size_t N>
std::string choice_list(const char* const (&names)[N]) {
  std::string s;
  for (size_t k = 0; k < N; ++k) s += (k ? ", " : "") + std::string(names[k]);
  return s;
}

// A visitor that does nothing: visitors derive from it and hide what they handle.
struct KeyVisitor {
  std::string section;  // the case-file section being visited
  void begin(const char* name) { section = name; }
  void real(const char*, double&, const char*, Range = {}, unsigned = 0) {}
  void integer(const char*, int&, const char*, Range = {}, unsigned = 0) {}
  void boolean(const char*, bool&, const char*, unsigned = 0) {}
  void text(const char*, std::string&, const char*, unsigned = 0) {}
  template <class E, size_t N>
  void choice(const char*, E&, const char*, const char* const (&)[N], unsigned = 0) {}
  void numbers(const char*, std::vector<double>&, const char*, unsigned = 0) {}
};

// The range check: "section.key = value: rule" as hopf::Error for the first value outside its range
// (a non-finite number never passes).
struct RangeCheck : KeyVisitor {
  template <class T>
  void test(const char* key, T x, const Range& r) {
    if (!r.allows(double(x))) {
      std::ostringstream m;
      m << section << "." << key << " = " << x << ": " << r.rule();
      throw InputError(m.str());
    }
  }
  void real(const char* key, double& x, const char*, Range r = {}, unsigned = 0) { test(key, x, r); }
  void integer(const char* key, int& x, const char*, Range r = {}, unsigned = 0) { test(key, x, r); }
};

// Range-checks every key of p (a struct with visit_keys) as section `section`.
template <class P>
void check_keys(const P& p, const char* section) {
  P copy = p;
  RangeCheck v;
  v.begin(section);
  visit_keys(copy, v);
}

}  // namespace hopf
