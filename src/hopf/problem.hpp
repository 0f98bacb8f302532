#pragma once
// What the Hopf solver needs of a problem (the LOCA way: the solver never assembles the extended
// system of eq. 16, the problem supplies the pieces). A(mu) is split into a distributed "fluid" part
// (4 unknowns per cell, on the block ranks) and a small dense "border" of n_s unknowns on rank 0 (the
// structure). Vectors in "A layout" hold this rank's fluid unknowns followed, on rank 0 only, by the
// n_s border unknowns. The problem knows its grid; the Hopf layer knows none.
#include <Eigen/Dense>
#include <stdexcept>
#include <vector>

#include "blocks/error.hpp"
#include "mpi/comm.hpp"
#include "blocks/layout.hpp"
#include "src/linalg/block_matrix.hpp"

namespace hopf {

template <int B>
class MultilevelPool;  // src/linalg/multilevel.hpp

using Eigen::VectorXd;

class HopfProblem {
 public:
  virtual ~HopfProblem() = default;
  virtual const Comm& comm() const = 0;
  virtual int fluid_size() const = 0;   // this rank's fluid unknowns (4 per cell)
  virtual int border_size() const = 0;  // n_s, the same on every rank
  virtual int normalisation_index() const = 0;  // S = unit vector on this border unknown (DESIGN.md s1)
  int a_size() const { return fluid_size() + (comm().root() ? border_size() : 0); }

  // Exact products y = A(mu) x and y = (dA/dmu) x, A layout.
  virtual void apply_A(double mu, const VectorXd& x, VectorXd& y) = 0;
  virtual void apply_Amu(double mu, const VectorXd& x, VectorXd& y) = 0;

  // The pieces of Abar (eq. 28) for the Newton left-hand side (eq. 27) and its preconditioner:
  virtual const BlockMatrix<4>& Abar_ff() const = 0;      // modified-order fluid block, this rank's rows
  virtual const std::vector<VectorXd>& A_fs() const = 0;  // n_s dense columns, this rank's fluid rows
  virtual const std::vector<VectorXd>& A_sf() const = 0;  // n_s rows, this rank's fluid columns
  virtual Eigen::MatrixXd A_ss(double mu) const = 0;      // n_s x n_s (every rank)

  // yf = Abar_ff xf on this rank's fluid unknowns (fluid_size() each); the problem exchanges whatever
  // its distribution needs (halos of a grid). Collective.
  virtual void apply_Abar_ff(const double* xf, double* yf) const = 0;

  // yf = A_ff(mu) xf, the fluid block of the exact A alone (A x = [A_ff x_f + A_fs x_s; A_sf x_f + A_ss x_s]),
  // halos exchanged as above. A problem that gives it (has_A_ff) lets the bordered solves do an
  // operator apply's border broadcast and sums in one reduction; one that does not is applied through
  // apply_A. Collective.
  virtual bool has_A_ff() const { return false; }
  virtual void apply_A_ff(double mu, const double* xf, double* yf) {
    (void)mu, (void)xf, (void)yf;
    throw InternalError("HopfProblem::apply_A_ff: not given by this problem (has_A_ff is false)");
  }

  // The same two blocks on a real-form pair, the bordered systems' layout: per fluid cell (fluid_size() / 4
  // of them) the 4 values of x1, then the 4 of x2; y likewise. A grid problem exchanges both halves in one
  // halo exchange; by default each half goes through the single apply. Collective.
  virtual void apply_Abar_ff_pair(const double* x, double* y) const {
    pair_by_halves(x, y, [&](const double* a, double* b) { apply_Abar_ff(a, b); });
  }
  virtual void apply_A_ff_pair(double mu, const double* x, double* y) {
    pair_by_halves(x, y, [&](const double* a, double* b) { apply_A_ff(mu, a, b); });
  }

  // The grid behind Abar_ff, for the multilevel preconditioner (src/linalg/multilevel.hpp): its layout,
  // the global cell id of each row and of the cell behind each column slot, the cells' volumes. A
  // problem without a grid gives none (layout null) and is preconditioned by BILU(0) alone.
  struct Cells {
    const Layout* layout = nullptr;
    const std::vector<int>* row_global = nullptr;
    const std::vector<int>* slot_global = nullptr;
    const std::vector<double>* volume = nullptr;
    MultilevelPool<4>* pool = nullptr;  // the problem's kept cycles for its bordered systems (null: none kept)
  };
  virtual Cells cells() const { return {}; }

 protected:
  // y = f(x) on each half of a pair (the default of the _pair applies)
  template <class F>
  void pair_by_halves(const double* x, double* y, F&& f) const {
    const int nf = fluid_size();
    std::vector<double> a(static_cast<size_t>(nf)), b(static_cast<size_t>(nf));
    for (int half = 0; half < 2; ++half) {
      for (int c = 0; c < nf / 4; ++c)
        for (int v = 0; v < 4; ++v) a[size_t(4 * c + v)] = x[8 * c + 4 * half + v];
      f(a.data(), b.data());
      for (int c = 0; c < nf / 4; ++c)
        for (int v = 0; v < 4; ++v) y[8 * c + 4 * half + v] = b[size_t(4 * c + v)];
    }
  }
};

// A problem whose equilibrium moves with mu (the general Hopf system of hopf_solver.hpp): the pieces
// above are those of the current linearisation, about the equilibrium w0 held here.
class EquilibriumProblem : public HopfProblem {
 public:
  virtual const VectorXd& equilibrium() const = 0;      // w0, A layout
  // Moves the linearisation to w0: A, Abar and the coupling blocks there. Collective.
  virtual void set_equilibrium(const VectorXd& w0) = 0;
  virtual void residual(double mu, VectorXd& r) = 0;    // R(w0, mu), A layout. Collective.
  virtual void apply_Rmu(double mu, VectorXd& y) = 0;   // dR/dmu at (w0, mu), A layout
  // B(x, y) = d^2 R / dw^2 [x, y] at (w0, mu): the derivative of A(w0 + e y) x at e = 0. Collective.
  virtual void second_derivative(double mu, const VectorXd& x, const VectorXd& y, VectorXd& out) = 0;
  // Re-converges the equilibrium at mu from the current one by the problem's own robust solver (Newton's
  // linear prediction of w0 can be far off where a shock moves); false where that fails. Collective.
  virtual bool settle(double /*mu*/) { return true; }

  // A second parameter nu (the aeroelastic problem's Mach number) for following the Hopf curve in the
  // (nu, mu) plane (solve_hopf_on_line, trace_hopf_curve). set_nu moves the problem to nu; the
  // linearisation follows at the next set_equilibrium (callers set both). The partial derivatives are at
  // fixed state. A problem without one (has_nu() false) is traced by nobody.
  virtual bool has_nu() const { return false; }
  virtual double nu() const { return 0.0; }
  virtual void set_nu(double /*nu*/) {}
  virtual void apply_Rnu(double mu, VectorXd& y) {  // dR/dnu at (w0, mu, nu), A layout
    (void)mu;
    y = VectorXd::Zero(a_size());
  }
  virtual void apply_Anu(double mu, const VectorXd& x, VectorXd& y) {  // (dA/dnu) x at (w0, mu, nu)
    (void)mu;
    y = VectorXd::Zero(x.size());
  }
};

}  // namespace hopf
