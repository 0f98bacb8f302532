#pragma once
// The coupled model at one Mach number (paper section III): the steady equilibrium w0 of the Euler
// flow about the airfoil at rest (alpha = 0, w_s = 0) and the coupled fluid / pitch-plunge problem
// linearised about it (eq. 21, 22, 28). Everything the paper's section VII does at one Mach number
// starts here: the Hopf start, the Hopf point, the spectrum, time-marching responses.
#include <memory>
#include <vector>

#include "blocks/layout.hpp"
#include "src/flutter/aeroelastic.hpp"
#include "src/hopf/hopf_params.hpp"
#include "src/physics/flow_params.hpp"
#include "src/solvers/steady.hpp"
#include "src/structure/structure_params.hpp"

namespace hopf {

// What the coupled model depends on, owned by the modules that use each part.
struct ModelParams {
  FlowParams flow;            // [flow]: Mach number, gamma, far-field vortex
  StructureParams structure;  // [structure]: eq. (8)
  SteadyParams solver;        // [solver]: the steady solve and the scheme (MUSCL kappa, limiter)
  HopfParams hopf;            // [hopf]: start and Newton on R_A (eq. 26)
};

// The discretisation's settings for a flow: free stream, gamma, MUSCL scheme, far-field vortex.
FlowConfig flow_config(const FlowParams& flow, const SteadyParams& scheme);

// One progress line per steady step (rank 0 prints; the caller decides whether to call it).
void print_steady_step(const SteadyStep& s, double r0);

struct CoupledModel {
  ModelParams params;
  std::shared_ptr<const Layout> layout;  // the grid over the ranks (shared along a sweep)
  std::unique_ptr<Euler> euler;
  std::unique_ptr<Field> w0;             // the steady equilibrium
  SteadyResult steady;
  std::unique_ptr<AeroelasticProblem> problem;
  double problem_wall_s = 0;             // building the coupled problem (A_fs, A_sf, exact A_ff)

  const std::vector<Block>& grid() const { return layout->blocks(); }
  const Comm& comm() const { return euler->comm(); }
  int cells() const { return layout->cells(); }

  // A-layout vectors (this rank's fluid unknowns, then the structure on rank 0) to and from the
  // global layout (4 per cell by global cell id, then the 4 structural unknowns; on rank 0). Collective.
  std::vector<double> gather(const VectorXd& v) const;
  VectorXd scatter(std::vector<double> global) const;
  // The steady state in global layout on rank 0 (empty elsewhere). Collective.
  std::vector<double> gather_w0() const;
};

// The grid of blocks split over the ranks of comm (sub-blocks mapped by METIS).
std::shared_ptr<const Layout> make_layout(const std::vector<Block>& grid, const Comm& comm,
                                          const PartitionParams& partition = {});

// Solves the steady state (at least 12 orders and the binary128 polish: the Hopf system uses A at w0),
// from initial_state (global layout on rank 0) when given and from the free stream otherwise or when
// that fails, then builds the coupled problem. progress: a line per steady step on rank 0.
// Throws hopf::Error for an incidence other than 0 or when the steady solve fails. Collective.
CoupledModel build_model(const ModelParams& p, std::shared_ptr<const Layout> layout, const Comm& comm,
                         bool progress = false, const std::vector<double>* initial_state = nullptr);

}  // namespace hopf
