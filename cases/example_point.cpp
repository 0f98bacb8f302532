// The flutter library from C++ without the command line: the light case's Hopf point at M = 0.5 on the
// coarse grid, then the critical eigenvalue 2% either side of it (it crosses the imaginary axis there).
//   mpirun -n 2 build/example_point [cases/naca0012_light.toml]
#include <cstdio>

#include "io/case_file.hpp"
#include "io/grid_setup.hpp"
#include "src/flutter/flutter.hpp"

int main(int argc, char** argv) {
  hopf::MpiSession mpi(argc, argv);
  const hopf::Comm comm;
  hopf::Case c = hopf::read_case(argc > 1 ? argv[1] : "cases/naca0012_light.toml");  // or fill ModelParams by hand
  c.level = "coarse";
  c.flow.mach = 0.5;
  hopf::CoupledModel model = hopf::build_model(hopf::model_params(c), hopf::make_layout(hopf::case_grid(c), comm), comm);
  const hopf::HopfPoint p = hopf::solve_point(model, false);
  if (comm.root())
    std::printf("Hopf point: %s, Ubar = %.8f, omega = %.8f (omega/omega_alpha %.5f)\n", p.newton.reason.c_str(),
                p.state.mu, p.state.omega, p.omega_over_omega_alpha());
  for (double f : {0.98, 1.02}) {  // the flutter mode: of the eigenvalues nearest i omega*, the least stable
    const auto ev = hopf::eigen_near(model, f * p.state.mu, p.state.omega, 4);
    hopf::Eigenvalue best = ev.front();
    for (const hopf::Eigenvalue& e : ev)
      if (e.first > best.first) best = e;
    if (comm.root()) std::printf("  at %.2f Ubar*: eigenvalue %+.4e %+.6f i\n", f, best.first, best.second);
  }
  return p.converged() ? 0 : 1;
}
