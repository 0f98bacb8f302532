#include "src/hopf/bordered.hpp"

#include <string>

#include "blocks/error.hpp"

namespace hopf {

BorderedSystem::BorderedSystem(HopfProblem& pb, double mu, double omega, const VectorXd& P1, const VectorXd& P2,
                               const BorderedOptions& opt)
    : pb_(pb), mu_(mu), omega_(omega), P1_(P1), P2_(P2), opt_(opt), root_(pb.comm().root()),
      ns_(pb.border_size()), nf_(pb.fluid_size()), nf8_(2 * pb.fluid_size()),
      nb_(2 * pb.border_size() + (opt.with_parameters ? 2 : 0)), split_(!opt.exact_A || pb.has_A_ff()) {
  const Comm& comm = pb.comm();
  const double wu = opt.omit_upper ? 0.0 : omega, wl = opt.omit_lower ? 0.0 : omega;
  if (opt.with_parameters && opt.mu_column1) {
    AmuP1_ = *opt.mu_column1, AmuP2_ = *opt.mu_column2;
  } else if (opt.with_parameters) {
    pb.apply_Amu(mu, P1_, AmuP1_);
    pb.apply_Amu(mu, P2_, AmuP2_);
  }
  if (opt.with_parameters && opt.omega_column1) {
    W1_ = *opt.omega_column1, W2_ = *opt.omega_column2;
  } else if (opt.with_parameters) {
    W1_ = P2_, W2_ = -P1_;
  }
  // C_ff: 8x8 blocks [[A_ij, wu I d_ij], [-wl I d_ij, A_ij]] on Abar_ff's pattern, every block dense; with
  // wu == wl the complex form A_ij - (shift + i w) I d_ij (ComplexFormBILU0: BILU(0) from Abar_ff itself)
  const BlockMatrix<4>& A = pb.Abar_ff();
  const HopfProblem::Cells cells = pb.cells();
  const bool multilevel = cells.layout && use_multilevel(opt.preconditioner, cells.layout->cells());
  preconditioner_blocks_ = A.nnz_blocks();
  // A singular pivot block may turn up on one rank only: every rank learns of it before the Schur complement's
  // collective solves below (which the others would otherwise wait in) and throws the same Error, naming the
  // first rank's row. (The factorisations' own collectives, the cycle's build and its overlap's rows, all come
  // before any pivot.)
  bool singular = false;
  int bad_row = 0;
  try {
    if (!multilevel && wu == wl) {
      cilu_ = std::make_unique<ComplexFormBILU0>();
      cilu_->factor(A, {opt.preconditioner_shift, wu});
    } else if (multilevel && wu == wl && opt.multilevel.complex_form) {  // the cycle on Abar_ff and d itself
      auto build = [&] {
        const Agglomeration agg(*cells.layout, opt.multilevel.levels);
        return std::make_shared<Multilevel<4>>(A, *cells.row_global, *cells.slot_global, *cells.volume, agg, comm, opt.multilevel);
      };
      ml4_ = cells.pool ? cells.pool->take(A, opt.multilevel, build) : build();  // the same on every rank
      ml4_->update_shifted(A, {opt.preconditioner_shift, wu});
    } else {
      BlockMatrix<8> C = A.same_pattern<8>();
      for (int r = 0; r < A.rows; ++r)
        for (int k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k) {
          BlockMatrix<8>::Block& B = C.val[k];
          B.setZero();
          B.topLeftCorner<4, 4>() = A.val[k];
          B.bottomRightCorner<4, 4>() = A.val[k];
          if (k == A.diag[r]) {
            B.topRightCorner<4, 4>().diagonal().setConstant(wu);
            B.bottomLeftCorner<4, 4>().diagonal().setConstant(-wl);
            B.diagonal().array() -= opt.preconditioner_shift;
          }
        }
      if (multilevel) {  // its levels smoothed in complex form where they have it (complex_form)
        const Agglomeration agg(*cells.layout, opt.multilevel.levels);
        ml_ = std::make_unique<Multilevel<8>>(C, *cells.row_global, *cells.slot_global, *cells.volume, agg, comm, opt.multilevel);
        ml_->update(C);
      } else {
        ilu_.factor(C);
      }
    }  // C itself is not kept: the factors and the cycle's levels hold what the solves need
  } catch (const SingularPivot& e) {
    singular = true, bad_row = e.row;
  }
  if (comm.any(singular)) {
    const std::vector<double> all = comm.gather_all({singular ? 1.0 : 0.0, double(bad_row)});
    size_t k = 0;
    while (all[2 * k] == 0.0) ++k;
    const int row = int(all[2 * k + 1]);
    throw SolveError("bordered Hopf system: BILU(0) pivot block singular on rank " + std::to_string(k) +
                (row >= 0 ? ", its local row " + std::to_string(row) : ", level " + std::to_string(-1 - row) + " of the multilevel cycle"));
  }
  // Schur complement of the border: S = C_bb - C_bf ILU^-1 C_fb, factorised on every rank
  Y_.resize(nb_);
  std::vector<double> CY(size_t(nb_) * nb_, 0.0), part(2 * ns_);
  for (int k = 0; k < nb_; ++k) {
    Y_[k].resize(nf8_);
    if (wu == wl && k >= ns_ && k < 2 * ns_) {
      // column k is i times column k - n_s (A_fs in the second half of each cell's pair), and a
      // preconditioner of complex form is complex-linear: Y_k = i Y_{k-n_s}, (u, v) -> (-v, u) per cell
      const VectorXd& y = Y_[k - ns_];
      for (int c = 0; c < nf_ / 4; ++c)
        for (int v = 0; v < 4; ++v) Y_[k][8 * c + v] = -y[8 * c + 4 + v], Y_[k][8 * c + 4 + v] = y[8 * c + v];
    } else {
      const VectorXd c = column(k);
      fluid_solve(c.data(), Y_[k].data());
    }
    border_sums(Y_[k].data(), part.data());  // the structural equations' fluid columns
    for (int j = 0; j < 2 * ns_; ++j) CY[size_t(j) * nb_ + k] = part[j];
  }
  comm.sum(CY);
  using RowMajor = Eigen::Matrix<double, -1, -1, Eigen::RowMajor>;
  CY_ = Eigen::Map<RowMajor>(CY.data(), nb_, nb_);
  Ass_ = pb.A_ss(mu);
  std::vector<double> S(size_t(nb_) * nb_, 0.0);
  if (root_) {
    Eigen::MatrixXd Cbb = Eigen::MatrixXd::Zero(nb_, nb_);
    Cbb.block(0, 0, ns_, ns_) = Ass_;
    Cbb.block(ns_, ns_, ns_, ns_) = Ass_;
    Cbb.block(0, ns_, ns_, ns_).diagonal().setConstant(wu);
    Cbb.block(ns_, 0, ns_, ns_).diagonal().setConstant(-wl);
    if (opt.with_parameters) {
      for (int i = 0; i < ns_; ++i) {
        Cbb(i, 2 * ns_) = AmuP1_[nf_ + i];
        Cbb(ns_ + i, 2 * ns_) = AmuP2_[nf_ + i];
        Cbb(i, 2 * ns_ + 1) = W1_[nf_ + i];
        Cbb(ns_ + i, 2 * ns_ + 1) = W2_[nf_ + i];
      }
      Cbb(2 * ns_, pb.normalisation_index()) = 1.0;             // S^T dP1
      Cbb(2 * ns_ + 1, ns_ + pb.normalisation_index()) = 1.0;   // S^T dP2
    }
    Eigen::Map<RowMajor>(S.data(), nb_, nb_) = Cbb - CY_;
  }
  comm.broadcast(S);
  schur_.compute(Eigen::MatrixXd(Eigen::Map<RowMajor>(S.data(), nb_, nb_)));
}

void BorderedSystem::border_sums(const double* zf, double* s) const {
  const auto& Asf = pb_.A_sf();
  for (int j = 0; j < 2 * ns_; ++j) {
    const int off = j < ns_ ? 0 : 4;
    const VectorXd& row = Asf[j % ns_];
    double a = 0.0;
    for (int c = 0; c < nf_ / 4; ++c)
      for (int v = 0; v < 4; ++v) a += row[4 * c + v] * zf[8 * c + off + v];
    s[j] = a;
  }
}

void BorderedSystem::fluid_block(const double* z, double* y) const {
  if (opt_.exact_A) pb_.apply_A_ff_pair(mu_, z, y);
  else pb_.apply_Abar_ff_pair(z, y);
}

VectorXd BorderedSystem::column(int k) const {
  VectorXd c = VectorXd::Zero(nf8_);
  const auto& Afs = pb_.A_fs();
  for (int cell = 0; cell < nf_ / 4; ++cell)
    for (int v = 0; v < 4; ++v) {
      double a = 0, b = 0;
      if (k < ns_) a = Afs[k][4 * cell + v];
      else if (k < 2 * ns_) b = Afs[k - ns_][4 * cell + v];
      else if (k == 2 * ns_) a = AmuP1_[4 * cell + v], b = AmuP2_[4 * cell + v];
      else a = W1_[4 * cell + v], b = W2_[4 * cell + v];
      c[8 * cell + v] = a, c[8 * cell + 4 + v] = b;
    }
  return c;
}

void BorderedSystem::split(const VectorXd& z, VectorXd& P1, VectorXd& P2, double& dmu, double& dw) const {
  const int na = nf_ + (root_ ? ns_ : 0);
  P1.resize(na), P2.resize(na);
  for (int c = 0; c < nf_ / 4; ++c)
    for (int v = 0; v < 4; ++v) P1[4 * c + v] = z[8 * c + v], P2[4 * c + v] = z[8 * c + 4 + v];
  std::vector<double> par(2, 0.0);
  if (root_) {
    for (int k = 0; k < ns_; ++k) P1[nf_ + k] = z[nf8_ + k], P2[nf_ + k] = z[nf8_ + ns_ + k];
    if (opt_.with_parameters) par = {z[nf8_ + 2 * ns_], z[nf8_ + 2 * ns_ + 1]};
  }
  pb_.comm().broadcast(par);
  dmu = par[0], dw = par[1];
}

VectorXd BorderedSystem::join(const VectorXd& P1, const VectorXd& P2, double mu_part, double w_part) const {
  VectorXd z(size());
  for (int c = 0; c < nf_ / 4; ++c)
    for (int v = 0; v < 4; ++v) z[8 * c + v] = P1[4 * c + v], z[8 * c + 4 + v] = P2[4 * c + v];
  if (root_) {
    for (int k = 0; k < ns_; ++k) z[nf8_ + k] = P1[nf_ + k], z[nf8_ + ns_ + k] = P2[nf_ + k];
    if (opt_.with_parameters) z[nf8_ + 2 * ns_] = mu_part, z[nf8_ + 2 * ns_ + 1] = w_part;
  }
  return z;
}

void BorderedSystem::apply(const VectorXd& z, VectorXd& y) const {
  if (split_) {  // one reduction: rank 0's border and every rank's structural sums
    std::vector<double> v(size_t(nb_ + 2 * ns_), 0.0);
    if (root_)
      for (int k = 0; k < nb_; ++k) v[k] = z[nf8_ + k];
    border_sums(z.data(), v.data() + nb_);
    pb_.comm().sum(v);
    apply_given_border(z, v.data(), v.data() + nb_, y);
    return;
  }
  VectorXd d1, d2, a1, a2;
  double dmu = 0, dw = 0;
  split(z, d1, d2, dmu, dw);
  pb_.apply_A(mu_, d1, a1);  // not split: only with the exact A of a problem without apply_A_ff
  pb_.apply_A(mu_, d2, a2);
  const double wu = opt_.omit_upper ? 0.0 : omega_, wl = opt_.omit_lower ? 0.0 : omega_;
  VectorXd y1 = a1 + wu * d2, y2 = a2 - wl * d1;  // eq. 27, first two block rows
  if (opt_.with_parameters) {
    y1 += dmu * AmuP1_ + dw * W1_;
    y2 += dmu * AmuP2_ + dw * W2_;
  }
  y = join(y1, y2, 0.0, 0.0);
  if (root_ && opt_.with_parameters) {  // S^T dP1, S^T dP2
    y[nf8_ + 2 * ns_] = d1[nf_ + pb_.normalisation_index()];
    y[nf8_ + 2 * ns_ + 1] = d2[nf_ + pb_.normalisation_index()];
  }
}

void BorderedSystem::apply_given_border(const VectorXd& z, const double* zb, const double* sums, VectorXd& y) const {
  const double wu = opt_.omit_upper ? 0.0 : omega_, wl = opt_.omit_lower ? 0.0 : omega_;
  const double dmu = opt_.with_parameters ? zb[2 * ns_] : 0.0, dw = opt_.with_parameters ? zb[2 * ns_ + 1] : 0.0;
  y.resize(size());
  fluid_block(z.data(), y.data());  // [A_ff z1; A_ff z2], interleaved per cell as z
  const auto& Afs = pb_.A_fs();
  for (int c = 0; c < nf_ / 4; ++c)
    for (int v = 0; v < 4; ++v) {
      const int i = 4 * c + v;
      double a1 = wu * z[8 * c + 4 + v], a2 = -wl * z[8 * c + v];  // eq. 27's w I
      for (int k = 0; k < ns_; ++k) a1 += zb[k] * Afs[k][i], a2 += zb[ns_ + k] * Afs[k][i];  // + A_fs x_s
      if (opt_.with_parameters) a1 += dmu * AmuP1_[i] + dw * W1_[i], a2 += dmu * AmuP2_[i] + dw * W2_[i];
      y[8 * c + v] += a1, y[8 * c + 4 + v] += a2;
    }
  if (!root_) return;
  const Eigen::Map<const VectorXd> x1(zb, ns_), x2(zb + ns_, ns_), s1(sums, ns_), s2(sums + ns_, ns_);
  VectorXd b1 = s1 + Ass_ * x1 + wu * x2, b2 = s2 + Ass_ * x2 - wl * x1;  // A_sf x_f + A_ss x_s, w I
  if (opt_.with_parameters) {
    b1 += dmu * AmuP1_.tail(ns_) + dw * W1_.tail(ns_);
    b2 += dmu * AmuP2_.tail(ns_) + dw * W2_.tail(ns_);
    y[nf8_ + 2 * ns_] = x1[pb_.normalisation_index()];  // S^T dP1, S^T dP2
    y[nf8_ + 2 * ns_ + 1] = x2[pb_.normalisation_index()];
  }
  y.segment(nf8_, ns_) = b1;
  y.segment(nf8_ + ns_, ns_) = b2;
}

void BorderedSystem::fluid_solve(const double* r, double* z) const {
  if (ml4_) ml4_->apply_pair(r, z);
  else if (ml_) ml_->apply(r, z);
  else if (cilu_) cilu_->apply(r, z);
  else ilu_.apply(r, z);
}

void BorderedSystem::precondition(const VectorXd& r, VectorXd& z) const {
  std::vector<double> zb(nb_);
  precondition(r, z, zb.data(), nullptr);
}

void BorderedSystem::precondition(const VectorXd& r, VectorXd& z, double* zb, double* sums) const {
  z.resize(size());
  fluid_solve(r.data(), z.data());  // z_f' = M^-1 r_f
  // one reduction: t = C_bf z_f' (the structural equations' fluid columns) and rank 0's r_b
  std::vector<double> t(size_t(2 * nb_), 0.0);
  border_sums(z.data(), t.data());
  if (root_)
    for (int k = 0; k < nb_; ++k) t[nb_ + k] = r[nf8_ + k];
  pb_.comm().sum(t);
  VectorXd rb(nb_);  // z_b = S^-1 (r_b - t), on every rank
  for (int k = 0; k < nb_; ++k) rb[k] = t[nb_ + k] - t[k];
  const VectorXd sol = schur_.solve(rb);
  for (int k = 0; k < nb_; ++k) {
    zb[k] = sol[k];
    z.head(nf8_) -= sol[k] * Y_[k];  // z_f = z_f' - ILU^-1 C_fb z_b
  }
  if (root_) z.tail(nb_) = sol;
  if (sums)  // C_bf z_f = t - C_bf ILU^-1 C_fb z_b
    for (int j = 0; j < 2 * ns_; ++j) sums[j] = t[j] - CY_.row(j).dot(sol);
}

void BorderedSystem::apply_preconditioned(const VectorXd& r, VectorXd& z, VectorXd& y) const {
  if (!split_) {
    precondition(r, z);
    apply(z, y);
    return;
  }
  std::vector<double> zb(nb_), sums(2 * ns_);
  precondition(r, z, zb.data(), sums.data());
  apply_given_border(z, zb.data(), sums.data(), y);
}

KrylovResult solve_bordered(const BorderedSystem& sys, const VectorXd& rhs, VectorXd& z, const KrylovParams& kp,
                            const Comm& comm) {
  z = VectorXd::Zero(sys.size());
  return krylov_solve([&](const VectorXd& x, VectorXd& y) { sys.apply(x, y); },
                      [&](const VectorXd& r, VectorXd& q) { sys.precondition(r, q); },
                      [&](const VectorXd& v, VectorXd& q, VectorXd& y) { sys.apply_preconditioned(v, q, y); }, rhs, z,
                      kp, comm);
}

}  // namespace hopf
