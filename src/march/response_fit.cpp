#include "src/march/response_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>

namespace hopf {

namespace {

using cd = std::complex<double>;

// Peaks (parabola through each discrete maximum): log-amplitude slope and mean spacing.
void peak_fit(const std::vector<double>& x, double dt, double t0, size_t first, ResponseFit& f) {
  std::vector<double> tp, lp;
  for (size_t k = std::max<size_t>(first, 1); k + 1 < x.size(); ++k) {
    if (!(x[k] > x[k - 1] && x[k] >= x[k + 1] && x[k] > 0)) continue;
    const double a = x[k - 1], b = x[k], c = x[k + 1], den = a - 2 * b + c;
    const double d = den != 0 ? 0.5 * (a - c) / den : 0.0;  // offset of the vertex in steps
    tp.push_back(t0 + (double(k) + d) * dt);
    lp.push_back(std::log(b - 0.25 * (a - c) * d));
  }
  f.peaks = int(tp.size());
  if (tp.size() < 3) return;
  const double n = double(tp.size());
  double st = 0, sl = 0, stt = 0, stl = 0;
  for (size_t k = 0; k < tp.size(); ++k) st += tp[k], sl += lp[k], stt += tp[k] * tp[k], stl += tp[k] * lp[k];
  f.growth_rate_peaks = (n * stl - st * sl) / (n * stt - st * st);
  f.frequency_peaks = 2 * M_PI * (n - 1) / (tp.back() - tp.front());
}

}  // namespace

ResponseFit fit_response(const std::vector<std::vector<double>>& channels, double dt, double t0, double t_from,
                         double period) {
  ResponseFit f;
  const std::vector<double>& x = channels.front();
  const size_t first = size_t(std::max(0.0, std::ceil((t_from - t0) / dt - 1e-9)));
  f.t_from = t0 + double(first) * dt;
  f.t_to = t0 + double(x.size() - 1) * dt;
  peak_fit(x, dt, t0, first, f);
  const size_t stride = std::max<size_t>(1, size_t(std::floor(period / dt / 20.0)));
  const int nc = int(channels.size());
  std::vector<std::vector<double>> y(nc);
  for (int c = 0; c < nc; ++c) {
    double scale = 0;
    for (size_t k = first; k < x.size(); k += stride) scale = std::max(scale, std::abs(channels[c][k]));
    if (!std::isfinite(scale)) {
      f.reason = "the response is not finite";
      return f;
    }
    for (size_t k = first; k < x.size(); k += stride) y[c].push_back(scale > 0 ? channels[c][k] / scale : 0.0);
  }
  const int N = int(y[0].size()), L = N / 3;
  if (N < 24) {
    f.reason = "too few samples in the fit window (" + std::to_string(N) + ")";
    return f;
  }
  // Hankel rows [y_n ... y_{n+L}] of every channel, stacked
  Eigen::MatrixXd H(nc * (N - L), L + 1);
  for (int c = 0; c < nc; ++c)
    for (int n = 0; n < N - L; ++n)
      for (int k = 0; k <= L; ++k) H(c * (N - L) + n, k) = y[c][n + k];
  Eigen::BDCSVD<Eigen::MatrixXd> svd(H, Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  if (!(sv[0] > 0)) {
    f.reason = "the response is zero";
    return f;
  }
  int p = 0;
  while (p < std::min<int>(10, int(sv.size())) && sv[p] > 1e-6 * sv[0]) ++p;
  p = std::max(p, 2);
  f.modes = p;
  const Eigen::MatrixXd V = svd.matrixV().leftCols(p);
  const Eigen::MatrixXd V1 = V.topRows(L), V2 = V.bottomRows(L);
  const Eigen::MatrixXd P = V1.completeOrthogonalDecomposition().solve(V2);
  const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(P, false).eigenvalues();
  // amplitudes in the first channel: y_n = sum_k b_k z_k^n
  Eigen::MatrixXcd Vz(N, p);
  Eigen::VectorXcd yc(N);
  for (int n = 0; n < N; ++n) {
    yc[n] = y[0][n];
    for (int k = 0; k < p; ++k) Vz(n, k) = std::pow(z[k], n);
  }
  const Eigen::VectorXcd b = Vz.completeOrthogonalDecomposition().solve(yc);
  const double h = double(stride) * dt, nyquist = M_PI / h;
  int best = -1;
  double size = -1;
  for (int k = 0; k < p; ++k) {
    const cd s = std::log(z[k]) / h;
    if (!(s.imag() > 1e-3 * nyquist) || s.imag() > 0.9 * nyquist) continue;  // not an oscillation we resolve
    const double at_end = std::abs(b[k]) * std::pow(std::abs(z[k]), N - 1);
    if (at_end > size) size = at_end, best = k;
  }
  if (best < 0) {
    f.reason = "no oscillating mode in the response (divergence or a drift)";
    return f;
  }
  const cd s = std::log(z[best]) / h;
  f.growth_rate = s.real();
  f.frequency = s.imag();
  f.ok = true;
  f.reason = "ok";
  return f;
}

Settling settling(const std::vector<std::vector<double>>& channels, double dt, double period, double settle_tol) {
  Settling s;
  const size_t n = channels.empty() ? 0 : channels[0].size();
  const size_t per = size_t(std::lround(period / dt));
  if (channels.size() < 2 || per < 2 || n < 2 * per + 1) return s;
  auto half_range = [&](const std::vector<double>& c, size_t from, size_t to) {
    const auto [lo, hi] = std::minmax_element(c.begin() + long(from), c.begin() + long(to));
    return 0.5 * (*hi - *lo);
  };
  const double last = half_range(channels[0], n - per, n), before = half_range(channels[0], n - 2 * per, n - per);
  s.ok = before > 0;
  s.pitch_amplitude = last;
  s.plunge_amplitude = half_range(channels[1], n - per, n);
  s.change_per_cycle = before > 0 ? last / before - 1 : 0;
  s.state = std::abs(s.change_per_cycle) < settle_tol ? "settled" : s.change_per_cycle > 0 ? "growing" : "decaying";
  return s;
}

}  // namespace hopf
