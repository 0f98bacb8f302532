#include "src/flutter/linear_theory.hpp"

#include <cmath>

namespace hopf {

Eigen::Matrix4d quasi_steady_A(const StructureModel& S, double mach, double ubar) {
  const double a = 2.0 * M_PI / std::sqrt(1.0 - mach * mach), xea = S.params().x_ea;
  const Eigen::Vector4d dCl(0.0, -a, a, 0.0);
  const Eigen::Vector4d dCm = (xea - 0.25) * dCl;
  return S.A_ss_structural(ubar) + S.dR_dCL() * dCl.transpose() + S.dR_dCM() * dCm.transpose();
}

namespace {

// largest real part of the spectrum, and the imaginary part of that eigenvalue
std::pair<double, double> leading(const StructureModel& S, double mach, double ubar) {
  Eigen::EigenSolver<Eigen::Matrix4d> es(quasi_steady_A(S, mach, ubar));
  int k = 0;
  for (int i = 1; i < 4; ++i)
    if (es.eigenvalues()[i].real() > es.eigenvalues()[k].real() ||
        (es.eigenvalues()[i].real() == es.eigenvalues()[k].real() && es.eigenvalues()[i].imag() > 0))
      k = i;
  return {es.eigenvalues()[k].real(), std::abs(es.eigenvalues()[k].imag())};
}

}  // namespace

LinearEstimate linear_flutter_estimate(const StructureModel& S, double mach) {
  LinearEstimate e;
  double lo = 0.05;
  if (leading(S, mach, lo).first >= 0) return e;
  for (double hi = lo * 1.05; hi <= 50.0; lo = hi, hi *= 1.05) {
    const auto [re, im] = leading(S, mach, hi);
    if (re < 0) continue;
    if (im == 0) return e;  // a real eigenvalue crossed (divergence), not a Hopf point
    for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (leading(S, mach, mid).first < 0 ? lo : hi) = mid;
    }
    e.found = true;
    e.ubar = 0.5 * (lo + hi);
    e.omega = leading(S, mach, e.ubar).second;
    return e;
  }
  return e;
}

}  // namespace hopf
