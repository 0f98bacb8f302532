#pragma once
// Eigenvalues of the exact coupled Jacobian A(Ubar) (eq. 21) about the steady state: every one by a
// dense solve on small grids, those nearest a shift i s by shift-invert Arnoldi (arnoldi.hpp, sparse LU of
// the gathered A on rank 0) on larger ones.
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Sparse>

#include "src/flutter/model.hpp"

namespace hopf {

using Eigenvalue = std::pair<double, double>;  // (real, imaginary part)

// The exact coupled A(ubar) in global layout (4 per cell by global cell id, then the structure) on
// rank 0; empty elsewhere. Collective.
Eigen::SparseMatrix<double> coupled_jacobian(CoupledModel& m, double ubar);

// eigen_near's pairs: |OP u - theta u| <= kEigenTolerance |theta| in the shift-inverted operator
// (OP = (A - sigma I)^-1, lambda = sigma + 1 / theta), and |A u - lambda u| <= kEigenResidual (1 + |lambda|).
constexpr double kEigenTolerance = 1e-12;
constexpr double kEigenResidual = 1e-8;

// The nev eigenvalues nearest i shift (complex shift-invert Krylov-Schur, arnoldi.hpp, about
// 1e-3 shift + i shift), those with
// imaginary part >= 0, on every rank: fewer where not all converge in 20 restarts. Throws hopf::Error
// when none does. Collective.
std::vector<Eigenvalue> eigen_near(CoupledModel& m, double ubar, double shift, int nev);

// The largest real part among the oscillating eigenvalues (imaginary part above 0.05 w_alpha,
// w_alpha = 2 / Ubar) of the ten nearest each of i 0.4, i 0.7 and i 1.0 w_alpha, and its
// imaginary part; -1e300 when there is none. Collective.
double least_stable_real_part(CoupledModel& m, double ubar, double* im = nullptr);

struct Spectrum {
  std::vector<Eigenvalue> eigenvalues;  // largest real part first, at most `count`
  std::string method;                    // "dense" or "shift-invert Arnoldi about i*S"
  int unknowns = 0;
};

// The `count` eigenvalues of A(ubar) with the largest real parts: all of them by a dense solve when
// A has at most dense_limit unknowns, else those of the 2 count + 2 nearest i shift. On rank 0 (the
// list is empty elsewhere). Collective.
Spectrum spectrum(CoupledModel& m, double ubar, int count, double shift, int dense_limit = 6000);

}  // namespace hopf
