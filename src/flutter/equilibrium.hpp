#pragma once
// The coupled model as a problem whose equilibrium moves with Ubar (flutter at mean incidence, the
// general Hopf system of src/hopf/hopf_solver.hpp): the equilibrium is the model's (w0, ws0), and
// set_equilibrium rebuilds the model's AeroelasticProblem about a new one (A_ff, Abar_ff, A_fs, A_sf,
// A_ss there: about one Jacobian assembly and 16 residual evaluations).
// The second derivative B(x, y) = R_ww[x, y] of the coupled residual (grid motion included) is the
// polarisation of central second differences along x and y scaled to unit max-norm,
//   B(x, y) = [R(w + h u) + R(w - h u) - R(w + h v) - R(w - h v)] / (4 h^2) |x| |y|,
//   u = x / |x| + y / |y|,  v = x / |x| - y / |y|,  h = kSecondDerivativeStep,
// second order in h (four residual evaluations). Tested against central differences of exact
// Jacobian-vector products A(w0 -+ e y) x (tests/test_aeroelastic.cpp).
#include "src/flutter/model.hpp"
#include "src/hopf/problem.hpp"

namespace hopf {

constexpr double kSecondDerivativeStep = 1e-4;  // state units (free-stream density 1), radians, chords
// The Mach derivatives' difference steps, in M and (for A_M x) along x / |x|. The residual's dependence on
// M is smooth but curves sharply (the limiter's epsilon scales with the free-stream pressure, and flat
// regions feel it): the error of A_M x is 2e-5 at M step 1e-5, 1e-3 at 1e-4, 1e-1 at 1e-3 (vcoarse,
// M 0.7, 1 deg; tests/test_general_hopf.cpp), while round-off stays below 1e-7.
constexpr double kMachStep = 1e-5;
constexpr double kMachStateStep = 1e-4;

class MovingEquilibrium : public EquilibriumProblem {
 public:
  explicit MovingEquilibrium(CoupledModel& m);
  const Comm& comm() const override { return m_.comm(); }
  int fluid_size() const override { return pb().fluid_size(); }
  int border_size() const override { return pb().border_size(); }
  int normalisation_index() const override { return pb().normalisation_index(); }
  void apply_A(double mu, const VectorXd& x, VectorXd& y) override { pb().apply_A(mu, x, y); }
  void apply_Amu(double mu, const VectorXd& x, VectorXd& y) override { pb().apply_Amu(mu, x, y); }
  const BlockMatrix<4>& Abar_ff() const override { return pb().Abar_ff(); }
  const std::vector<VectorXd>& A_fs() const override { return pb().A_fs(); }
  const std::vector<VectorXd>& A_sf() const override { return pb().A_sf(); }
  Eigen::MatrixXd A_ss(double mu) const override { return pb().A_ss(mu); }
  void apply_Abar_ff(const double* xf, double* yf) const override { pb().apply_Abar_ff(xf, yf); }
  bool has_A_ff() const override { return pb().has_A_ff(); }
  void apply_A_ff(double mu, const double* xf, double* yf) override { pb().apply_A_ff(mu, xf, yf); }
  void apply_Abar_ff_pair(const double* x, double* y) const override { pb().apply_Abar_ff_pair(x, y); }
  void apply_A_ff_pair(double mu, const double* x, double* y) override { pb().apply_A_ff_pair(mu, x, y); }
  Cells cells() const override { return pb().cells(); }

  const VectorXd& equilibrium() const override { return w0_; }
  void set_equilibrium(const VectorXd& w0) override;
  void residual(double mu, VectorXd& r) override;
  void apply_Rmu(double mu, VectorXd& y) override;
  void second_derivative(double mu, const VectorXd& x, const VectorXd& y, VectorXd& out) override;
  bool settle(double mu) override;  // solve_static at mu from the current equilibrium

  // The Mach number as the second parameter (hopf trace): the free stream (rho 1, speed 1, pressure
  // 1 / (gamma M^2)) moves with it; C_l, C_m do not at fixed state (the constant pressure's forces on the
  // closed wall cancel). R_M and (dA/dM) x by central differences of the coupled residual in M (step
  // kMachStep; along x with kMachStateStep for A_M x), second order.
  bool has_nu() const override { return true; }
  double nu() const override { return m_.params.flow.mach; }
  void set_nu(double mach) override;  // throws hopf::Error with flow.farfield_vortex (not followed in M)
  void apply_Rnu(double mu, VectorXd& y) override;
  void apply_Anu(double mu, const VectorXd& x, VectorXd& y) override;

  double rebuild_wall_s() const { return rebuild_wall_s_; }  // in set_equilibrium, all calls

 private:
  AeroelasticProblem& pb() const { return *m_.problem; }
  // R(w0 + t d) in A layout (d in A layout; the structure part moves the grid).
  VectorXd residual_at(double mu, const VectorXd& d, double t);
  VectorXd residual_at_mach(double mu, const VectorXd& d, double t, double mach);  // the same at another M
  CoupledModel& m_;
  VectorXd w0_;
  double rebuild_wall_s_ = 0;
};

}  // namespace hopf
