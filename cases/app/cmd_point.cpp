// hopf point: the steady state, then the Hopf (flutter) point at one Mach number.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "blocks/error.hpp"
#include "cases/app/aeroelastic_setup.hpp"
#include "io/output.hpp"
#include "io/solution.hpp"
#include "src/hopf/hopf_solver.hpp"
#include "src/hopf/linear_theory.hpp"

#include <Eigen/Sparse>
#include <Spectra/GenEigsComplexShiftSolver.h>
#include <Spectra/MatOp/SparseGenComplexShiftSolve.h>

namespace hopf {

HopfState start_state(AeroSetup& s, const Comm& comm, PowerResult* power_out) {
  const Case& c = s.c;
  double ubar = c.hopf.ubar_start, omega = c.hopf.omega_start;
  if (ubar <= 0 || omega <= 0) {
    const LinearEstimate e = linear_flutter_estimate(StructureModel(c.structure), c.flow.mach);
    if (!e.found) throw Error("no start: linear theory finds no flutter point; give hopf.ubar_start and hopf.omega_start");
    if (ubar <= 0) ubar = e.ubar;
    if (omega <= 0) omega = e.omega;
    if (comm.root()) std::printf("start from linear quasi-steady theory: Ubar = %.5g, omega = %.5g\n", e.ubar, e.omega);
  }
  HopfState st;
  st.mu = ubar;
  const PowerResult pw = inverse_power(*s.problem, omega, st, c.hopf);
  if (comm.root())
    std::printf("inverse power (eq. 29-30) at Ubar = %.6g, shift %.6g i: eigenvalue %.6g %+.6g i "
                "(%d steps, last change %.1e, %lld Krylov iterations)\n",
                ubar, omega, pw.re, pw.im, pw.iterations, pw.change, pw.linear_iterations);
  st.omega = pw.im;
  // an estimate from solves that did not converge, or far from the shift, is not to be trusted: Newton
  // then starts from the shift itself (with the power iterate as the eigenvector)
  if (!pw.solves_converged || !(pw.im > 0.5 * omega && pw.im < 2.0 * omega)) {
    if (comm.root())
      std::printf("inverse power: %s; Newton starts from omega = %.6g instead\n",
                  pw.solves_converged ? "the eigenvalue found is far from the shift" : "its linear solves did not converge (raise hopf.max_linear_iterations)",
                  omega);
    st.omega = omega;
  }
  if (power_out) *power_out = pw;
  return st;
}

// Eigenvalues of the exact coupled A at Ubar nearest i * shift (shift-invert Arnoldi, Spectra, sparse
// LU of the gathered A on rank 0), one of each conjugate pair; on every rank. Collective.
std::vector<std::pair<double, double>> eigen_near(AeroSetup& s, double ubar, double shift, int nev, const Comm& comm) {
  const int n = 4 * s.layout->cells() + 4;
  const std::vector<Triplet> t = s.problem->triplets(ubar, true);
  std::vector<double> flat;
  if (comm.root()) {
    std::vector<Eigen::Triplet<double>> et;
    for (const Triplet& e : t) et.emplace_back(e.row, e.col, e.value);
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(et.begin(), et.end());
    Spectra::SparseGenComplexShiftSolve<double> op(A);
    nev = std::min(nev, n - 3);
    Spectra::GenEigsComplexShiftSolver<Spectra::SparseGenComplexShiftSolve<double>> eigs(op, nev, std::min(n - 1, 2 * nev + 20), 0.0, shift);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, 2000, 1e-12);
    if (eigs.info() == Spectra::CompInfo::Successful) {
      const Eigen::VectorXcd l = eigs.eigenvalues();
      for (int k = 0; k < l.size(); ++k)
        if (l[k].imag() >= 0) flat.insert(flat.end(), {l[k].real(), l[k].imag()});
    }
  }
  std::vector<double> count{double(flat.size())};
  comm.broadcast(count);
  flat.resize(size_t(count[0]));
  comm.broadcast(flat);
  if (flat.empty()) throw Error("shift-invert Arnoldi about " + std::to_string(shift) + " i did not converge");
  std::vector<std::pair<double, double>> ev;
  for (size_t k = 0; k + 1 < flat.size(); k += 2) ev.push_back({flat[k], flat[k + 1]});
  return ev;
}

double least_stable_real_part(AeroSetup& s, double ubar, double* im_out) {
  const double w_alpha = 2.0 / ubar;
  auto ev = eigen_near(s, ubar, 0.4 * w_alpha, 10, s.euler->comm());  // the plunge-like modes
  const auto pitch = eigen_near(s, ubar, w_alpha, 10, s.euler->comm());  // the pitch-like modes
  ev.insert(ev.end(), pitch.begin(), pitch.end());
  double re = -1e300, im = 0;
  for (auto [r, i] : ev)
    if (i > 0.05 * w_alpha && r > re) re = r, im = i;
  if (im_out) *im_out = im;
  return re;
}

namespace {

// The least stable oscillating eigenvalue at Ubar among the ten nearest i 0.4 w_alpha and the ten
// nearest i w_alpha (w_alpha = 2 / Ubar, the wind-off pitch frequency in U t / c time), and the state
// that inverse power iteration gives for it.
bool least_stable(AeroSetup& s, double ubar, HopfState& best, PowerResult& bp) {
  double im = 0;
  const double re = least_stable_real_part(s, ubar, &im);
  if (re == -1e300) return false;
  HopfParams hp = s.c.hopf;
  hp.power_iterations = std::max(hp.power_iterations, 12);
  best = HopfState{};
  best.mu = ubar;
  bp = inverse_power(*s.problem, im, best, hp);
  bp.re = re;  // the Arnoldi value (inverse power about i im converges to it)
  return true;
}

}  // namespace

HopfState spectral_start(AeroSetup& s, double ubar, const Comm& comm, PowerResult* chosen) {
  // from a stable Ubar below the last point, scan upwards for the first crossing of the imaginary axis
  HopfState prev, cur;
  PowerResult pp, pc;
  auto probe = [&](double u) {
    const bool ok = least_stable(s, u, cur, pc);
    if (ok && comm.root()) std::printf("  spectral restart: Ubar %.5f: least stable eigenvalue %+.5e %+.5f i\n", u, pc.re, pc.im);
    std::fflush(stdout);
    return ok;
  };
  // down to a stable start (far down when the last point was a high crossing, e.g. sweep.check_lowest
  // on the very coarse grid's second Hopf point at Ubar 32.4, whose pitch mode is unstable from 1.70)
  double u = 0.6 * ubar;
  while (probe(u) && pc.re > 0 && u > 0.02 * ubar) u /= 1.25;
  if (!(pc.re < 0)) throw Error("spectral restart: no stable Ubar found between " + std::to_string(0.02 * ubar) + " and " + std::to_string(0.6 * ubar));
  prev = cur, pp = pc;
  for (u *= 1.05; u < 2.0 * ubar; u *= 1.05) {
    if (!probe(u)) continue;
    if (pc.re > 0) {
      // the crossing lies between the last two values: start from the nearer, with its mode
      const bool lower = std::abs(pp.re) < std::abs(pc.re);
      HopfState st = lower ? prev : cur;
      const PowerResult& pw = lower ? pp : pc;
      st.omega = pw.im;
      if (chosen) *chosen = pw;
      return st;
    }
    prev = cur, pp = pc;
  }
  throw Error("spectral restart: no eigenvalue crosses the imaginary axis below Ubar = " + std::to_string(2.0 * ubar));
}

void print_hopf_step(const HopfStep& h) {
  std::printf("  newton %3d  |R_A| %10.4e  Ubar %.10f  omega %.10f  krylov %4d (%.1e)  %7.2f s%s\n", h.iteration,
              h.residual, h.mu, h.omega, h.linear_iterations, h.linear_residual, h.wall_s,
              h.attempt > 1 || h.relaxation < 1 ? ("  psi " + std::to_string(h.relaxation) + (h.attempt > 1 ? " (retry)" : "")).c_str() : "");
  std::fflush(stdout);
}

int run_point(const Options& o, const Comm& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o);
  if (comm.root()) std::cout << c.echo() << std::flush;
  prepare_output(o, comm);
  AeroSetup s = setup_aeroelastic(c, comm, true);
  PowerResult pw;
  const auto tp = std::chrono::steady_clock::now();
  HopfState st = start_state(s, comm, &pw);
  const double power_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();
  const HopfResult r = solve_hopf(*s.problem, st, c.hopf, [&](const HopfStep& h) {
    if (comm.root()) print_hopf_step(h);
  });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const nlohmann::json figures = run_figures(comm, wall_s);
  // the mode's fluid parts in global order
  Field f1 = s.euler->make_field(), f2 = s.euler->make_field();
  s.euler->scatter(st.P1.data(), f1);
  s.euler->scatter(st.P2.data(), f2);
  const std::vector<double> g1 = gather_state(*s.euler, f1), g2 = gather_state(*s.euler, f2);
  if (comm.root()) {
    namespace fs = std::filesystem;
    const fs::path dir(o.out);
    write_file_atomic((dir / "newton.csv").string(), [&](std::ostream& f) {
      f.precision(15);
      f << "iteration,residual,ubar,omega,linear_iterations,linear_residual,wall_s\n";
      for (const HopfStep& h : r.history)
        f << h.iteration << "," << h.residual << "," << h.mu << "," << h.omega << "," << h.linear_iterations << ","
          << h.linear_residual << "," << h.wall_s << "\n";
    });
    write_cell_fields(o.out, "mode", s.grid, {{"real", g1}, {"imag", g2}});
    const int nf = s.problem->fluid_size();
    nlohmann::json ps = nlohmann::json::array();
    for (int k = 0; k < 4; ++k) ps.push_back({st.P1[nf + k], st.P2[nf + k]});
    nlohmann::json j = {{"command", "point"},
                        {"case", c.path},
                        {"mach", c.flow.mach},
                        {"level", c.level},
                        {"cells", s.layout->cells()},
                        {"ranks", comm.size()},
                        {"ubar", st.mu},
                        {"omega", st.omega},
                        {"omega_over_omega_alpha", st.omega * st.mu / 2.0},
                        {"flutter_speed_index", st.mu / std::sqrt(c.structure.mu_s)},
                        {"converged", r.converged},
                        {"reason", r.reason},
                        {"newton_iterations", r.iterations},
                        {"residual_initial", r.residual_initial},
                        {"residual_final", r.residual_final},
                        {"residual_drop_orders", std::log10(r.residual_initial / r.residual_final)},
                        {"linear_iterations_total", r.linear_iterations},
                        {"lhs", c.hopf.lhs},
                        {"products", c.hopf.products},
                        {"power_eigenvalue", {pw.re, pw.im}},
                        {"structural_mode", ps},
                        {"steady_wall_s", s.steady.wall_s},
                        {"hopf_wall_s", r.wall_s},
                        {"power_wall_s", power_wall_s},
                        {"problem_wall_s", s.problem_wall_s},
                        {"hopf_total_wall_s", s.problem_wall_s + power_wall_s + r.wall_s},
                        {"hopf_attempts", r.attempts},
                        {"wall_s", wall_s},
                        {"machine", figures}};
    write_json((dir / "summary.json").string(), j);
    std::printf("hopf point: %s after %d Newton steps (|R_A| %.3e -> %.3e), Ubar = %.8f, omega = %.8f "
                "(omega/omega_alpha = %.5f); steady %.1f s, Hopf %.1f s\n  wrote %s/summary.json, newton.csv, mode.h5, mode.xdmf\n",
                r.reason.c_str(), r.iterations, r.residual_initial, r.residual_final, st.mu, st.omega,
                st.omega * st.mu / 2.0, s.steady.wall_s, r.wall_s, o.out.c_str());
  }
  return r.converged ? 0 : 1;
}

int run_spectrum(const Options& o, const Comm& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o);
  if (!o.ubar || *o.ubar <= 0) throw Error("--ubar must be positive");
  const int count = o.count.value_or(10);
  if (count < 1) throw Error("--count must be at least 1");
  if (comm.root()) std::cout << c.echo() << std::flush;
  prepare_output(o, comm);
  AeroSetup s = setup_aeroelastic(c, comm, false);
  const int n = 4 * s.layout->cells() + 4;
  std::vector<std::pair<double, double>> ev;
  std::string method;
  if (n <= 6000) {  // small grids: every eigenvalue, by a dense solve
    const Eigen::MatrixXd A = dense_coupled_jacobian(s, *o.ubar);
    if (!comm.root()) return 0;
    std::printf("dense eigenvalues of the exact coupled A (%d x %d) at Ubar = %g ...\n", n, n, *o.ubar);
    std::fflush(stdout);
    Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
    for (int k = 0; k < n; ++k)
      if (es.eigenvalues()[k].imag() >= 0) ev.push_back({es.eigenvalues()[k].real(), es.eigenvalues()[k].imag()});
    method = "dense";
  } else {  // larger grids: shift-invert Arnoldi (Spectra) about i omega_start, sparse LU on rank 0
    const double shift = o.shift ? *o.shift : (c.hopf.omega_start > 0 ? c.hopf.omega_start : 0.5);
    if (comm.root())
      std::printf("shift-invert Arnoldi on the exact coupled A (%d unknowns) about %g i at Ubar = %g ...\n", n, shift, *o.ubar);
    std::fflush(stdout);
    ev = eigen_near(s, *o.ubar, shift, 2 * count + 2, comm);
    if (!comm.root()) return 0;
    method = "shift-invert Arnoldi about i*" + std::to_string(shift);
  }
  std::sort(ev.begin(), ev.end(), [](auto& a, auto& b) { return a.first > b.first; });
  ev.resize(std::min<size_t>(ev.size(), count));
  nlohmann::json list = nlohmann::json::array();
  for (auto [re, im] : ev) {
    list.push_back({re, im});
    std::printf("  %+.10e %+.10e i\n", re, im);
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_json((std::filesystem::path(o.out) / "summary.json").string(),
             {{"command", "spectrum"}, {"case", c.path}, {"mach", c.flow.mach}, {"level", c.level}, {"ubar", *o.ubar},
              {"unknowns", n}, {"eigenvalues", list}, {"method", method},
              {"note", "one of each conjugate pair (imaginary part >= 0), largest real part first"},
              {"wall_s", wall_s}});
  return 0;
}

}  // namespace hopf
