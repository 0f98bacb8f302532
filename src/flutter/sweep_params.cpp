#include "src/flutter/sweep_params.hpp"

#include <cmath>
#include <sstream>

#include "blocks/error.hpp"

namespace hopf {
namespace {

double number(const std::string& s, const std::string& whole) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (...) {
    used = 0;
  }
  if (used == 0 || s.find_first_not_of(" \t", used) != std::string::npos)
    throw InputError("Mach list '" + whole + "': '" + s + "' is not a number");
  if (!std::isfinite(v)) throw InputError("Mach list '" + whole + "': '" + s + "' is not a finite number");
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

}  // namespace

std::vector<double> parse_mach_list(const std::string& text) {
  if (text.find_first_not_of(" \t") == std::string::npos) throw InputError("Mach list is empty");
  std::vector<double> m;
  if (text.find(':') != std::string::npos) {
    const auto parts = split(text, ':');
    if (parts.size() != 3) throw InputError("Mach list '" + text + "': a range is first:last:step");
    const double a = number(parts[0], text), b = number(parts[1], text), h = number(parts[2], text);
    if (!(h > 0.0)) throw InputError("Mach list '" + text + "': the step must be positive");
    if (!(b >= a)) throw InputError("Mach list '" + text + "': last must not be below first");
    const int n = int(std::floor((b - a) / h + 1e-9));
    if (n > 10000) throw InputError("Mach list '" + text + "': more than 10000 points");
    for (int k = 0; k <= n; ++k) m.push_back(std::round((a + k * h) * 1e12) / 1e12);
  } else {
    for (const std::string& p : split(text, ',')) m.push_back(number(p, text));
  }
  check_mach_list(m);
  return m;
}

void check_mach_list(const std::vector<double>& mach) {
  if (mach.empty()) throw InputError("Mach list is empty");
  for (size_t k = 0; k < mach.size(); ++k) {
    if (!(mach[k] > 0.0 && mach[k] < 1.0)) {
      std::ostringstream s;
      s << "Mach list: " << mach[k] << " is outside (0, 1)";
      throw InputError(s.str());
    }
    if (k > 0 && !(mach[k] > mach[k - 1])) {
      std::ostringstream s;
      s << "Mach list: must increase, but " << mach[k] << " follows " << mach[k - 1];
      throw InputError(s.str());
    }
  }
}

void check(const SweepParams& p) {
  check_mach_list(p.mach);
  check_keys(p, "sweep");
}

}  // namespace hopf
