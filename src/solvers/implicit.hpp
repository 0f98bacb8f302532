#pragma once
// The linear system of one implicit (pseudo-)time step, (D - A(w)) x = b on this rank's cells, with D
// diagonal per cell: D_i = 1 / dt_i for the steady solver, D_i = 1 / dtau_i + a_0 / dt for dual time
// stepping. The Krylov operator is the exact Jacobian (Newton-Krylov, SteadyParams::newton_krylov) or
// the modified-order Abar; BILU(0) of D - Abar preconditions either (paper section II), or the multilevel
// cycle on D - Abar with BILU(0) smoothing (SteadyParams::preconditioner).
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "src/linalg/krylov.hpp"
#include "src/linalg/multilevel.hpp"
#include "src/discretisation/euler.hpp"
#include "src/solvers/steady_params.hpp"

namespace hopf {

class ImplicitSystem {
 public:
  ImplicitSystem(const Euler& E, const SteadyParams& p);
  // Assembles the matrices at w (and the grid E holds), then solves from x = 0. A singular BILU(0) pivot
  // block on any rank gives x = 0 and reason "breakdown: BILU(0) pivot block singular at rank R, block B,
  // cell (i, j)" on every rank (the caller retries at a smaller time step). Collective.
  KrylovResult solve(const Euler& E, Field& w, const std::vector<double>& D, const Eigen::VectorXd& b,
                     Eigen::VectorXd& x);
  void set_tolerance(double rtol) { kp_.rtol = rtol; }

 private:
  bool newton_krylov_;
  KrylovParams kp_;
  BlockMatrix<4> M_, A_;
  Preconditioner prec_;
  MultilevelParams mlp_;
  std::unique_ptr<Agglomeration> agg_;  // made at the first multilevel solve
  std::unique_ptr<Multilevel<4>> ml_;
};

}  // namespace hopf
