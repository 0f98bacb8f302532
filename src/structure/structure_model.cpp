#include "src/structure/structure_model.hpp"

#include <cmath>

namespace hopf {

Eigen::Matrix4d StructureModel::mass() const {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M(1, 3) = 0.5 * p_.x_alpha;
  M(3, 1) = p_.x_alpha;
  M(3, 3) = 0.5 * p_.r_alpha * p_.r_alpha;
  return M;
}

Eigen::Matrix4d StructureModel::stiffness(double ubar) const {
  Eigen::Matrix4d K = Eigen::Matrix4d::Zero();
  K(0, 1) = -1.0;
  K(1, 0) = std::pow(2.0 * p_.omega_r / ubar, 2);
  K(2, 3) = -1.0;
  K(3, 2) = 2.0 * p_.r_alpha * p_.r_alpha / (ubar * ubar);
  return K;
}

Eigen::Matrix4d StructureModel::dstiffness_dubar(double ubar) const {
  Eigen::Matrix4d D = Eigen::Matrix4d::Zero();
  D(1, 0) = -2.0 * std::pow(2.0 * p_.omega_r, 2) / (ubar * ubar * ubar);
  D(3, 2) = -4.0 * p_.r_alpha * p_.r_alpha / (ubar * ubar * ubar);
  return D;
}

Eigen::Vector4d StructureModel::residual(const Eigen::Vector4d& ws, double CL, double CM, double ubar) const {
  Eigen::Vector4d f(0.0, 2.0 * CL / (p_.mu_s * M_PI), 0.0, 4.0 * CM / (p_.mu_s * M_PI));
  const Eigen::Matrix4d K = stiffness(ubar);
  if (p_.k_alpha3 != 0) f[3] -= K(3, 2) * p_.k_alpha3 * std::pow(ws[kAlpha], 3);  // the cubic spring moment
  return mass().lu().solve(f - K * ws);
}

Eigen::Matrix4d StructureModel::A_ss_structural(double ubar) const { return -mass().lu().solve(stiffness(ubar)); }

Eigen::Matrix4d StructureModel::A_ss_structural(double ubar, const Eigen::Vector4d& ws) const {
  Eigen::Matrix4d K = stiffness(ubar);
  K(3, 2) *= 1.0 + 3.0 * p_.k_alpha3 * ws[kAlpha] * ws[kAlpha];  // d/d alpha (alpha + k alpha^3)
  return -mass().lu().solve(K);
}

Eigen::Matrix4d StructureModel::A_mu(double ubar) const { return -mass().lu().solve(dstiffness_dubar(ubar)); }

Eigen::Matrix4d StructureModel::A_mu(double ubar, const Eigen::Vector4d& ws) const {
  Eigen::Matrix4d D = dstiffness_dubar(ubar);
  D(3, 2) *= 1.0 + 3.0 * p_.k_alpha3 * ws[kAlpha] * ws[kAlpha];
  return -mass().lu().solve(D);
}

Eigen::Vector4d StructureModel::dR_dubar(const Eigen::Vector4d& ws, double ubar) const {
  Eigen::Vector4d s = ws;
  s[kAlpha] += p_.k_alpha3 * std::pow(ws[kAlpha], 3);
  return -mass().lu().solve(dstiffness_dubar(ubar) * s);
}

Eigen::Vector4d StructureModel::dR_dCL() const {
  return mass().lu().solve(Eigen::Vector4d(0.0, 2.0 / (p_.mu_s * M_PI), 0.0, 0.0));
}

Eigen::Vector4d StructureModel::dR_dCM() const {
  return mass().lu().solve(Eigen::Vector4d(0.0, 0.0, 0.0, 4.0 / (p_.mu_s * M_PI)));
}

}  // namespace hopf
