#include "src/flutter/aeroelastic.hpp"

#include <cmath>

#include "src/physics/dual.hpp"
#include "src/discretisation/loads.hpp"
#include "src/structure/grid_motion.hpp"

namespace hopf {

AeroelasticProblem::AeroelasticProblem(Euler& E, const StructureModel& S, const Field& w0, double alpha_inf,
                                       Products products)
    : E_(E), S_(S), w0_(w0), alpha_inf_(alpha_inf), products_(products), reference_(E.layout().blocks()),
      Abar_(E.pattern_modified()), buf_(E.make_field()) {
  const int nf = fluid_size();
  E_.set_grid(GridState::at_rest(reference_));
  E_.fill_halo(w0_);
  E_.jacobian_modified(w0_, Abar_);
  // A_ff, exact: w0 does not change during a Hopf solve, so it is assembled once here and every product
  // A_ff x is a block SpMV (the dual-number product "dual" gives the same to round-off, ~20x dearer)
  if (products_ == Products::exact) {
    Aff_ = E_.pattern_exact();
    E_.fill_halo(w0_);
    E_.jacobian_exact(w0_, Aff_);
  }
  // A_fs: R_f(w_f0) with the grid moved by +-eps along each structural unknown (eq. 9-10)
  Field R = E_.make_field();
  VectorXd rp(nf), rm(nf);
  const double eps = 1e-6;
  Afs_.assign(4, VectorXd::Zero(nf));
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector4d ws = Eigen::Vector4d::Zero();
    ws[k] = eps;
    set_structure(ws);
    E_.fill_halo(w0_);
    E_.residual(w0_, R);
    E_.gather(R, rp.data());
    set_structure(-ws);
    E_.fill_halo(w0_);
    E_.residual(w0_, R);
    E_.gather(R, rm.data());
    Afs_[k] = (rp - rm) / (2 * eps);
  }
  // the loads' dependence on the grid position at fixed w_f
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector4d ws = Eigen::Vector4d::Zero();
    ws[k] = eps;
    const auto [lp, mp] = loads(w0_, ws);
    const auto [lm, mm] = loads(w0_, -ws);
    dCl_ds_[k] = (lp - lm) / (2 * eps), dCm_ds_[k] = (mp - mm) / (2 * eps);
  }
  set_structure(Eigen::Vector4d::Zero());
  // A_sf: exact derivatives of C_l, C_m with respect to the two cells beside each wall face
  dCl_ = VectorXd::Zero(nf), dCm_ = VectorXd::Zero(nf);
  const double pinf = E_.config().inf[3];
  const StructureParams& sp = S_.params();
  for (const Euler::WallFace& wf : E_.wall_faces()) {
    const Euler::Face& f = E_.faces()[wf.face];
    Cons<Dual<8>> a, b;
    for (int v = 0; v < 4; ++v) {
      a[v] = Dual<8>::seed(w0_.data()[E_.cell_slot()[wf.cell0] * 4 + v], v);
      b[v] = Dual<8>::seed(w0_.data()[E_.cell_slot()[wf.cell1] * 4 + v], 4 + v);
    }
    const Dual<8> dp = E_.wall_pressure(wf, a, b) - pinf;
    const Dual<8> fx = -dp * (wf.sign * f.nx * f.S), fy = -dp * (wf.sign * f.ny * f.S);
    const Dual<8> cl = (-fx * std::sin(alpha_inf_) + fy * std::cos(alpha_inf_)) / 0.5;
    const Dual<8> cm = -((f.mx - sp.x_ea) * fy - (f.my - sp.y_ea) * fx) / 0.5;
    for (int v = 0; v < 4; ++v) {
      dCl_[4 * wf.cell0 + v] += cl.d[v], dCl_[4 * wf.cell1 + v] += cl.d[4 + v];
      dCm_[4 * wf.cell0 + v] += cm.d[v], dCm_[4 * wf.cell1 + v] += cm.d[4 + v];
    }
  }
  const Eigen::Vector4d rl = S_.dR_dCL(), rm4 = S_.dR_dCM();
  Asf_.resize(4);
  for (int k = 0; k < 4; ++k) Asf_[k] = rl[k] * dCl_ + rm4[k] * dCm_;
}

void AeroelasticProblem::set_structure(const Eigen::Vector4d& ws) {
  const StructureParams& p = S_.params();
  E_.set_grid(moved_grid(reference_, ws, p.x_ea, p.y_ea));
}

std::pair<double, double> AeroelasticProblem::loads(const Field& wf, const Eigen::Vector4d& ws) {
  set_structure(ws);
  const Loads L = compute_loads(E_, wf, alpha_inf_, S_.params().x_ea, S_.params().y_ea + ws[kH]);
  return {L.CL, L.CM};
}

Eigen::MatrixXd AeroelasticProblem::A_ss(double ubar) const {
  Eigen::Matrix4d A = S_.A_ss_structural(ubar);
  A += S_.dR_dCL() * dCl_ds_.transpose() + S_.dR_dCM() * dCm_ds_.transpose();
  return A;
}

void AeroelasticProblem::apply_Abar_ff(const double* xf, double* yf) const {
  const auto& slot = E_.cell_slot();
  for (size_t c = 0; c < slot.size(); ++c)
    for (int v = 0; v < 4; ++v) buf_.data()[slot[c] * 4 + v] = xf[4 * c + v];
  exchange_halo(E_.halo(), buf_);
  multiply(Abar_, buf_.data(), yf);
}

void AeroelasticProblem::apply_A(double ubar, const VectorXd& x, VectorXd& y) {
  const int nf = fluid_size();
  const Comm& comm = E_.comm();
  std::vector<double> xs(4, 0.0);
  if (comm.root())
    for (int k = 0; k < 4; ++k) xs[k] = x[nf + k];
  comm.broadcast(xs);
  // A_ff x_f
  Field v = E_.make_field(), Av = E_.make_field();
  E_.scatter(x.data(), v);
  VectorXd yf(nf);
  if (products_ == Products::fd) {  // eq. (23): central differences of the residual
    Field wp = w0_, wm = w0_;
    const double xn = std::sqrt(comm.sum(x.head(nf).squaredNorm())), wn = std::sqrt(comm.sum(VectorXd::Map(w0_.data(), w0_.slots() * 4).squaredNorm()));
    const double h = xn > 0 ? 1e-7 * wn / xn : 0.0;
    VectorXd a(nf), b(nf);
    if (h > 0) {
      exchange_halo(E_.halo(), v);
      for (size_t s = 0; s < v.slots() * 4; ++s) wp.data()[s] += h * v.data()[s], wm.data()[s] -= h * v.data()[s];
      E_.fill_halo(wp);
      E_.residual(wp, Av);
      E_.gather(Av, a.data());
      E_.fill_halo(wm);
      E_.residual(wm, Av);
      E_.gather(Av, b.data());
      yf = (a - b) / (2 * h);
    } else yf.setZero();
  } else if (products_ == Products::exact) {
    exchange_halo(E_.halo(), v);
    multiply(Aff_, v.data(), yf.data());
  } else {  // "dual": matrix-free, one dual-number residual evaluation
    E_.fill_halo(w0_);
    E_.fill_halo(v);
    E_.jvp(w0_, v, Av);
    E_.gather(Av, yf.data());
  }
  for (int k = 0; k < 4; ++k) yf += xs[k] * Afs_[k];  // + A_fs x_s
  // structural rows: A_sf x_f (summed over ranks) + A_ss x_s
  std::vector<double> lc = {dCl_.dot(x.head(nf)), dCm_.dot(x.head(nf))};
  comm.sum(lc);
  y.resize(x.size());
  y.head(nf) = yf;
  if (comm.root())
    y.tail(4) = S_.dR_dCL() * lc[0] + S_.dR_dCM() * lc[1] + A_ss(ubar) * Eigen::Map<Eigen::Vector4d>(xs.data());
}

void AeroelasticProblem::apply_Amu(double ubar, const VectorXd& x, VectorXd& y) {
  y = VectorXd::Zero(x.size());  // Ubar appears in the structural equations only (eq. 22)
  if (E_.comm().root()) y.tail(4) = S_.A_mu(ubar) * x.tail(4);
}

void AeroelasticProblem::coupled_residual(Field& wf, const Eigen::Vector4d& ws, double ubar, Field& Rf,
                                          Eigen::Vector4d& Rs) {
  set_structure(ws);
  E_.fill_halo(wf);
  E_.residual(wf, Rf);
  const Loads L = compute_loads(E_, wf, alpha_inf_, S_.params().x_ea, S_.params().y_ea + ws[kH]);
  Rs = S_.residual(ws, L.CL, L.CM, ubar);
  set_structure(Eigen::Vector4d::Zero());
}

std::vector<Triplet> AeroelasticProblem::triplets(double ubar, bool exact) {
  Euler& E = E_;
  const Comm& comm = E.comm();
  const int nc = E_.layout().cells();
  BlockMatrix<4> A = exact ? E.pattern_exact() : E.pattern_modified();
  E.fill_halo(w0_);
  if (exact) E.jacobian_exact(w0_, A);
  else A = Abar_;
  // this rank's fluid rows: A_ff, the A_fs columns, and the A_sf rows
  std::vector<double> trip;
  for (int r = 0; r < A.rows; ++r) {
    const int gr = E.cell_global()[r];
    for (int k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k) {
      const int gc = E.slot_global()[A.col_slot[k]];
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          if (A.val[k](a, b) != 0.0) trip.insert(trip.end(), {double(4 * gr + a), double(4 * gc + b), A.val[k](a, b)});
    }
    for (int a = 0; a < 4; ++a)
      for (int j = 0; j < 4; ++j) {
        if (A_fs()[j][4 * r + a] != 0.0) trip.insert(trip.end(), {double(4 * gr + a), double(4 * nc + j), A_fs()[j][4 * r + a]});
        if (A_sf()[j][4 * r + a] != 0.0) trip.insert(trip.end(), {double(4 * nc + j), double(4 * gr + a), A_sf()[j][4 * r + a]});
      }
  }
  const std::vector<double> all = comm.gather_root(trip);
  std::vector<Triplet> out;
  if (!comm.root()) return out;
  for (size_t k = 0; k < all.size(); k += 3) out.push_back({int(all[k]), int(all[k + 1]), all[k + 2]});
  const Eigen::MatrixXd ss = A_ss(ubar);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (ss(i, j) != 0.0) out.push_back({4 * nc + i, 4 * nc + j, ss(i, j)});
  return out;
}

Eigen::MatrixXd AeroelasticProblem::dense_A(double ubar) {
  const int n = 4 * E_.layout().cells() + 4;
  const std::vector<Triplet> t = triplets(ubar, true);
  Eigen::MatrixXd D;
  if (!E_.comm().root()) return D;
  D = Eigen::MatrixXd::Zero(n, n);
  for (const Triplet& e : t) D(e.row, e.col) += e.value;
  return D;
}

}  // namespace hopf
