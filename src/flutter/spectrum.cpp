#include "src/flutter/spectrum.hpp"

#include <algorithm>
#include <cstdio>

#include <Eigen/Sparse>
#include <Spectra/GenEigsComplexShiftSolver.h>
#include <Spectra/MatOp/SparseGenComplexShiftSolve.h>

#include "blocks/error.hpp"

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

std::vector<Eigenvalue> eigen_near(CoupledModel& m, double ubar, double shift, int nev) {
  const int n = 4 * m.cells() + 4;
  const Eigen::SparseMatrix<double> A = coupled_jacobian(m, ubar);
  std::vector<double> flat;
  if (m.comm().root()) {
    Spectra::SparseGenComplexShiftSolve<double> op(A);
    nev = std::min(nev, n - 3);
    Spectra::GenEigsComplexShiftSolver<Spectra::SparseGenComplexShiftSolve<double>> eigs(op, nev, std::min(n - 1, 2 * nev + 20),
                                                                                        0.0, shift);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, 2000, 1e-12);
    if (eigs.info() == Spectra::CompInfo::Successful) {
      const Eigen::VectorXcd l = eigs.eigenvalues();
      for (int k = 0; k < l.size(); ++k)
        if (l[k].imag() >= 0) flat.insert(flat.end(), {l[k].real(), l[k].imag()});
    }
  }
  std::vector<Eigenvalue> ev = share(m.comm(), flat);
  if (ev.empty()) throw Error("shift-invert Arnoldi about " + std::to_string(shift) + " i did not converge");
  return ev;
}

double least_stable_real_part(CoupledModel& m, double ubar, double* im_out) {
  const double w_alpha = 2.0 / ubar;
  auto ev = eigen_near(m, ubar, 0.4 * w_alpha, 10);         // the plunge-like modes
  const auto pitch = eigen_near(m, ubar, w_alpha, 10);      // the pitch-like modes
  ev.insert(ev.end(), pitch.begin(), pitch.end());
  double re = -1e300, im = 0;
  for (auto [r, i] : ev)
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
