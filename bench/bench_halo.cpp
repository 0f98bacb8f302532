// Halo exchange cost: messages, bytes and time per exchange per rank for 4 and 8 values per cell
// (the steady and the Hopf systems), on the medium and fine grids.
//   mpirun -n R build/bench/bench_halo [bench/results/halo_npR.json]
#include <chrono>
#include <cstdio>
#include <iostream>

#include "bench/bench_common.hpp"
#include "blocks/cmesh.hpp"
#include "io/output.hpp"
#include "mpi/halo.hpp"

using namespace hopf;

int main(int argc, char** argv) {
  MpiSession mpi(argc, argv);
  const Comm comm;
  const std::string out = argc > 1 ? argv[1] : "bench/results/halo_np" + std::to_string(comm.size()) + ".json";
  const auto fine = make_cmesh(Airfoil::naca4("naca0012"), MeshParams{});
  nlohmann::json rows = nlohmann::json::array();
  if (comm.root()) std::printf("%-7s %4s %5s %9s %12s %12s %12s\n", "grid", "nvar", "rank", "messages", "bytes_sent",
                               "ghost_cells", "us/exchange");
  for (auto [name, stride] : {std::pair{"medium", 2}, std::pair{"fine", 1}}) {
    const Layout L(coarsen(fine, stride), comm.size());
    const HaloPlan plan(L, comm.rank());
    for (int nvar : {4, 8}) {
      Field f(L, comm, nvar);
      const int reps = 300;
      exchange_halo(plan, f);
      comm.barrier();
      const auto t0 = std::chrono::steady_clock::now();
      for (int r = 0; r < reps; ++r) exchange_halo(plan, f);
      comm.barrier();
      const double us = 1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps;
      for (int r = 0; r < comm.size(); ++r) {
        comm.barrier();
        if (r != comm.rank()) continue;
        std::printf("%-7s %4d %5d %9d %12lld %12lld %12.2f\n", name, nvar, r, plan.messages(), plan.bytes_sent(nvar),
                    plan.ghost_cells(), us);
        std::fflush(stdout);
      }
      // gather per-rank figures on rank 0
      std::vector<double> v(4 * comm.size(), 0.0);
      v[4 * comm.rank()] = plan.messages();
      v[4 * comm.rank() + 1] = double(plan.bytes_sent(nvar));
      v[4 * comm.rank() + 2] = double(plan.ghost_cells());
      v[4 * comm.rank() + 3] = us;
      comm.sum(v);
      for (int r = 0; r < comm.size(); ++r)
        rows.push_back({{"grid", name}, {"cells", L.cells()}, {"nvar", nvar}, {"rank", r}, {"messages", v[4 * r]},
                        {"bytes_sent", v[4 * r + 1]}, {"ghost_cells", v[4 * r + 2]}, {"us_per_exchange", v[4 * r + 3]}});
    }
  }
  if (comm.root()) {
    write_json(out, {{"benchmark", "halo"}, {"ranks", comm.size()}, {"machine", bench::machine()}, {"rows", rows}});
    std::cout << "wrote " << out << "\n";
  }
  return 0;
}
