#pragma once
// The coupled Euler / pitch-plunge system dw/dt = R(w, Ubar), w = [w_f, w_s] (eq. 11-13), linearised
// about an equilibrium (w_f0, w_s0) for the Hopf solver (eq. 21, 22, 28): the symmetric one of the paper
// (w_s0 = 0, the grid at rest) or a statically deflected one (w_s0 = [h0, 0, alpha0, 0], the grid moved
// by eq. 9, the loads about the displaced elastic axis):
//   A_ff: exact (Dual<1> products, or central differences eq. 23); Abar_ff: modified order;
//   A_fs: dR_f/dw_s at fixed w_f (4 dense columns): exact, the rigid motion's rates of the face normals
//         and speeds (eq. 9-10) through the dual-number face kernel (the paper: central differences, whose
//         round-off, about 1e-7 relative, changes with every rebuild and stalled the general system);
//   A_sf: exact, from the wall pressures' dependence on the two wall-adjacent cells;
//   A_ss: -M^-1 K(Ubar) of eq. (8) plus the loads' dependence on the grid position at fixed w_f
//         (central differences); A_mu = -M^-1 dK/dUbar (eq. 22).
// Rank 0 owns the structural unknowns (the border).
#include <string>

#include "src/hopf/hopf_params.hpp"
#include "src/hopf/problem.hpp"
#include "src/discretisation/euler.hpp"
#include "src/structure/structure_model.hpp"
#include "src/linalg/multilevel.hpp"

namespace hopf {

struct Triplet {
  int row, col;
  double value;
};

class AeroelasticProblem : public HopfProblem {
 public:
  // w0: the converged steady state on the grid of ws0 (at rest for ws0 = 0); alpha_inf the free-stream
  // direction (radians). Leaves E's grid at ws0, where every product below expects it.
  AeroelasticProblem(Euler& E, const StructureModel& S, const Field& w0, double alpha_inf,
                     Products products = Products::exact, const Eigen::Vector4d& ws0 = Eigen::Vector4d::Zero());

  const Comm& comm() const override { return E_.comm(); }
  int fluid_size() const override { return 4 * E_.local_cells(); }
  int border_size() const override { return 4; }
  int normalisation_index() const override { return kAlpha; }
  void apply_A(double ubar, const VectorXd& x, VectorXd& y) override;
  void apply_Amu(double ubar, const VectorXd& x, VectorXd& y) override;
  const BlockMatrix<4>& Abar_ff() const override { return Abar_; }
  const std::vector<VectorXd>& A_fs() const override { return Afs_; }
  const std::vector<VectorXd>& A_sf() const override { return Asf_; }
  Eigen::MatrixXd A_ss(double ubar) const override;
  void apply_Abar_ff(const double* xf, double* yf) const override;  // halo exchanged here
  bool has_A_ff() const override { return true; }
  void apply_A_ff(double ubar, const double* xf, double* yf) override;  // reductions only with products "fd"
  void apply_Abar_ff_pair(const double* x, double* y) const override;    // one halo exchange of 8 values a cell
  void apply_A_ff_pair(double ubar, const double* x, double* y) override;  // so too with products "exact"
  Cells cells() const override { return {&E_.layout(), &E_.cell_global(), &E_.slot_global(), &E_.volume(), &pool_}; }

  // The coupled residual R(w_f, w_s, Ubar) (for tests and time marching): R_f on the moved grid,
  // R_s of eq. (8) with the loads about the displaced elastic axis (w_s absolute, not about ws0). Leaves
  // the grid at ws0.
  void coupled_residual(Field& wf, const Eigen::Vector4d& ws, double ubar, Field& Rf, Eigen::Vector4d& Rs);
  // C_l, C_m of w_f on the grid of w_s (alpha_inf as given).
  std::pair<double, double> loads(const Field& wf, const Eigen::Vector4d& ws);

  // The exact coupled A as a dense matrix on rank 0 (global cell order, 4 per cell, structure last;
  // empty elsewhere): for eigenvalue checks on small grids. Collective.
  Eigen::MatrixXd dense_A(double ubar);
  // The same as entries (rank 0; empty elsewhere), exact A or Abar (Abar_ff with the exact coupling
  // blocks, eq. 28). Duplicates are to be summed. Collective.
  std::vector<Triplet> triplets(double ubar, bool exact);

  const StructureModel& structure() const { return S_; }
  Euler& euler() { return E_; }
  const Field& equilibrium() const { return w0_; }
  const Eigen::Vector4d& equilibrium_structure() const { return ws0_; }
  double alpha_inf() const { return alpha_inf_; }
  // dC_l / dw_f and dC_m / dw_f on this rank's cells (exact)
  const VectorXd& dCL_dwf() const { return dCl_; }
  const VectorXd& dCM_dwf() const { return dCm_; }
  // dC_l / dw_s and dC_m / dw_s at fixed w_f (the grid moved; central differences)
  const Eigen::Vector4d& dCL_dws() const { return dCl_ds_; }
  const Eigen::Vector4d& dCM_dws() const { return dCm_ds_; }

 private:
  void set_structure(const Eigen::Vector4d& ws);  // moves E_'s grid
  std::vector<std::array<double, 3>> motion_rates(int k) const;  // for Euler::geometry_jvp
  Euler& E_;
  StructureModel S_;
  Field w0_;
  double alpha_inf_;
  Eigen::Vector4d ws0_;
  Products products_;
  std::vector<Block> reference_;
  BlockMatrix<4> Abar_, Aff_;  // Aff_: the exact A_ff at w0 (products "exact")
  std::vector<VectorXd> Afs_, Asf_;
  VectorXd dCl_, dCm_;
  Eigen::Vector4d dCl_ds_, dCm_ds_;
  mutable Field buf_;   // apply_Abar_ff's ghosted copy of x
  mutable Field buf2_;  // the pair applies' (8 values a cell)
  mutable MultilevelPool<4> pool_;  // the multilevel cycles of this problem's bordered systems, kept for the next
  const double* ghosted_pair(const double* x) const;  // x (bordered layout) in buf2_, its halo exchanged
};

}  // namespace hopf
