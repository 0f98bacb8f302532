// hopf export: the exact coupled A, Abar (eq. 28) and the Hopf Newton system with its right-hand side
// as MatrixMarket files, at a given Ubar or at the converged Hopf point.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "blocks/error.hpp"
#include "cases/app/commands.hpp"
#include "io/grid_setup.hpp"
#include "src/flutter/flutter.hpp"
#include "src/hopf/bordered.hpp"
#include "io/output.hpp"
#include "io/solution.hpp"
#include "src/hopf/hopf_solver.hpp"

namespace hopf {

namespace {

void write_mtx(const std::string& path, int n, const std::vector<Triplet>& t) {
  write_file_atomic(path, [&](std::ostream& o) {
    o.precision(17);
    o << "%%MatrixMarket matrix coordinate real general\n% written by hopf export; duplicates are summed\n"
      << n << " " << n << " " << t.size() << "\n";
    for (const Triplet& e : t) o << e.row + 1 << " " << e.col + 1 << " " << e.value << "\n";
  });
}

}  // namespace

int run_export(const Options& o, const Comm& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o);
  if (comm.root()) std::cout << c.echo() << std::flush;
  prepare_output(o, comm);
  CoupledModel s = build_model(model_params(c), make_layout(case_grid(c), comm, c.partition), comm, false);
  HopfState st;
  bool converged = false;
  if (o.ubar) {
    s.params.hopf.ubar_start = *o.ubar;
    st = hopf_start(s);  // eigenvector and omega by inverse power at this Ubar
  } else {
    st = hopf_start(s);
    converged = solve_hopf(*s.problem, st, c.hopf).converged;
    if (!converged && comm.root()) std::fprintf(stderr, "hopf export: warning: the Hopf point did not converge\n");
  }
  const bool exact = c.hopf.lhs == HopfLhs::exact;
  const std::vector<Triplet> A = s.problem->triplets(st.mu, true), Ab = s.problem->triplets(st.mu, false);
  VectorXd r1, r2, amu1, amu2;
  double r3 = 0, r4 = 0;
  const double rn = hopf_residual(*s.problem, st, &r1, &r2, &r3, &r4);
  s.problem->apply_Amu(st.mu, st.P1, amu1);
  s.problem->apply_Amu(st.mu, st.P2, amu2);
  const std::vector<double> P1 = s.gather(st.P1), P2 = s.gather(st.P2), R1 = s.gather(r1), R2 = s.gather(r2),
                            M1 = s.gather(amu1), M2 = s.gather(amu2);
  // The linear solver on this very system, for comparison with other packages: the case's preconditioner
  // (hopf.preconditioner: BILU(0) or the multilevel cycle) + Schur sizes and Krylov iterations to 1e-2,
  // 1e-4, 1e-6 for b = (Hopf system) x (vector of ones), from x = 0.
  const bool multilevel = use_multilevel(c.hopf.preconditioner, s.cells());
  const BorderedSystem sys(*s.problem, st.mu, st.omega, st.P1, st.P2, newton_options(c.hopf));
  const long long blocks = comm.sum((long long)sys.preconditioner_blocks());
  VectorXd ones = VectorXd::Ones(sys.size()), b;
  sys.apply(ones, b);
  // The case's Krylov method, then full GMRES (no restart): its iterations, unlike TFQMR's, fall
  // monotonically with the preconditioner's quality, comparable with bench/floor.py's (the exact inverse).
  auto iterations = [&](bool full_gmres) {
    nlohmann::json runs = nlohmann::json::array();
    for (double tol : {1e-2, 1e-4, 1e-6}) {
      KrylovParams kp = krylov_params(c.hopf, tol);
      kp.max_iterations = 5000;
      if (full_gmres) kp.method = KrylovMethod::gmres, kp.restart = kp.max_iterations;
      VectorXd z;
      const auto tk = std::chrono::steady_clock::now();
      const KrylovResult kr = solve_bordered(sys, b, z, kp, comm);
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - tk).count();
      const double err = std::sqrt(comm.sum((z - ones).squaredNorm()) / comm.sum(ones.squaredNorm()));
      runs.push_back({{"rtol", tol}, {"iterations", kr.iterations}, {"true_residual", kr.true_residual},
                      {"error_vs_ones", err}, {"converged", kr.converged}, {"seconds", sec}});
    }
    return runs;
  };
  const nlohmann::json krylov = iterations(false), gmres_full = iterations(true);
  if (!comm.root()) return 0;
  const int n = 4 * s.cells() + 4, alpha = 4 * s.cells() + kAlpha;
  // Newton system (eq. 20 with A, or eq. 27 with Abar): unknowns [dP1 (n), dP2 (n), dUbar, domega]
  std::vector<Triplet> H;
  for (const Triplet& e : exact ? A : Ab) H.push_back(e), H.push_back({e.row + n, e.col + n, e.value});
  for (int i = 0; i < n; ++i) {
    if (!c.hopf.omit_upper) H.push_back({i, n + i, st.omega});
    if (!c.hopf.omit_lower) H.push_back({n + i, i, -st.omega});
    if (M1[i] != 0) H.push_back({i, 2 * n, M1[i]});
    if (M2[i] != 0) H.push_back({n + i, 2 * n, M2[i]});
    H.push_back({i, 2 * n + 1, P2[i]});
    H.push_back({n + i, 2 * n + 1, -P1[i]});
  }
  H.push_back({2 * n, alpha, 1.0});
  H.push_back({2 * n + 1, n + alpha, 1.0});
  namespace fs = std::filesystem;
  const fs::path dir(o.out);
  write_mtx((dir / "A.mtx").string(), n, A);
  write_mtx((dir / "Abar.mtx").string(), n, Ab);
  write_mtx((dir / "hopf_system.mtx").string(), 2 * n + 2, H);
  write_file_atomic((dir / "hopf_rhs.mtx").string(), [&](std::ostream& f) {
    f.precision(17);
    f << "%%MatrixMarket matrix array real general\n% -R_A of eq. (19)\n" << 2 * n + 2 << " 1\n";
    for (double v : R1) f << -v << "\n";
    for (double v : R2) f << -v << "\n";
    f << -r3 << "\n" << -r4 << "\n";
  });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_json((dir / "summary.json").string(),
             {{"command", "export"}, {"case", c.path}, {"mach", c.flow.mach}, {"level", c.level}, {"ranks", comm.size()},
              {"ubar", st.mu}, {"omega", st.omega}, {"hopf_converged", converged}, {"residual", rn},
              {"unknowns_A", n}, {"unknowns_hopf", 2 * n + 2}, {"nnz_A", A.size()}, {"nnz_Abar", Ab.size()},
              {"nnz_hopf", H.size()}, {"hopf_lhs", exact ? "eq. 20 (exact A)" : "eq. 27 (Abar)"},
              {"ordering_A", "index 4*c + v for cell c in global order (block by block, j-major, i fastest), v in "
                             "(rho, rho u, rho v, rho E); then h, hdot, alpha, alphadot at 4*cells .. 4*cells+3"},
              {"ordering_hopf", "P1 (ordering_A), then P2 (ordering_A), then Ubar, then omega"},
              {"files", {"A.mtx", "Abar.mtx", "hopf_system.mtx", "hopf_rhs.mtx"}},
              {"preconditioner", {{"kind", std::string(multilevel ? "multilevel cycle (V(1,1), BILU(0) smoothing) on" : "BILU(0) of") +
                                               " the 8x8-block fluid matrix [[Abar, w I], [-w I, Abar]], border by a dense Schur complement"},
                                  {"levels", multilevel ? c.hopf.multilevel_levels : 1},
                                  {"blocks_8x8", blocks}, {"nonzeros", blocks * 64},
                                  {"fill_ratio", 1.0}, {"schur_order", sys.border()},
                                  {"overlap_layers", multilevel ? c.hopf.multilevel_overlap : 0},
                                  {"ranks_note", multilevel && c.hopf.multilevel_overlap > 0
                                                     ? "ILU(0) per rank of its rows and hopf.multilevel_overlap layers of its neighbours' "
                                                       "(restricted additive Schwarz; blocks_8x8 counts the own rows' only)"
                                                     : "ILU(0) per rank: couplings across ranks are left out of the factors"}}},
              {"krylov_method", name(c.hopf.krylov)},
              {"krylov_rhs", "hopf_system.mtx times a vector of ones, from x = 0"},
              {"krylov", krylov},
              {"gmres_full", gmres_full},
              {"wall_s", wall_s}});
  auto counts = [](const nlohmann::json& runs) {
    return std::to_string(int(runs[0]["iterations"])) + " / " + std::to_string(int(runs[1]["iterations"])) + " / " +
           std::to_string(int(runs[2]["iterations"]));
  };
  std::printf("hopf export: %s, %lld 8x8 blocks on the finest level; iterations to 1e-2 / 1e-4 / 1e-6: %s %s, full GMRES %s\n",
              multilevel ? "multilevel" : "BILU(0)", blocks, name(c.hopf.krylov), counts(krylov).c_str(), counts(gmres_full).c_str());
  std::printf("hopf export: A (%d unknowns, %zu entries), Abar (%zu), Hopf system (%d unknowns, %zu entries) at "
              "Ubar = %.8g, omega = %.8g\n  wrote %s/A.mtx, Abar.mtx, hopf_system.mtx, hopf_rhs.mtx, summary.json\n",
              n, A.size(), Ab.size(), 2 * n + 2, H.size(), st.mu, st.omega, o.out.c_str());
  return 0;
}

}  // namespace hopf
