// Kernels against the memory limit (issue 7): on the medium and fine grids, per rank, the time of one
// residual evaluation, exact and modified-order Jacobian assembly, block SpMV with 4x4 and 8x8 blocks,
// BILU(0) factorisation and apply, and one TFQMR iteration (BILU(0)-preconditioned, exact operator);
// beside each its effective memory bandwidth (a minimal-traffic byte count over the time) and a
// STREAM-triad figure measured in the same run. Also the peak resident memory of the rank.
//   mpirun -n R build/bench/bench_kernels [--quick] [OUT.json]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>

#include "bench/bench_common.hpp"
#include "blocks/cmesh.hpp"
#include "io/output.hpp"
#include "src/linalg/bilu0.hpp"
#include "src/linalg/krylov.hpp"
#include "src/linalg/operator.hpp"
#include "src/solvers/steady.hpp"

using namespace hopf;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// best of `reps` timings of f (seconds), all ranks in step
double best_time(const Comm& comm, int reps, const std::function<void()>& f) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    comm.barrier();
    const double t = now();
    f();
    comm.barrier();
    best = std::min(best, now() - t);
  }
  return best;
}

// STREAM triad a = b + s c over three arrays of n doubles, each rank at once: GB/s per rank.
double triad(const Comm& comm, size_t n) {
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double t = best_time(comm, 5, [&] {
    for (size_t i = 0; i < n; ++i) a[i] = b[i] + 3.0 * c[i];
  });
  if (a[n / 2] != 7.0) std::printf("triad check failed\n");
  return 3.0 * 8.0 * double(n) / t / 1e9;
}

}  // namespace

int main(int argc, char** argv) {
  MpiSession mpi(argc, argv);
  const Comm comm;
  std::string out = "bench/results/kernels_np" + std::to_string(comm.size()) + ".json";
  bool quick = false;
  for (int k = 1; k < argc; ++k)
    if (!std::strcmp(argv[k], "--quick")) quick = true;
    else out = argv[k];
  nlohmann::json levels = nlohmann::json::array();
  const auto fine = make_cmesh(Airfoil::naca4("naca0012"), MeshParams{});
  for (const char* level : {"medium", "fine"}) {
    const Layout L(coarsen(fine, level_stride(level)), comm.size());
    FlowConfig cfg;
    cfg.inf = freestream(0.8, 0.0, 1.4);
    Euler E(L, comm, cfg);
    Field w = E.make_field(), R = E.make_field();
    E.fill(w, cfg.inf);
    SteadyParams sp;
    sp.residual_drop = 3;  // a developed, non-uniform flow (the shock forming)
    solve_steady(E, w, sp);
    const int reps = quick ? 3 : 10;
    const double cells = E.local_cells();
    BlockMatrix<4> A = E.pattern_exact(), M = E.pattern_modified();
    nlohmann::json rows = nlohmann::json::array();
    auto report = [&](const char* name, double s, double bytes) {
      rows.push_back({{"kernel", name}, {"ms", 1e3 * s}, {"bytes", bytes}, {"GB_per_s", bytes / s / 1e9}});
    };
    // minimal traffic: each state and result value once (residual), each block once (matrices); the
    // kernels read a halo filled once here (its exchange is bench_halo's figure)
    E.fill_halo(w);
    report("residual", best_time(comm, reps, [&] { E.residual(w, R); }), cells * 4 * 8 * 2);
    report("residual binary128 (polish)", best_time(comm, quick ? 1 : 3, [&] { E.residual(w, R, true); }), cells * 4 * 8 * 2);
    report("jacobian exact (Dual<16>)", best_time(comm, reps, [&] { E.jacobian_exact(w, A); }), A.nnz_blocks() * 16.0 * 8);
    report("jacobian modified (Dual<8>)", best_time(comm, reps, [&] { E.jacobian_modified(w, M); }), M.nnz_blocks() * 16.0 * 8);
    std::vector<double> D;
    E.local_timestep(w, 10.0, D);
    for (int r = 0; r < M.rows; ++r) M.val[M.diag[r]].diagonal().array() -= 1.0 / D[r];
    for (auto& b : M.val) b *= -1.0;  // I/dt - Abar
    Field x = E.make_field();
    E.fill(x, cfg.inf);
    std::vector<double> y(size_t(4) * E.local_cells());
    auto spmv_bytes = [&](double nnzb, int B) { return nnzb * (B * B * 8.0 + 8) + 2.0 * cells * B * 8; };
    report("SpMV 4x4 (exact pattern)", best_time(comm, reps, [&] { multiply(A, x.data(), y.data()); }), spmv_bytes(A.nnz_blocks(), 4));
    BlockMatrix<8> A8 = M.same_pattern<8>();
    for (auto& b : A8.val) b.setRandom();
    Field x8(L, comm, 8);
    std::vector<double> y8(size_t(8) * E.local_cells());
    report("SpMV 8x8 (Hopf pattern)", best_time(comm, reps, [&] { multiply(A8, x8.data(), y8.data()); }), spmv_bytes(A8.nnz_blocks(), 8));
    BILU0<4> ilu;
    report("BILU(0) factor", best_time(comm, reps, [&] { ilu.factor(M); }), M.nnz_blocks() * 16.0 * 8 * 2);
    Eigen::VectorXd rv = Eigen::VectorXd::Ones(4 * E.local_cells()), zv(rv.size());
    report("BILU(0) apply", best_time(comm, reps, [&] { ilu.apply(rv.data(), zv.data()); }), spmv_bytes(M.nnz_blocks(), 4));
    // one TFQMR iteration: 20 iterations on (I/dt - A) x = b, the time divided by the iterations
    for (int r = 0; r < A.rows; ++r) {
      for (int k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k) A.val[k] *= -1.0;
      A.val[A.diag[r]].diagonal().array() += 1.0 / D[r];
    }
    MatrixOperator<4> op(A, E.halo(), E.cell_slot(), E.make_field());
    auto prec = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) {
      z.resize(r.size());
      ilu.apply(r.data(), z.data());
    };
    KrylovParams kp;
    kp.rtol = 1e-30;
    kp.max_iterations = 20;
    Eigen::VectorXd bv = Eigen::VectorXd::Ones(4 * E.local_cells()), xv;
    int its = 1;
    const double t_kr = best_time(comm, quick ? 1 : 3, [&] {
      xv.setZero(bv.size());
      its = std::max(1, krylov_solve(op, prec, bv, xv, kp, comm).iterations);
    });
    report("TFQMR iteration", t_kr / its, 2 * (spmv_bytes(A.nnz_blocks(), 4) + spmv_bytes(M.nnz_blocks(), 4)));
    levels.push_back({{"level", level}, {"cells", L.cells()}, {"local_cells", E.local_cells()}, {"kernels", rows}});
  }
  // the solver's peak memory, before the triad's arrays
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const std::vector<double> rss = comm.gather_all({double(ru.ru_maxrss) / 1024.0});
  const double stream = triad(comm, quick ? (size_t(1) << 22) : (size_t(1) << 25));
  if (comm.root()) {
    std::printf("STREAM triad: %.2f GB/s per rank (%d ranks at once)\n\n%-8s %-28s %10s %8s %9s\n", stream, comm.size(),
                "level", "kernel", "ms", "GB/s", "of triad");
    for (auto& lv : levels)
      for (auto& r : lv["kernels"]) {
        r["fraction_of_triad"] = r["GB_per_s"].get<double>() / stream;
        std::printf("%-8s %-28s %10.3f %8.2f %8.0f%%\n", lv["level"].get<std::string>().c_str(),
                    r["kernel"].get<std::string>().c_str(), r["ms"].get<double>(), r["GB_per_s"].get<double>(),
                    100 * r["fraction_of_triad"].get<double>());
      }
    std::printf("\npeak resident memory per rank after the medium and fine kernels (MiB):");
    for (double m : rss) std::printf(" %.0f", m);
    std::printf("\n");
    write_json(out, {{"benchmark", "kernels"}, {"ranks", comm.size()}, {"machine", bench::machine()},
                     {"stream_triad_GB_per_s_per_rank", stream}, {"levels", levels}, {"peak_rss_MiB", rss}});
    std::printf("wrote %s\n", out.c_str());
  }
  return 0;
}
