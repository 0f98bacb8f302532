#pragma once
// The pitch-plunge section, eq. (8) exactly as printed (DESIGN.md s1):
//   M dw_s/dt = f(C_l, C_m) - K(Ubar) w_s,   w_s = [h, hdot, alpha, alphadot],
//   M = [[1,0,0,0], [0,1,0,x_a/2], [0,0,1,0], [0,x_a,0,r_a^2/2]],
//   f = [0, 2 C_l / (mu_s pi), 0, 4 C_m / (mu_s pi)],
//   K = [[0,-1,0,0], [(2 w_r / Ubar)^2,0,0,0], [0,0,0,-1], [0,0,2 r_a^2 / Ubar^2,0]].
// h is plunge / c positive up, alpha nose-up, time U t / c, C_m about the elastic axis nose-up.
// With structure.k_alpha3 the pitch spring is cubic: K's (3,2) entry multiplies alpha + k_alpha3 alpha^3
// (the linearisation about alpha = 0, A_ss, is unchanged).
#include <Eigen/Dense>

#include "src/structure/structure_params.hpp"

namespace hopf {

enum StructIndex { kH = 0, kHdot = 1, kAlpha = 2, kAlphadot = 3 };

class StructureModel {
 public:
  explicit StructureModel(const StructureParams& p) : p_(p) {}
  const StructureParams& params() const { return p_; }

  Eigen::Matrix4d mass() const;
  Eigen::Matrix4d stiffness(double ubar) const;
  Eigen::Matrix4d dstiffness_dubar(double ubar) const;

  // R_s of eq. (8).
  Eigen::Vector4d residual(const Eigen::Vector4d& ws, double CL, double CM, double ubar) const;
  // dR_s/dw_s at fixed loads about w_s = 0: -M^-1 K (the structural part of A_ss).
  Eigen::Matrix4d A_ss_structural(double ubar) const;
  // The same at w_s (the cubic spring's tangent 1 + 3 k_alpha3 alpha^2): time marching's Newton matrix.
  Eigen::Matrix4d A_ss_structural(double ubar, const Eigen::Vector4d& ws) const;
  // d^2 R_s / (d Ubar d w_s) = -M^-1 dK/dUbar (eq. 22); at w_s with the cubic spring's tangent.
  Eigen::Matrix4d A_mu(double ubar) const;
  Eigen::Matrix4d A_mu(double ubar, const Eigen::Vector4d& ws) const;
  // dR_s/dUbar at w_s and fixed loads: -M^-1 dK/dUbar w_s (alpha + k_alpha3 alpha^3 in the pitch spring).
  Eigen::Vector4d dR_dubar(const Eigen::Vector4d& ws, double ubar) const;
  // dR_s/dC_l and dR_s/dC_m: M^-1 times the load columns of eq. (8).
  Eigen::Vector4d dR_dCL() const;
  Eigen::Vector4d dR_dCM() const;

 private:
  StructureParams p_;
};

}  // namespace hopf
