#include "src/flutter/aeroelastic.hpp"

#include <cmath>

#include "src/physics/dual.hpp"
#include "src/discretisation/loads.hpp"
#include "src/structure/grid_motion.hpp"

namespace hopf {

AeroelasticProblem::AeroelasticProblem(Euler& E, const StructureModel& S, const Field& w0, double alpha_inf,
                                       Products products, const Eigen::Vector4d& ws0)
    : E_(E), S_(S), w0_(w0), alpha_inf_(alpha_inf), ws0_(ws0), products_(products), reference_(E.layout().blocks()),
      Abar_(E.pattern_modified()), buf_(E.make_field()), buf2_(E.layout(), E.comm(), 8) {
  const int nf = fluid_size();
  set_structure(ws0_);
  E_.fill_halo(w0_);
  E_.jacobian_modified(w0_, Abar_);
  // A_ff, exact: w0 does not change during a Hopf solve, so it is assembled once here and every product
  // A_ff x is a block SpMV (the dual-number product "dual" gives the same to round-off, ~20x dearer)
  if (products_ == Products::exact) {
    Aff_ = E_.pattern_exact();
    E_.fill_halo(w0_);
    E_.jacobian_exact(w0_, Aff_);
  }
  // A_fs: dR_f/dw_s at fixed w_f, exact: the face normals' and speeds' rates along each structural
  // unknown of the rigid motion (eq. 9-10) through the dual-number face kernel
  Field R = E_.make_field();
  Afs_.assign(4, VectorXd::Zero(nf));
  E_.fill_halo(w0_);
  for (int k = 0; k < 4; ++k) {
    E_.geometry_jvp(w0_, motion_rates(k), R);
    E_.gather(R, Afs_[k].data());
  }
  // the loads' dependence on the grid position at fixed w_f, exact: the wall pressures' rates (the
  // mirrored wall state sees the normal turn) and the forces' directions and moment arms
  const StructureParams& sp = S_.params();
  const double pinf = E_.config().inf[3], ax = sp.x_ea, ay = sp.y_ea + ws0_[kH];
  std::vector<double> dl(8, 0.0);
  for (int k = 0; k < 4; ++k) {
    const std::vector<std::array<double, 3>> rate = motion_rates(k);
    for (const Euler::WallFace& wf : E_.wall_faces()) {
      const Euler::Face& f = E_.faces()[wf.face];
      const auto [pw, dpw] = E_.wall_pressure_rate(wf, w0_, rate);
      const double dp = pw - pinf, sS = wf.sign * f.S;
      const double fx = -dp * sS * f.nx, fy = -dp * sS * f.ny;
      const double dfx = -(dpw * f.nx + dp * rate[wf.face][0]) * sS, dfy = -(dpw * f.ny + dp * rate[wf.face][1]) * sS;
      const double rx = f.mx - ax, ry = f.my - ay;                             // the moment arm m - a
      const double drx = k == kAlpha ? ry : 0.0, dry = k == kAlpha ? -rx : 0.0;  // its rate, J (m - a)
      dl[k] += (-dfx * std::sin(alpha_inf_) + dfy * std::cos(alpha_inf_)) / 0.5;
      dl[4 + k] += -(drx * fy + rx * dfy - dry * fx - ry * dfx) / 0.5;
    }
  }
  E_.comm().sum(dl);
  for (int k = 0; k < 4; ++k) dCl_ds_[k] = dl[k], dCm_ds_[k] = dl[4 + k];
  set_structure(ws0_);
  // A_sf: exact derivatives of C_l, C_m with respect to the two cells beside each wall face
  dCl_ = VectorXd::Zero(nf), dCm_ = VectorXd::Zero(nf);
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
    const Dual<8> cm = -((f.mx - sp.x_ea) * fy - (f.my - sp.y_ea - ws0_[kH]) * fx) / 0.5;
    for (int v = 0; v < 4; ++v) {
      dCl_[4 * wf.cell0 + v] += cl.d[v], dCl_[4 * wf.cell1 + v] += cl.d[4 + v];
      dCm_[4 * wf.cell0 + v] += cm.d[v], dCm_[4 * wf.cell1 + v] += cm.d[4 + v];
    }
  }
  const Eigen::Vector4d rl = S_.dR_dCL(), rm4 = S_.dR_dCM();
  Asf_.resize(4);
  for (int k = 0; k < 4; ++k) Asf_[k] = rl[k] * dCl_ + rm4[k] * dCm_;
}

// The rates of each face's normal and normal speed along structural unknown k at ws0 (the grid there):
// with J(x, y) = (y, -x), a pitch rate turns normals and moves midpoints m as J n and J (m - a), a = the
// displaced axis (x_ea, y_ea + h); the speed wn = v.n with v = alphadot J (m - a) + (0, hdot) (eq. 10).
std::vector<std::array<double, 3>> AeroelasticProblem::motion_rates(int k) const {
  const StructureParams& p = S_.params();
  const double ax = p.x_ea, ay = p.y_ea + ws0_[kH], hd = ws0_[kHdot], ad = ws0_[kAlphadot];
  std::vector<std::array<double, 3>> r(E_.faces().size(), {0.0, 0.0, 0.0});
  for (size_t n = 0; n < r.size(); ++n) {
    const Euler::Face& f = E_.faces()[n];
    const double rx = f.my - ay, ry = -(f.mx - ax);  // J (m - a)
    const double vx = ad * rx, vy = ad * ry + hd;    // the face's velocity
    if (k == kHdot) r[n] = {0.0, 0.0, f.ny};
    if (k == kAlphadot) r[n] = {0.0, 0.0, rx * f.nx + ry * f.ny};
    if (k == kAlpha) {  // n' = J n, m' = J (m - a), v' = alphadot J m' = alphadot (ry, -rx)
      const double dnx = f.ny, dny = -f.nx;
      r[n] = {dnx, dny, ad * ry * f.nx - ad * rx * f.ny + vx * dnx + vy * dny};
    }
    // k == kH: a translation moves nothing the residual sees (a - m and v unchanged)
  }
  return r;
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
  Eigen::Matrix4d A = S_.A_ss_structural(ubar, ws0_);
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

const double* AeroelasticProblem::ghosted_pair(const double* x) const {
  const auto& slot = E_.cell_slot();
  for (size_t c = 0; c < slot.size(); ++c)
    for (int v = 0; v < 8; ++v) buf2_.data()[slot[c] * 8 + v] = x[8 * c + v];
  exchange_halo(E_.halo(), buf2_);
  return buf2_.data();
}

void AeroelasticProblem::apply_Abar_ff_pair(const double* x, double* y) const { multiply_pair(Abar_, ghosted_pair(x), y); }

void AeroelasticProblem::apply_A_ff_pair(double ubar, const double* x, double* y) {
  if (products_ != Products::exact) return HopfProblem::apply_A_ff_pair(ubar, x, y);
  multiply_pair(Aff_, ghosted_pair(x), y);
}

void AeroelasticProblem::apply_A_ff(double /*ubar*/, const double* xf, double* yf) {
  const int nf = fluid_size();
  const Comm& comm = E_.comm();
  Field v = E_.make_field(), Av = E_.make_field();
  E_.scatter(xf, v);
  if (products_ == Products::fd) {  // eq. (23): central differences of the residual
    Field wp = w0_, wm = w0_;
    const double xn = std::sqrt(comm.sum(VectorXd::Map(xf, nf).squaredNorm())),
                 wn = std::sqrt(comm.sum(VectorXd::Map(w0_.data(), w0_.slots() * 4).squaredNorm()));
    const double h = xn > 0 ? 1e-7 * wn / xn : 0.0;
    if (h <= 0) {
      std::fill(yf, yf + nf, 0.0);
      return;
    }
    VectorXd a(nf), b(nf);
    exchange_halo(E_.halo(), v);
    for (size_t s = 0; s < v.slots() * 4; ++s) wp.data()[s] += h * v.data()[s], wm.data()[s] -= h * v.data()[s];
    E_.fill_halo(wp);
    E_.residual(wp, Av);
    E_.gather(Av, a.data());
    E_.fill_halo(wm);
    E_.residual(wm, Av);
    E_.gather(Av, b.data());
    VectorXd::Map(yf, nf) = (a - b) / (2 * h);
  } else if (products_ == Products::exact) {
    exchange_halo(E_.halo(), v);
    multiply(Aff_, v.data(), yf);
  } else {  // "dual": matrix-free, one dual-number residual evaluation
    E_.fill_halo(w0_);
    E_.fill_halo(v);
    E_.jvp(w0_, v, Av);
    E_.gather(Av, yf);
  }
}

void AeroelasticProblem::apply_A(double ubar, const VectorXd& x, VectorXd& y) {
  const int nf = fluid_size();
  const Comm& comm = E_.comm();
  std::vector<double> xs(4, 0.0);
  if (comm.root())
    for (int k = 0; k < 4; ++k) xs[k] = x[nf + k];
  comm.broadcast(xs);
  VectorXd yf(nf);
  apply_A_ff(ubar, x.data(), yf.data());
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
  if (E_.comm().root()) y.tail(4) = S_.A_mu(ubar, ws0_) * x.tail(4);
}

void AeroelasticProblem::coupled_residual(Field& wf, const Eigen::Vector4d& ws, double ubar, Field& Rf,
                                          Eigen::Vector4d& Rs) {
  set_structure(ws);
  E_.fill_halo(wf);
  E_.residual(wf, Rf);
  const Loads L = compute_loads(E_, wf, alpha_inf_, S_.params().x_ea, S_.params().y_ea + ws[kH]);
  Rs = S_.residual(ws, L.CL, L.CM, ubar);
  set_structure(ws0_);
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
