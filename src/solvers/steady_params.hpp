#pragma once
// Implicit pseudo-time steady solver settings (case file section [solver]).
#include "blocks/keys.hpp"
#include "src/linalg/krylov.hpp"
#include "src/linalg/multilevel.hpp"

namespace hopf {

struct SteadyParams {
  double cfl_start = 5.0;         // first pseudo-time CFL number
  double cfl_max = 1e6;           // ceiling of the switched-evolution-relaxation ramp
  double residual_drop = 10.0;    // orders of magnitude to converge the residual by
  int max_steps = 300;            // nonlinear steps at most
  KrylovMethod krylov = KrylovMethod::tfqmr;
  int gmres_restart = 30;         // GMRES(m) (krylov = gmres)
  double linear_tolerance = 0.1;  // relative residual of each linear solve
  int max_linear_iterations = 1000;  // xxfine M 0.9 needs 270-350 from CFL 1e4 on (docs/numerics.md)
  double muscl_kappa = 1.0 / 3.0; // 1/3 (third-order upwind-biased, the default: README) or 0 (Fromm)
  double limiter_k = 5.0;         // Van Albada eps = (limiter_k h)^3 q_ref^2 per face; 0: fixed eps 1e-6
  double contact_band = 0.0;      // Osher's contact path blended over |q*| < band a; 0: switched (experiment)
  double sonic_band = 0.0;        // Osher's sonic switches smoothed over |lambda| < band a; 0: switched (experiment)
  double shock_dissipation = 0.0; // k2 of the sensor-switched shock dissipation (src/physics/shock_dissipation.hpp); 0: none
  double shock_sensor = 0.02;     // its sensor's threshold theta
  double shock_sensor_mach = 0.0; // its Mach gate (experiment: docs/validation.md s15): on where a stencil cell's local Mach number exceeds about this; 0: off
  double limiter_switch = 0.0;    // theta of the limiter switch's pressure sensor (src/physics/muscl.hpp): the limiter acts at shocks only; 0: everywhere
  double limiter_switch_mach = 0.0;  // its Mach gate; 0: none
  int first_order_steps = 0;      // steps with first-order fluxes before MUSCL is switched on
  bool newton_krylov = true;      // Krylov on the exact Jacobian, Abar only in the preconditioner
  Preconditioner preconditioner = Preconditioner::automatic;  // of the linear solves (src/linalg/multilevel.hpp)
  int multilevel_levels = 5;      // levels of the multilevel cycle, the cells included
  int multilevel_overlap = 0;     // k > 0: each rank's smoothers also factor k layers of the neighbours' rows
  bool polish = false;            // once converged, go on while a step still halves |R| (to round-off),
  int extended_polish_steps = 2;  // then at most this many Newton steps on the binary128 residual (0: none),
                                  // fewer once a step's update is exact to an ulp (solve_steady)
};

template <class V>
void visit_keys(SteadyParams& p, V& v) {  // [solver]
  v.real("cfl_start", p.cfl_start, "first pseudo-time CFL number", positive());
  v.real("cfl_max", p.cfl_max, "ceiling of the CFL ramp (switched evolution relaxation)", positive());
  v.real("residual_drop", p.residual_drop, "orders to converge the steady residual by (12 at least for the Hopf commands)",
         half_open(0, 16));
  v.integer("max_steps", p.max_steps, "nonlinear steps at most", at_least(1));
  v.choice("krylov", p.krylov, "Krylov method of the linear solves", kKrylovNames);
  v.integer("gmres_restart", p.gmres_restart, "krylov = gmres: Krylov vectors kept before GMRES restarts (m of GMRES(m))",
            at_least(1), kNoFingerprint);
  v.real("linear_tolerance", p.linear_tolerance, "relative residual of each linear solve", open(0, 1));
  v.integer("max_linear_iterations", p.max_linear_iterations, "Krylov iterations per solve at most", at_least(1));
  v.real("muscl_kappa", p.muscl_kappa, "MUSCL kappa: 1/3 third-order upwind-biased, 0 Fromm", closed(-1, 1));
  v.real("limiter_k", p.limiter_k, "Van Albada eps = (limiter_k h)^3 q_ref^2 per face; 0: fixed eps 1e-6", closed(0, 100));
  v.real("contact_band", p.contact_band,
         "experiment: Osher's contact path blended over |q*| < band a instead of switched; 0: switched (docs/validation.md s10)",
         closed(0, 0.5));
  v.real("sonic_band", p.sonic_band,
         "experiment: Osher's sonic switches (an acoustic path's eigenvalue through zero) smoothed over |lambda| < band a, the flux "
         "C3 there instead of C1 (docs/validation.md s15); 0: switched", closed(0, 0.5));
  v.real("shock_dissipation", p.shock_dissipation,
         "k2 of the pressure-sensor shock dissipation that spreads a shock over several cells (docs/numerics.md); 0: none",
         closed(0, 4));
  v.real("shock_sensor", p.shock_sensor, "threshold theta of the shock dissipation's pressure sensor", open(0, 1));
  v.real("shock_sensor_mach", p.shock_sensor_mach,
         "experiment: the shock dissipation acts only where a stencil cell's local Mach number exceeds about this (a smooth step "
         "(M / this)^40 / (1 + (M / this)^40)), so not at a subsonic stagnation point; 0: everywhere", closed(0, 1.5));
  v.real("limiter_switch", p.limiter_switch,
         "experiment: Van Albada's limiter acts only where a pressure sensor with this threshold sees a shock, smooth flow is "
         "reconstructed unlimited (docs/validation.md s15); 0: the limiter acts everywhere", closed(0, 1));
  v.real("limiter_switch_mach", p.limiter_switch_mach,
         "experiment: the limiter switch's Mach gate, on where a stencil cell's local Mach number exceeds about this; 0: none",
         closed(0, 1.5));
  v.integer("first_order_steps", p.first_order_steps, "steps with first-order fluxes before MUSCL", at_least(0, "must not be negative"));
  v.boolean("newton_krylov", p.newton_krylov, "Krylov on the exact Jacobian, the modified-order one preconditioning");
  v.choice("preconditioner", p.preconditioner,
           "of the linear solves: bilu0 (block ILU(0)), multilevel (agglomeration multigrid, BILU(0) smoothing), auto (multilevel from 32768 cells: xfine and finer)",
           kPreconditionerNames, kNoFingerprint);
  v.integer("multilevel_levels", p.multilevel_levels, "levels of the multilevel cycle, the cells included", at_least(2),
            kNoFingerprint);
  v.integer("multilevel_overlap", p.multilevel_overlap, kOverlapKeyText, closed(0, 4), kNoFingerprint);
}

void check(const SteadyParams& p);  // the ranges, and cfl_max >= cfl_start

}  // namespace hopf
