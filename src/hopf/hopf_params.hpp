#pragma once
// Settings of the Hopf solve (case file section [hopf]).
#include "blocks/keys.hpp"
#include "src/linalg/krylov.hpp"
#include "src/linalg/multilevel.hpp"

namespace hopf {

// The left-hand side of Newton on R_A: eq. (20) with the exact A (Abar in the preconditioner), or
// eq. (27) with Abar (the paper's modified Newton).
enum class HopfLhs { exact, modified };
inline constexpr const char* kHopfLhsNames[] = {"exact", "modified"};
inline const char* name(HopfLhs l) { return kHopfLhsNames[int(l)]; }

// A x products on the right-hand side: exact (the assembled exact A_ff), dual (matrix-free dual
// numbers, the same to round-off) or fd (central differences, eq. 23).
enum class Products { exact, dual, fd };
inline constexpr const char* kProductsNames[] = {"exact", "dual", "fd"};
inline const char* name(Products p) { return kProductsNames[int(p)]; }

// hopf point's start (hopf.sequenced): from the Hopf points of coarser grids (grid sequencing,
// solve_point_sequenced), not; or auto: sequenced on grids of kSequencedFromCells cells and more (fine and
// finer), where inverse power on the grid itself costs most of the point and gives Newton no start it
// converges from at M 0.9 on xfine and at 1 deg, M 0.75 on fine (bench/README.md). In a case file true and false
// are the booleans (as before auto existed) or these names.
enum class Sequencing { off, on, automatic };
inline constexpr const char* kSequencingNames[] = {"false", "true", "auto"};
constexpr int kSequencedFromCells = 16384;
// Which Hopf system: automatic: the paper's reduced one (eq. 19) where the equilibrium does not move
// with Ubar (zero incidence, a section at rest without load), the general one (the equilibrium's
// unknowns too) otherwise; general: the general one always.
enum class HopfSystem { automatic, general };
inline constexpr const char* kHopfSystemNames[] = {"auto", "general"};
inline const char* name(HopfSystem s) { return kHopfSystemNames[int(s)]; }

struct HopfParams {
  double ubar_start = 0.0;        // starting Ubar; 0: from linear quasi-steady theory
  double omega_start = 0.0;       // starting omega (U t / c time); 0: from linear quasi-steady theory
  int max_iterations = 40;        // Newton steps (eq. 26) at most
  double residual_drop = 8.0;     // orders to reduce |R_A| by, from max(start, omega |P|) (or round-off)
  double relaxation = 1.0;        // psi in (0, 1]
  HopfLhs lhs = HopfLhs::exact;
  Products products = Products::exact;
  double linear_tolerance = 1e-3; // relative residual of a Newton step's linear solve (the tightest with forcing)
  bool forcing = true;            // inexact Newton: looser linear solves while |R_A| is large (forcing_term)
  int max_linear_iterations = 400;
  KrylovMethod krylov = KrylovMethod::tfqmr;
  int gmres_restart = 100;        // GMRES(m) of the bordered solves (krylov = gmres): 40 stalls xfine's inverse power
  Preconditioner preconditioner = Preconditioner::automatic;  // of the fluid part of the bordered solves
  int multilevel_levels = 5;
  int multilevel_overlap = 0;     // as solver.multilevel_overlap
  int power_iterations = 3;       // inverse power steps (eq. 29-30) at most: a start for Newton (bench_solvers)
  double power_tolerance = 1e-5;  // relative residual of each inverse power solve
  bool omit_upper = false;        // Fig. 3 experiment: drop + omega I from the left-hand side
  bool omit_lower = false;        // ... drop - omega I
  double lyapunov_step = 1e-3;    // difference step of l1's second and third derivatives (state units, radians)
  Sequencing sequenced = Sequencing::automatic;  // hopf point: start from the points of coarser grids
  HopfSystem system = HopfSystem::automatic;
  // Not a case key: a point solved only as the start of a finer grid's (the coarser grids of a
  // sequenced point, solve_point_sequenced): |R_A| down by kStartResidualDrop orders at most and Ubar's
  // remaining error, estimated as its last change times the last fall of |R_A|, below kStartSettled
  // relative; not polished to round-off (successive grids' points differ by 1e-4 to 1e-3).
  bool start_only = false;
};
// The Krylov settings of a bordered (or fluid) solve to relative residual rtol: method, GMRES restart, iteration limit.
inline KrylovParams krylov_params(const HopfParams& p, double rtol) {
  KrylovParams k;
  k.method = p.krylov;
  k.restart = p.gmres_restart;
  k.rtol = rtol;
  k.max_iterations = p.max_linear_iterations;
  return k;
}

constexpr double kStartResidualDrop = 6.0;
constexpr double kStartSettled = 1e-6;

template <class V>
void visit_keys(HopfParams& p, V& v) {  // [hopf]
  v.real("ubar_start", p.ubar_start, "Ubar to start from at the first Mach number; 0: linear quasi-steady theory",
         at_least(0, "must be positive (or 0 for linear theory)"), kNoFingerprint);
  v.real("omega_start", p.omega_start, "omega to start from (U t / c time); 0: linear quasi-steady theory",
         at_least(0, "must be positive (or 0 for linear theory)"), kNoFingerprint);
  v.integer("max_iterations", p.max_iterations, "Newton steps (eq. 26) at most", at_least(1));
  v.real("residual_drop", p.residual_drop, "orders to reduce |R_A| by, counted from the larger of the start's and omega |P| (or to round-off)", half_open(0, 16));
  v.real("relaxation", p.relaxation, "Newton relaxation psi (eq. 26)", half_open(0, 1));
  v.choice("lhs", p.lhs, "exact: eq. (20), Abar preconditioning; modified: eq. (27)", kHopfLhsNames);
  v.choice("products", p.products, "A x on the right-hand side: exact assembled, dual numbers, or eq. (23)", kProductsNames);
  v.real("linear_tolerance", p.linear_tolerance,
         "relative residual of each Newton step's linear solve (with forcing: of the steps near the point, looser before)", open(0, 1));
  v.boolean("forcing", p.forcing,
            "inexact Newton (Eisenstat-Walker): linear solves from 0.1, tightening as R_A falls, to linear_tolerance; false: every step to linear_tolerance",
            kNoFingerprint);
  v.integer("max_linear_iterations", p.max_linear_iterations, "Krylov iterations per solve at most", at_least(1));
  v.choice("krylov", p.krylov, "Krylov method of the bordered solves", kKrylovNames);
  v.integer("gmres_restart", p.gmres_restart, "krylov = gmres: Krylov vectors kept before GMRES restarts (m of GMRES(m))",
            at_least(1), kNoFingerprint);
  v.choice("preconditioner", p.preconditioner,
           "of the bordered solves' fluid part (the border by its Schur complement either way): bilu0, multilevel, auto (multilevel from 32768 cells: xfine and finer)",
           kPreconditionerNames, kNoFingerprint);
  v.integer("multilevel_levels", p.multilevel_levels, "levels of the multilevel cycle, the cells included", at_least(2),
            kNoFingerprint);
  v.integer("multilevel_overlap", p.multilevel_overlap, kOverlapKeyText, closed(0, 4), kNoFingerprint);
  v.integer("power_iterations", p.power_iterations, "inverse power steps (eq. 29-30) at most", at_least(1), kNoFingerprint);
  v.real("power_tolerance", p.power_tolerance, "relative residual of each inverse power solve", open(0, 1), kNoFingerprint);
  v.boolean("omit_upper", p.omit_upper, "Fig. 3 experiment: drop + omega I from the left-hand side");
  v.boolean("omit_lower", p.omit_lower, "Fig. 3 experiment: drop - omega I from the left-hand side");
  v.real("lyapunov_step", p.lyapunov_step,
         "difference step of the first Lyapunov coefficient's 2nd/3rd derivatives (state units, radians; docs/validation.md s10)",
         half_open(0, 0.1), kNoFingerprint);
  v.choice("system", p.system, "auto: the paper's reduced system where the equilibrium does not move with Ubar; general: always the one with the equilibrium's unknowns", kHopfSystemNames);
  v.choice("sequenced", p.sequenced,
           "point: start from the Hopf points of coarser grids (grid sequencing: no inverse power on the finer ones); auto: from 16384 cells (fine and finer)",
           kSequencingNames, kNoFingerprint);
}

void check(const HopfParams& p);

}  // namespace hopf
