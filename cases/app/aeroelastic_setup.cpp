#include "cases/app/aeroelastic_setup.hpp"

#include <cstdio>

#include "blocks/error.hpp"
#include "io/grid_setup.hpp"

namespace hopf {

AeroSetup setup_aeroelastic(const Case& c, const Comm& comm, bool progress) {
  AeroSetup s;
  s.c = c;
  if (c.flow.alpha_deg != 0.0)
    throw Error("flow.alpha_deg = " + std::to_string(c.flow.alpha_deg) +
                ": the Hopf solve is for the symmetric problem (alpha = 0; paper section III)");
  s.grid = case_grid(c);
  s.layout = std::make_unique<Layout>(s.grid, comm.size(), c.partition);
  s.euler = std::make_unique<Euler>(*s.layout, comm, flow_config(c));
  s.w0 = std::make_unique<Field>(s.euler->make_field());
  s.euler->fill(*s.w0, s.euler->config().inf);
  SteadyParams sp = c.solver;
  sp.residual_drop = std::max(sp.residual_drop, 11.0);
  if (progress && comm.root())
    std::printf("steady state: M = %g, level %s (%d cells), %d ranks\n", c.flow.mach, c.level.c_str(), s.layout->cells(),
                comm.size());
  s.steady = solve_steady(*s.euler, *s.w0, sp, [&](const SteadyStep& st, double r0) {
    if (progress && comm.root()) print_steady_step(st, r0);
  });
  if (!s.steady.converged)
    throw Error("steady state at M = " + std::to_string(c.flow.mach) + " did not converge: " + s.steady.reason);
  s.problem = std::make_unique<AeroelasticProblem>(*s.euler, StructureModel(c.structure), *s.w0, 0.0, c.hopf.products);
  return s;
}

Eigen::MatrixXd dense_coupled_jacobian(AeroSetup& s, double ubar) {
  Euler& E = *s.euler;
  const Comm& comm = E.comm();
  const int nc = s.layout->cells(), n = 4 * nc + 4;
  BlockMatrix<4> A = E.pattern_exact();
  E.jacobian_exact(*s.w0, A);
  // triplets (row, col, value) of this rank's fluid rows: A_ff, the A_fs columns, and the A_sf rows
  std::vector<double> trip;
  for (int r = 0; r < A.rows; ++r) {
    const int gr = E.cell_global()[r];
    for (int k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k) {
      const int gc = E.slot_global()[A.col_slot[k]];
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) trip.insert(trip.end(), {double(4 * gr + a), double(4 * gc + b), A.val[k](a, b)});
    }
    for (int a = 0; a < 4; ++a)
      for (int j = 0; j < 4; ++j) {
        trip.insert(trip.end(), {double(4 * gr + a), double(4 * nc + j), s.problem->A_fs()[j][4 * r + a]});
        trip.insert(trip.end(), {double(4 * nc + j), double(4 * gr + a), s.problem->A_sf()[j][4 * r + a]});
      }
  }
  int m = int(trip.size());
  std::vector<int> counts(comm.size()), displs(comm.size(), 0);
  MPI_Gather(&m, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm.raw());
  std::vector<double> all;
  if (comm.root()) {
    for (int r = 1; r < comm.size(); ++r) displs[r] = displs[r - 1] + counts[r - 1];
    all.resize(size_t(displs.back()) + counts.back());
  }
  MPI_Gatherv(trip.data(), m, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, comm.raw());
  Eigen::MatrixXd D;
  if (!comm.root()) return D;
  D = Eigen::MatrixXd::Zero(n, n);
  for (size_t k = 0; k < all.size(); k += 3) D(int(all[k]), int(all[k + 1])) += all[k + 2];
  D.bottomRightCorner(4, 4) = s.problem->A_ss(ubar);
  return D;
}

}  // namespace hopf
