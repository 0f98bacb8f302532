#include "blocks/stretching.hpp"

#include <cmath>

#include "blocks/error.hpp"

namespace hopf {
namespace {

// Solves f(x) = target for increasing f on [lo, hi] by bisection.
template <class F>
double bisect(F f, double target, double lo, double hi) {
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Vinokur's function for normalised end slopes: s(xi) = u / (A + (1 - A) u).
std::vector<double> vinokur(int n, double d0, double d1) {
  const double A = std::sqrt(d1 / d0), B = 1.0 / (n * std::sqrt(d0 * d1));
  std::vector<double> s(n + 1);
  double delta = 0.0;
  if (B > 1.0 + 1e-12) delta = bisect([](double d) { return std::sinh(d) / d; }, B, 1e-9, 50.0);
  else if (B < 1.0 - 1e-12) delta = bisect([](double d) { return -std::sin(d) / d; }, -B, 1e-9, M_PI - 1e-9);
  for (int k = 0; k <= n; ++k) {
    const double xi = double(k) / n;
    double u = xi;
    if (B > 1.0 + 1e-12) u = 0.5 * (1.0 + std::tanh(delta * (xi - 0.5)) / std::tanh(0.5 * delta));
    else if (B < 1.0 - 1e-12) u = 0.5 * (1.0 + std::tan(delta * (xi - 0.5)) / std::tan(0.5 * delta));
    s[k] = u / (A + (1.0 - A) * u);
  }
  return s;
}

}  // namespace

std::vector<double> geometric_distribution(int n, double d0, double L) {
  if (n < 1 || d0 <= 0.0 || L <= 0.0) throw InternalError("geometric_distribution: needs n >= 1, d0 > 0, L > 0");
  auto length = [&](double r) {
    double sum = 0.0, d = d0;
    for (int k = 0; k < n; ++k, d *= r) sum += d;
    return sum;
  };
  const double r = bisect(length, L, 0.2, 5.0);
  std::vector<double> x(n + 1, 0.0);
  double d = d0;
  for (int k = 1; k <= n; ++k, d *= r) x[k] = x[k - 1] + d;
  for (auto& v : x) v *= L / x[n];  // remove the bisection's last round-off
  return x;
}

std::vector<double> two_sided_distribution(int n, double d0, double d1, double L) {
  if (n < 2 || d0 <= 0.0 || d1 <= 0.0 || d0 + d1 >= L) throw InputError("two_sided_distribution: bad spacings");
  double a = d0 / L, b = d1 / L;
  std::vector<double> s;
  for (int it = 0; it < 50; ++it) {  // correct the derivative-based end slopes to the discrete spacings
    s = vinokur(n, a, b);
    const double e0 = (d0 / L) / s[1], e1 = (d1 / L) / (1.0 - s[n - 1]);
    a *= e0;
    b *= e1;
    if (std::abs(e0 - 1.0) < 1e-9 && std::abs(e1 - 1.0) < 1e-9) break;
  }
  for (auto& v : s) v *= L;
  return s;
}

}  // namespace hopf
