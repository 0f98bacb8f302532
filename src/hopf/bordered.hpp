#pragma once
// The distributed bordered linear systems of the Hopf method.
//  - Hopf Newton step, left-hand side (27) (or (20) with the exact A):
//      [ Abar      w I      Abar_mu P1   P2 ] [dP1]   [r1]
//      [ -w I      Abar     Abar_mu P2  -P1 ] [dP2] = [r2]
//      [ S^T       0        0            0  ] [dmu]   [r3]
//      [ 0         S^T      0            0  ] [dw ]   [r4]
//  - inverse power iteration (29): [Abar  w I; -w I  Abar] [P1; P2] = [x1; x2].
// Unknown layout (this rank): per fluid cell the real and imaginary parts interleaved (8 values:
// dP1 then dP2 of the cell), then on rank 0 the border: dP1_s, dP2_s (n_s each), then dmu, dw.
// The Krylov method runs on the whole bordered operator. The preconditioner is block ILU(0) of the
// 8x8 fluid matrix [[Abar_ij, w I d_ij], [-w I d_ij, Abar_ij]] with the border eliminated by a Schur
// complement S = C_bb - C_bf ILU^-1 C_fb (a small dense matrix, formed once, factorised on every rank):
// apply = local ILU solves + one reduction (C_bf z_f and rank 0's r_b together) + the dense solve on every
// rank. The operator apply makes one reduction (the border from rank 0 and the structural rows' fluid
// sums together); applied to the preconditioner's output (apply_preconditioned, TFQMR's A M^-1) none:
// the border is the Schur solve's and C_bf z_f = C_bf z_f' - (C_bf ILU^-1 C_fb) z_b is known from it.
#include <Eigen/Dense>

#include "src/hopf/problem.hpp"
#include "src/linalg/bilu0.hpp"
#include "src/linalg/krylov.hpp"
#include "src/linalg/multilevel.hpp"

#include <memory>

namespace hopf {

struct BorderedOptions {
  bool with_parameters = true;  // false: the inverse power system, no mu, w unknowns
  bool exact_A = false;         // operator with the exact A (Newton's eq. 20) instead of Abar (27)
  bool omit_upper = false;      // drop + w I (the paper's Fig. 3 experiment)
  bool omit_lower = false;      // drop - w I
  // The mu columns in place of A_mu P1, A_mu P2 (A layout; the general system's total derivative
  // A_mu P + B(P, dw0/dmu)); null: A_mu P from the problem.
  const VectorXd* mu_column1 = nullptr;
  const VectorXd* mu_column2 = nullptr;
  // The w columns in place of P2, -P1 (A layout; the trace's corrector on a plane through (nu, mu, w):
  // its second unknown moves nu and mu as well as w); null: P2, -P1.
  const VectorXd* omega_column1 = nullptr;
  const VectorXd* omega_column2 = nullptr;
  // The preconditioner's fluid matrix from Abar - shift I instead of Abar (the operator unchanged): at
  // omega = 0 (the equilibrium's solves) BILU(0) of Abar itself can meet a singular pivot block in
  // transonic flow (light case, 1 deg, M = 0.7, coarse, rank 1 of 2).
  double preconditioner_shift = 0.0;
  // The fluid part's preconditioner: BILU(0) of C, or the multilevel cycle on C (where the problem has a grid).
  Preconditioner preconditioner = Preconditioner::bilu0;
  MultilevelParams multilevel;
};

// The shift of the omega = 0 solves' preconditioner (A's stable eigenvalues lie left of the axis).
constexpr double kEquilibriumPreconditionerShift = 0.05;

class BorderedSystem {
 public:
  // P1, P2 in A layout (used only with_parameters).
  BorderedSystem(HopfProblem& pb, double mu, double omega, const VectorXd& P1, const VectorXd& P2,
                 const BorderedOptions& opt);
  int size() const { return nf8_ + (root_ ? nb_ : 0); }
  int border() const { return nb_; }

  void apply(const VectorXd& z, VectorXd& y) const;        // the bordered operator
  // The preconditioner's size on this rank: 8x8 blocks of the fluid matrix C (those of its BILU(0)
  // factors: ILU(0) keeps C's pattern, no fill; stored as complex 4x4 blocks, as their real and imaginary parts, where C has the complex form)
  // and the dense Schur complement's order (rank 0).
  int preconditioner_blocks() const { return preconditioner_blocks_; }
  void precondition(const VectorXd& r, VectorXd& z) const;  // BILU(0) + Schur complement
  // z = M^-1 r and y = (operator) z with one reduction in all (that of the preconditioner).
  void apply_preconditioned(const VectorXd& r, VectorXd& z, VectorXd& y) const;

  // Between the interleaved layout and A-layout vectors (fluid + border on rank 0) and the parameters.
  void split(const VectorXd& z, VectorXd& P1, VectorXd& P2, double& dmu, double& dw) const;
  VectorXd join(const VectorXd& P1, const VectorXd& P2, double mu_part, double w_part) const;

 private:
  // The operator on z given its border on every rank (z_b: dP1_s, dP2_s, then dmu, dw) and the structural
  // rows' fluid sums A_sf dP1_f, A_sf dP2_f (2 n_s, over all ranks): no reduction (the fluid block's halos).
  void apply_given_border(const VectorXd& z, const double* zb, const double* sums, VectorXd& y) const;
  void fluid_block(const double* z, double* y) const;  // Abar_ff or A_ff on both halves of z's fluid part (one halo exchange)
  void border_sums(const double* zf, double* s) const;    // this rank's A_sf dP1_f, A_sf dP2_f (2 n_s)
  // z = M^-1 r; zb (nb) the border of z and sums (2 n_s) its structural rows' fluid sums, on every rank.
  void precondition(const VectorXd& r, VectorXd& z, double* zb, double* sums) const;
  VectorXd column(int k) const;                            // C_fb column k (interleaved fluid part)

  HopfProblem& pb_;
  double mu_, omega_;
  VectorXd P1_, P2_, AmuP1_, AmuP2_, W1_, W2_;  // W: the w columns
  BorderedOptions opt_;
  bool root_;
  int ns_, nf_, nf8_, nb_;
  int preconditioner_blocks_ = 0;
  BILU0<8> ilu_;                       // the fluid block's BILU(0) where it is not of complex form (omit_upper/lower)
  std::unique_ptr<ComplexFormBILU0> cilu_;  // and where it is (the usual case)
  std::shared_ptr<Multilevel<4>> ml4_;  // the multilevel preconditioner of complex form, on Abar_ff's 4x4 blocks
                                        // (the problem's pool keeps it for the next system)
  std::unique_ptr<Multilevel<8>> ml_;   // the real-form 8x8 cycle otherwise (omit_upper/lower, multilevel.complex_form false)
  void fluid_solve(const double* r, double* z) const;  // z = M^-1 r on C (BILU(0) or the cycle)
  bool split_;                         // the fluid block alone (Abar_ff, or the problem's A_ff): fused reductions
  Eigen::MatrixXd Ass_;                // A_ss(mu)
  std::vector<VectorXd> Y_;            // ILU^-1 C_fb, one per border unknown
  Eigen::MatrixXd CY_;                 // C_bf ILU^-1 C_fb (nb x nb; rows 2 n_s on are zero), every rank
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_;  // every rank
};

// z = sys^-1 rhs from z = 0: Krylov on the whole bordered operator, BILU(0) + Schur preconditioner.
KrylovResult solve_bordered(const BorderedSystem& sys, const VectorXd& rhs, VectorXd& z, const KrylovParams& kp,
                            const Comm& comm);

}  // namespace hopf
