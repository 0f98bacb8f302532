#include "src/flutter/spectrum.hpp"

#include <algorithm>
#include <cstdio>

#include <Eigen/Sparse>

#include "blocks/error.hpp"
#include "src/flutter/arnoldi.hpp"

namespace hopf {
namespace {

// (re, im) pairs computed on rank 0 to every rank. Collective.
std::vector<Eigenvalue> share(const Comm& comm, std::vector<double> flat) {
  std::vector<double> count{double(flat.size())};
  comm.broadcast(count);
  flat.resize(size_t(count[0]));
  comm.broadcast(flat);
  std::vector<Eigenvalue> ev;
  for (size_t k = 0; k + 1 < flat.size(); k += 2) ev.push_back({flat[k], flat[k + 1]});
  return ev;
}

}  // namespace

Eigen::SparseMatrix<double> coupled_jacobian(CoupledModel& m, double ubar) {
  const int n = 4 * m.cells() + 4;
  const std::vector<Triplet> t = m.problem->triplets(ubar, true);
  Eigen::SparseMatrix<double> A;
  if (!m.comm().root()) return A;
  std::vector<Eigen::Triplet<double>> et;
  et.reserve(t.size());
  for (const Triplet& e : t) et.emplace_back(e.row, e.col, e.value);
  A.resize(n, n);
  A.setFromTriplets(et.begin(), et.end());  // duplicates summed
  return A;
}

namespace {

// eigen_near with the gathered A (on rank 0). Collective.
std::vector<Eigenvalue> eigen_near(const Comm& comm, const Eigen::SparseMatrix<double>& A, double shift, int nev) {
  std::vector<double> flat;
  if (comm.root()) {  // complex shift-invert Krylov-Schur (arnoldi.hpp): i shift attracts, -i shift does not
    // sigma just right of the axis: i shift itself may be an eigenvalue (a Hopf point's i omega), where
    // A - sigma I is singular and the Krylov space collapses
    const ShiftInvert op(A, std::complex<double>(1e-3 * shift, shift), 4);
    const int krylov = std::min(int(A.rows()), 2 * nev + 20);
    for (const ComplexEigenpair& e : eigenpairs_near(A, op, nev, {}, krylov, 20, kEigenResidual, nullptr, kEigenTolerance))
      if (e.lambda.imag() >= 0) flat.insert(flat.end(), {e.lambda.real(), e.lambda.imag()});
  }
  std::vector<Eigenvalue> ev = share(comm, flat);
  if (ev.empty()) throw SolveError("shift-invert Arnoldi about " + std::to_string(shift) + " i did not converge");
  return ev;
}

}  // namespace

std::vector<Eigenvalue> eigen_near(CoupledModel& m, double ubar, double shift, int nev) {
  return eigen_near(m.comm(), coupled_jacobian(m, ubar), shift, nev);
}

double least_stable_real_part(CoupledModel& m, double ubar, double* im_out) {
  const double w_alpha = 2.0 / ubar;
  const Eigen::SparseMatrix<double> A = coupled_jacobian(m, ubar);
  double re = -1e300, im = 0;
  for (double f : {0.4, 0.7, 1.0})  // the plunge-like modes, the coupled flutter modes between, the pitch-like
    for (auto [r, i] : eigen_near(m.comm(), A, f * w_alpha, 10))
      if (i > 0.05 * w_alpha && r > re) re = r, im = i;
  if (im_out) *im_out = im;
  return re;
}

Spectrum spectrum(CoupledModel& m, double ubar, int count, double shift, int dense_limit) {
  Spectrum s;
  s.unknowns = 4 * m.cells() + 4;
  if (s.unknowns <= dense_limit) {  // small grids: every eigenvalue
    const Eigen::MatrixXd A = m.problem->dense_A(ubar);
    std::vector<double> flat;
    if (m.comm().root()) {
      std::printf("dense eigenvalues of the exact coupled A (%d x %d) at Ubar = %g ...\n", s.unknowns, s.unknowns, ubar);
      std::fflush(stdout);
      Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
      for (int k = 0; k < s.unknowns; ++k)
        if (es.eigenvalues()[k].imag() >= 0) flat.insert(flat.end(), {es.eigenvalues()[k].real(), es.eigenvalues()[k].imag()});
    }
    s.eigenvalues = share(m.comm(), flat);
    s.method = "dense";
  } else {  // larger grids: shift-invert Arnoldi about i shift
    if (m.comm().root())
      std::printf("shift-invert Arnoldi on the exact coupled A (%d unknowns) about %g i at Ubar = %g ...\n", s.unknowns, shift, ubar);
    std::fflush(stdout);
    s.eigenvalues = eigen_near(m, ubar, shift, 2 * count + 2);
    s.method = "shift-invert Arnoldi about i*" + std::to_string(shift);
  }
  std::sort(s.eigenvalues.begin(), s.eigenvalues.end(), [](auto& a, auto& b) { return a.first > b.first; });
  s.eigenvalues.resize(std::min<size_t>(s.eigenvalues.size(), count));
  return s;
}

}  // namespace hopf
