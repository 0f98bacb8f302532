#pragma once
// The first Lyapunov coefficient l1 of a Hopf point (Kuznetsov, Elements of Applied Bifurcation Theory,
// 3rd ed., eq. 3.20 with 5.39): for dw/dt = F(w, Ubar) with A = F_w at the equilibrium w* and Ubar*,
//   A q = i omega q,  A^T p = -i omega p,  <q, q> = 1,  <p, q> = 1   (<x, y> = x^H y),
//   l1 = Re[ <p, C(q,q,qbar)> - 2 <p, B(q, A^-1 B(q,qbar))> + <p, B(qbar, (2 i omega I - A)^-1 B(q,q))> ] / (2 omega),
// B and C the second and third derivatives of F at w*. l1 < 0: supercritical (a stable limit cycle grows
// from zero amplitude above the onset), l1 > 0: subcritical. The transversality
//   d lambda / d Ubar = <p, (dA/dUbar) q>,
// and the normal form's limit cycle |z|^2 = -Re(d lambda/d Ubar) (Ubar - Ubar*) / (omega l1), w - w* ~ 2 Re(z q),
// give the first-order amplitude of each unknown j: 2 |q_j| sqrt(|Re(d lambda/d Ubar) / (omega l1)|) sqrt(|Ubar - Ubar*|).
//
// B and C come from directional derivatives D2 F(v) = d^2/dt^2 F(w* + t v) and D3 F(v) (central
// differences of F along the real directions v, the fourth-order stencils on 5 and 7 points), and the
// polarisation identities of the symmetric forms: with q = a + i b,
//   B(q, qbar) = D2(a) + D2(b),  B(q, q) = D2(a) - D2(b) + 2 i B(a, b),  B(x, y) = [D2(x + y) - D2(x - y)] / 4,
//   C(q, q, qbar) = D3(a) + C(a,b,b) + i [C(a,a,b) + D3(b)],
//   C(a,b,b) = [D3(a+b) + D3(a-b) - 2 D3(a)] / 6,  C(a,a,b) = [D3(a+b) - D3(a-b) - 2 D3(b)] / 6.
// l1 is evaluated at the system's step h and again at 3 h: where the two differ by more than
// kLyapunovStepTolerance the residual is not smooth enough at the equilibrium for l1 to exist (a term
// like x |x|; the difference quotients then grow like 1/h) and the criticality is "undetermined".
// The linear solves and the eigenvectors use the gathered A on rank 0 (src/flutter/arnoldi).
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "mpi/comm.hpp"

namespace hopf {

// What l1 needs of a system at its Hopf point. Vectors are in a global layout held by rank 0.
class HopfNonlinearity {
 public:
  virtual ~HopfNonlinearity() = default;
  virtual const Comm& comm() const = 0;
  // A = dF/dw at (w*, Ubar*) on rank 0 (empty elsewhere); collective.
  virtual Eigen::SparseMatrix<double> jacobian() = 0;
  // The last unknowns whose columns of A may be dense (eliminated by a Schur complement in the solves).
  virtual int border() const { return 0; }
  // (dA/dUbar) x on rank 0.
  virtual Eigen::VectorXcd dA_dubar(const Eigen::VectorXcd& x) const = 0;
  // F(w* + t v) for each t (v given on rank 0; the results on rank 0). Collective.
  virtual std::vector<Eigen::VectorXd> residual_along(const Eigen::VectorXd& v, const std::vector<double>& t) = 0;
  // The difference step for directions scaled to unit max-norm (the state's own scale).
  virtual double step() const { return 1e-2; }
};

// The relative change of l1 from the step h to 3 h above which it is not reported as determined.
constexpr double kLyapunovStepTolerance = 0.05;

// "supercritical" (l1 < 0), "subcritical" (l1 > 0) or "undetermined" (the step sensitivity above the
// tolerance, or not a number).
std::string criticality_of(double l1, double step_sensitivity);

struct Lyapunov {
  double omega = 0;            // the eigenvalue's imaginary part (from A)
  double critical_real = 0;    // its real part (0 at a converged Hopf point)
  double l1 = 0;               // the first Lyapunov coefficient (Kuznetsov's scaling, <q, q> = 1)
  std::complex<double> dlambda_dubar;
  double l1_check = 0;         // l1 at three times the step
  double step = 0;             // the step h (for directions of unit max-norm)
  double step_sensitivity = 0; // |l1_check - l1| / |l1|
  // "supercritical" (l1 < 0), "subcritical", or "undetermined" (step_sensitivity > kLyapunovStepTolerance)
  std::string criticality;
  // 2 |q_j| sqrt(|Re(dlambda/dUbar) / (omega l1)|): amplitude of unknown j per sqrt(|Ubar - Ubar*|), rank 0
  Eigen::VectorXd amplitude_coefficient;
  double residual_q = 0, residual_p = 0;  // |A q - i omega q|, |A^T p + i omega p|
  // the pieces of l1, for tests: <p, C(q,q,qbar)>, -2 <p, B(q, A^-1 B(q,qbar))>, <p, B(qbar, (2 i omega - A)^-1 B(q,q))>
  std::complex<double> term_c, term_b0, term_b2;
};

// D2 F(v) = d^2/dt^2 F(w* + t v) and D3 F(v) at t = 0 by the stencils of l1 (step h for v scaled to
// unit max-norm), on rank 0 (v given there). Collective.
struct DirectionalDerivatives {
  Eigen::VectorXd d2, d3;
};
DirectionalDerivatives directional_derivatives(HopfNonlinearity& s, const Eigen::VectorXd& v, double h);

// omega_guess: the Hopf point's omega (the eigenpair nearest i omega_guess is taken). Same numbers on
// every rank except amplitude_coefficient (rank 0). Throws hopf::Error when an eigenpair or a solve fails.
// Collective.
Lyapunov first_lyapunov(HopfNonlinearity& s, double omega_guess);

}  // namespace hopf
