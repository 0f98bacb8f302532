#include "src/flutter/vg.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include <Eigen/Sparse>

#include "blocks/error.hpp"
#include "src/flutter/arnoldi.hpp"
#include "src/flutter/spectrum.hpp"
#include "src/structure/structure_model.hpp"

namespace hopf {
namespace {

using Complex = std::complex<double>;
using SparseA = Eigen::SparseMatrix<double>;

struct Eigenpair {
  Complex lambda;
  Eigen::VectorXcd v;  // unit 2-norm, global layout (4 per cell, then the structure)
};

// The eigenpairs of A nearest op's shift (rank 0), from the start vector when given.
std::vector<Eigenpair> pairs_near(const SparseA& A, const ShiftInvert& op, int nev, const Eigen::VectorXcd& start, int krylov) {
  std::vector<Eigenpair> out;
  for (ComplexEigenpair& p : eigenpairs_near(A, op, nev, start, krylov)) out.push_back({p.lambda, std::move(p.v)});
  return out;
}

// One mode's shift-inverted operator, kept from Ubar to Ubar (A_ff does not depend on Ubar: only the
// border is updated) while the predicted eigenvalue stays within a fifth of the distance from the
// shift to the next eigenvalue found there, so Arnoldi still converges fast; refactorised otherwise.
struct ModeSolver {
  std::unique_ptr<ShiftInvert> op;
  double separation = 0;  // |lambda_next - lambda| at the last solve
  int factorisations = 0;

  const ShiftInvert& at(const SparseA& A, Complex predicted) {
    if (op && std::abs(predicted - op->sigma()) <= 0.2 * separation) {
      op->set_border(A);
    } else {
      op = std::make_unique<ShiftInvert>(A, predicted, 4);
      ++factorisations;
    }
    return *op;
  }
};

// The candidates of several shifts, each eigenvalue once.
void add_unique(std::vector<Eigenpair>& pool, std::vector<Eigenpair> more) {
  for (Eigenpair& p : more) {
    const bool seen = std::any_of(pool.begin(), pool.end(), [&](const Eigenpair& q) {
      return std::abs(q.lambda - p.lambda) <= 1e-9 * (1 + std::abs(p.lambda));
    });
    if (!seen) pool.push_back(std::move(p));
  }
}

// |v_s|^2 / |v|^2: the structural share of a unit eigenvector (the structure is its last 4 entries).
double structural_share(const Eigen::VectorXcd& v) { return v.tail(4).squaredNorm(); }

double pitch_fraction(const Eigen::VectorXcd& v) {
  const Eigen::Index s = v.size() - 4;
  const double a = std::norm(v[s + kAlpha]), h = std::norm(v[s + kH]);
  return a + h > 0 ? a / (a + h) : 0;
}

// The first Ubar's modes (see damping_diagram), rank 0.
std::vector<Eigenpair> first_modes(const SparseA& A, const StructureParams& sp, double ubar, int modes) {
  const double w_alpha = 2 / ubar, shifts[2] = {sp.omega_r * w_alpha, w_alpha};
  std::vector<Eigenpair> chosen, pool;
  for (int which : {kH, kAlpha}) {  // from the structural unit vector: the structural mode first
    const double s = shifts[which == kH ? 0 : 1];
    Eigen::VectorXcd start = Eigen::VectorXcd::Zero(A.rows());
    start[A.rows() - 4 + which] = 1;
    std::vector<Eigenpair> near = pairs_near(A, ShiftInvert(A, Complex(0, s), 4), 8, start, 80);
    if (near.empty()) throw SolveError("shift-invert Arnoldi about " + std::to_string(s) + " i did not converge");
    std::sort(near.begin(), near.end(),
              [](const Eigenpair& a, const Eigenpair& b) { return structural_share(a.v) > structural_share(b.v); });
    for (const Eigenpair& p : near) {  // the most structural one not chosen yet (omega_r = 1: both shifts agree)
      const bool taken = std::any_of(chosen.begin(), chosen.end(), [&](const Eigenpair& q) { return q.lambda == p.lambda; });
      if (!taken) {
        chosen.push_back(p);
        break;
      }
    }
    add_unique(pool, near);
  }
  if (int(chosen.size()) < std::min(modes, 2)) throw SolveError("damping diagram: fewer than two structural modes found at Ubar " + std::to_string(ubar));
  std::sort(pool.begin(), pool.end(), [](const Eigenpair& a, const Eigenpair& b) { return a.lambda.real() > b.lambda.real(); });
  for (const Eigenpair& p : pool) {  // the least stable other oscillating eigenvalues
    if (int(chosen.size()) >= modes) break;
    const bool taken = std::any_of(chosen.begin(), chosen.end(), [&](const Eigenpair& q) { return q.lambda == p.lambda; });
    if (!taken && p.lambda.imag() > 0.05 * w_alpha) chosen.push_back(p);
  }
  chosen.resize(std::min<size_t>(chosen.size(), size_t(modes)));
  return chosen;
}

// Matches candidates to the modes by eigenvector overlap, largest first; rank 0.
std::vector<std::pair<Eigenpair, double>> match(const std::vector<Eigenpair>& previous, const std::vector<Eigenpair>& pool) {
  const size_t K = previous.size();
  std::vector<std::pair<Eigenpair, double>> out(K);
  std::vector<bool> mode_done(K, false), used(pool.size(), false);
  for (size_t round = 0; round < std::min(K, pool.size()); ++round) {
    double best = -1;
    size_t bk = 0, bc = 0;
    for (size_t k = 0; k < K; ++k)
      for (size_t c = 0; c < pool.size(); ++c) {
        if (mode_done[k] || used[c]) continue;
        const double o = std::abs(previous[k].v.dot(pool[c].v));  // |v_prev^H v|
        if (o > best) best = o, bk = k, bc = c;
      }
    mode_done[bk] = used[bc] = true;
    out[bk] = {pool[bc], best};
  }
  if (pool.size() < K) throw SolveError("damping diagram: fewer eigenpairs found than modes to follow");
  return out;
}

// Lagrange interpolation through (x[i], y[i]), i in [i0, i0 + m).
double lagrange(const std::vector<double>& x, const std::vector<double>& y, size_t i0, size_t m, double t) {
  double s = 0;
  for (size_t i = i0; i < i0 + m; ++i) {
    double l = 1;
    for (size_t j = i0; j < i0 + m; ++j)
      if (j != i) l *= (t - x[j]) / (x[i] - x[j]);
    s += l * y[i];
  }
  return s;
}

}  // namespace

std::vector<VgCrossing> find_crossings(const std::vector<VgMode>& modes) {
  std::vector<VgCrossing> out;
  for (size_t k = 0; k < modes.size(); ++k) {
    const std::vector<VgSample>& s = modes[k].samples;
    std::vector<double> u, re, im;
    for (const VgSample& x : s) u.push_back(x.ubar), re.push_back(x.lambda.real()), im.push_back(x.lambda.imag());
    const size_t n = s.size(), m = std::min<size_t>(4, n);
    for (size_t j = 0; j + 1 < n; ++j) {
      if (!(re[j] < 0 && re[j + 1] >= 0) && !(re[j] >= 0 && re[j + 1] < 0)) continue;
      const size_t i0 = std::min(j > 0 ? j - 1 : 0, n - m);
      double a = u[j], b = u[j + 1], fa = re[j];
      for (int it = 0; it < 200 && std::abs(b - a) > 1e-15 * std::abs(u[j]); ++it) {  // bisection on the cubic
        const double c = 0.5 * (a + b), fc = lagrange(u, re, i0, m, c);
        if ((fc < 0) == (fa < 0)) a = c, fa = fc;
        else b = c;
      }
      VgCrossing x;
      x.mode = int(k);
      x.ubar = 0.5 * (a + b);
      x.omega = lagrange(u, im, i0, m, x.ubar);
      x.destabilising = (u[j + 1] > u[j]) == (re[j + 1] >= 0);
      out.push_back(x);
    }
  }
  std::sort(out.begin(), out.end(), [](const VgCrossing& a, const VgCrossing& b) { return a.ubar < b.ubar; });
  return out;
}

VgDiagram damping_diagram(CoupledModel& m, const std::vector<double>& ubar, int modes, bool progress) {
  const auto t0 = std::chrono::steady_clock::now();
  if (ubar.size() < 2) throw InputError("damping diagram: at least two Ubar values are needed");
  if (modes < 1) throw InputError("damping diagram: at least one mode is needed");
  VgDiagram d;
  d.ubar = ubar;
  std::vector<Eigenpair> last;   // rank 0: each mode's last eigenpair
  std::vector<Complex> before;   // rank 0: each mode's eigenvalue one Ubar earlier (for the prediction)
  std::vector<ModeSolver> solvers(static_cast<size_t>(modes));
  for (size_t j = 0; j < ubar.size(); ++j) {
    if (!m.symmetric) {  // about the static equilibrium at this Ubar, continued from the last one's
      set_equilibrium_ubar(m, ubar[j], false, true);
      d.equilibrium_alpha.push_back(m.statics.ws[kAlpha]);
      d.static_margin.push_back(m.statics.margin);
      for (ModeSolver& s : solvers) s.op.reset();  // A_ff moved with the equilibrium
    }
    const SparseA A = coupled_jacobian(m, ubar[j]);
    std::vector<double> flat;  // per mode: re, im, overlap, pitch fraction
    std::exception_ptr failure;
    if (m.comm().root()) {
      try {
        std::vector<std::pair<Eigenpair, double>> now;
        if (j == 0) {
          for (Eigenpair& p : first_modes(A, m.params.structure, ubar[0], modes)) now.push_back({p, 1.0});
        } else {
          std::vector<Eigenpair> pool;
          for (size_t k = 0; k < last.size(); ++k) {
            Complex sigma = last[k].lambda;  // linear extrapolation in Ubar from the last two samples
            if (j >= 2) sigma += (last[k].lambda - before[k]) * ((ubar[j] - ubar[j - 1]) / (ubar[j - 1] - ubar[j - 2]));
            std::vector<Eigenpair> near = pairs_near(A, solvers[k].at(A, sigma), 2, last[k].v, 30);
            solvers[k].separation = near.size() == 2 ? std::abs(near[0].lambda - near[1].lambda) : 0.0;
            if (near.empty()) {
              std::ostringstream s;
              s << "shift-invert Arnoldi about " << sigma << " (mode " << k + 1 << ") did not converge";
              throw SolveError(s.str());
            }
            add_unique(pool, std::move(near));
          }
          now = match(last, pool);
        }
        before.clear();
        for (const Eigenpair& p : last) before.push_back(p.lambda);
        last.clear();
        for (auto& [p, overlap] : now) {
          flat.insert(flat.end(), {p.lambda.real(), p.lambda.imag(), overlap, pitch_fraction(p.v)});
          last.push_back(p);
        }
      } catch (...) {
        failure = std::current_exception();
      }
    }
    m.comm().rethrow_if_any(failure, "damping diagram failed on rank 0");
    std::vector<double> size{double(flat.size())};
    m.comm().broadcast(size);
    flat.resize(size_t(size[0]));
    m.comm().broadcast(flat);
    if (j == 0) d.modes.resize(flat.size() / 4);
    for (size_t k = 0; k < d.modes.size(); ++k) {
      VgSample s;
      s.ubar = ubar[j];
      s.lambda = {flat[4 * k], flat[4 * k + 1]};
      s.overlap = flat[4 * k + 2];
      s.pitch_fraction = flat[4 * k + 3];
      d.min_overlap = std::min(d.min_overlap, s.overlap);
      d.modes[k].samples.push_back(s);
    }
    if (progress && m.comm().root()) {
      std::printf("vg %3zu/%zu  Ubar %.6f", j + 1, ubar.size(), ubar[j]);
      for (size_t k = 0; k < d.modes.size(); ++k) {
        const VgSample& s = d.modes[k].samples.back();
        std::printf("  mode %zu: g %+.5f w/wa %.4f", k + 1, s.damping(), s.frequency_ratio());
      }
      if (!m.symmetric) std::printf("  alpha0 %.4f deg, static margin %.4f", m.statics.ws[kAlpha] * 180 / M_PI, m.statics.margin);
      std::printf("  (overlap >= %.4f)\n", d.min_overlap);
      std::fflush(stdout);
    }
  }
  std::vector<double> count{0.0};
  for (const ModeSolver& s : solvers) count[0] += s.factorisations;
  m.comm().broadcast(count);
  d.factorisations = int(count[0]);
  d.crossings = find_crossings(d.modes);
  for (size_t j = 0; j + 1 < d.static_margin.size(); ++j) {  // static divergence: the margin's sign change, linear
    const double a = d.static_margin[j], b = d.static_margin[j + 1];
    if (!std::isfinite(a) || !std::isfinite(b) || (a > 0) == (b > 0)) continue;
    VgCrossing x;
    x.mode = -1;
    x.ubar = ubar[j] + (ubar[j + 1] - ubar[j]) * a / (a - b);
    x.destabilising = (ubar[j + 1] > ubar[j]) == (b <= 0);
    d.crossings.push_back(x);
  }
  std::sort(d.crossings.begin(), d.crossings.end(), [](const VgCrossing& a, const VgCrossing& b) { return a.ubar < b.ubar; });
  d.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

std::vector<double> parse_range(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  double lo = 0, hi = 0;
  long n = 0;
  char c1 = 0, c2 = 0;
  const bool ok = bool(in >> lo >> c1 >> hi >> c2 >> n) && c1 == ':' && c2 == ':' && (in >> std::ws).eof();
  if (!ok || !std::isfinite(lo) || !std::isfinite(hi) || !(lo > 0) || !(hi > 0) || lo == hi || n < 2 || n > 100000)
    throw InputError(what + " '" + text + "': expected LO:HI:N with positive LO != HI and 2 <= N");
  std::vector<double> v(static_cast<size_t>(n));
  for (long k = 0; k < n; ++k) v[size_t(k)] = lo + (hi - lo) * double(k) / double(n - 1);
  return v;
}

}  // namespace hopf
