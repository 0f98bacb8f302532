#pragma once
// The coupled model at one Mach number (paper section III): the steady equilibrium w0 of the Euler
// flow about the airfoil at rest (alpha = 0, w_s = 0) and the coupled fluid / pitch-plunge problem
// linearised about it (eq. 21, 22, 28). Everything the paper's section VII does at one Mach number
// starts here: the Hopf start, the Hopf point, the spectrum, time-marching responses.
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "blocks/layout.hpp"
#include "src/flutter/aeroelastic.hpp"
#include "src/flutter/statics.hpp"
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

// Seconds since t (wall clock).
inline double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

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
  // The equilibrium the problem is linearised about. symmetric: the paper's (w_s0 = 0 at every Ubar: zero
  // incidence, a section whose loads at rest vanish). Otherwise the static one at equilibrium_ubar
  // (solve_static), which moves with Ubar.
  bool symmetric = true;
  Eigen::Vector4d ws0 = Eigen::Vector4d::Zero();
  double equilibrium_ubar = 0;           // 0 where symmetric
  StaticResult statics;                  // the last static solve (not symmetric)
  // The static margin (StaticResult::margin) of the current equilibrium: set by a static solve with its
  // stiffness and after a Hopf point on the general system (NaN where not computed, or symmetric).
  double static_margin = NAN;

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

// Where a model's equilibrium starts: the Ubar of a deflected one (0: hopf.ubar_start, or linear
// theory's estimate where that is 0), the structure's first guess, and the Mach number the initial
// flow state was solved at (0: the model's own; another: the state is first moved to the model's
// scales, rebase_mach in physics/gas.hpp).
struct EquilibriumStart {
  double ubar = 0;
  Eigen::Vector4d ws = Eigen::Vector4d::Zero();
  double mach = 0;
};

// Solves the steady state (at least 12 orders and the binary128 polish: the Hopf system uses A at w0),
// from initial_state (global layout on rank 0) when given and from the free stream otherwise or when
// that fails, then builds the coupled problem. The model is symmetric where the incidence is 0, the
// section at rest carries no load (|C_l|, |C_m| <= kSymmetricLoad) and hopf.system is "auto"; otherwise
// the static equilibrium at eq.ubar is solved (solve_static) and the problem built about it.
// progress: a line per steady step on rank 0. Throws hopf::Error when a solve fails. Collective.
CoupledModel build_model(const ModelParams& p, std::shared_ptr<const Layout> layout, const Comm& comm,
                         bool progress = false, const std::vector<double>* initial_state = nullptr,
                         const EquilibriumStart& eq = {});

// The model about its static equilibrium at ubar (build_model with eq.ubar = ubar); a symmetric one stays
// at w_s = 0, with its loads and aerodynamic stiffness there in m.statics. Collective.
CoupledModel static_model(const ModelParams& p, std::shared_ptr<const Layout> layout, const Comm& comm, double ubar,
                          bool progress = false);

// Loads at rest below which a section at zero incidence is taken as symmetric.
constexpr double kSymmetricLoad = 1e-10;

// The Ubar a deflected model's equilibrium is first solved at: hopf.ubar_start, else linear theory's.
double equilibrium_start_ubar(const ModelParams& p);

// Throws hopf::Error naming `what` where m is not symmetric (the commands not yet written for a
// deflected equilibrium).
void require_symmetric(const CoupledModel& m, const std::string& what);

// m.problem linearised about m.w0 and m.ws0, on the Euler grid as it is (moved by m.ws0 where deflected).
void rebuild_problem(CoupledModel& m);

// The static margin (StaticResult::margin) of m's current equilibrium (a Hopf point's on the general
// system) at ubar: one fluid solve; also stored in m.static_margin. Collective.
double equilibrium_margin(CoupledModel& m, double ubar);

// Moves the model's equilibrium to Ubar (a symmetric model: nothing to do); stiffness: also the
// aerodynamic stiffness in m.statics (one more fluid solve). Collective.
void set_equilibrium_ubar(CoupledModel& m, double ubar, bool progress = false, bool stiffness = true);

}  // namespace hopf
