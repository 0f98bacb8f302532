#pragma once
// Shared by hopf point, spectrum, export: the steady equilibrium at the case's Mach number (alpha = 0,
// structure at rest) and the coupled problem linearised about it.
#include <memory>

#include "cases/app/commands.hpp"
#include "src/hopf/aeroelastic.hpp"
#include "src/hopf/hopf_solver.hpp"
#include "src/solvers/steady.hpp"

namespace hopf {

struct AeroSetup {
  Case c;
  std::vector<Block> grid;
  std::shared_ptr<Layout> layout;
  std::unique_ptr<Euler> euler;
  std::unique_ptr<Field> w0;
  SteadyResult steady;
  std::unique_ptr<AeroelasticProblem> problem;
  double problem_wall_s = 0;  // building the coupled problem after the steady solve (A_fs, A_sf columns)
};

FlowConfig flow_config(const Case& c);
void print_steady_step(const SteadyStep& s, double r0);

// Runs the steady solve (converged by at least 12 orders: the Hopf system uses A at w0), from
// initial_state (global layout, rank 0) when given and from the free stream otherwise or when that
// fails, and builds the coupled problem. Throws hopf::Error when the steady solve fails.
AeroSetup setup_aeroelastic(const Case& c, const Comm& comm, bool progress,
                            const std::vector<double>* initial_state = nullptr,
                            std::shared_ptr<Layout> layout = nullptr);  // reuse a grid layout (sweeps)

// The Hopf start at one Mach number: hopf.ubar_start / omega_start (or the linear estimate) and the
// eigenvector by inverse power iteration (cmd_point.cpp).
HopfState start_state(AeroSetup& s, const Comm& comm, PowerResult* power_out);

// A restart where continuation fails (a mode switch: another mode becomes critical): Ubar is scanned
// upwards in steps of 5% from a stable Ubar at or below 0.6 times the last point's (found by steps of
// 1/1.25 downwards, to 0.02 times it); at each the least stable oscillating
// eigenvalue is found by shift-invert Arnoldi (eigen_near); the state at the first crossing of the
// imaginary axis starts Newton (cmd_point.cpp).
HopfState spectral_start(AeroSetup& s, double ubar, const Comm& comm, PowerResult* chosen = nullptr);

// The largest real part among the oscillating eigenvalues (imaginary part above 0.05 w_alpha) nearest
// i 0.4 w_alpha and i w_alpha at Ubar (10 each), and its imaginary part; -1e300 when none. Collective.
double least_stable_real_part(AeroSetup& s, double ubar, double* im = nullptr);

// Eigenvalues (re, im >= 0) of the exact coupled A at Ubar nearest i * shift, on every rank. Collective.
std::vector<std::pair<double, double>> eigen_near(AeroSetup& s, double ubar, double shift, int nev, const Comm& comm);

// A-layout vectors (this rank's fluid unknowns, then the structure on rank 0) to and from the global
// layout (4 per cell by global cell id, then the 4 structural unknowns; rank 0). Collective.
std::vector<double> gather_a(AeroSetup& s, const VectorXd& v);
VectorXd scatter_a(AeroSetup& s, std::vector<double> global);

// The dense exact coupled Jacobian A (cells x 4 + 4 unknowns, global order, structure last) on rank 0.
Eigen::MatrixXd dense_coupled_jacobian(AeroSetup& s, double ubar);

}  // namespace hopf
