// Time marching against the Hopf point (issues 6 and 7), light case, M = 0.5:
//  1. the Hopf point (steady state, inverse power, Newton) and its cost;
//  2. time-step study: growth rate and frequency of the response at 1.02 Ubar* for dt = 0.5 ... 0.0625,
//     beside the Jacobian's critical eigenvalue there (inverse power iteration);
//  3. inner-tolerance study: the same at dt = 0.125 for 2, 3, 4, 6 orders per real step;
//  4. one time-marching flutter search (bisection from 0.95, 1.05 Ubar* to a 0.5% bracket) against
//     one Hopf point: the cost ratio, measured in the same run.
//   mpirun -n R build/bench/bench_march [--level coarse|medium] [--no-study] [OUT.json]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "bench/bench_common.hpp"
#include "blocks/cmesh.hpp"
#include "io/output.hpp"
#include "src/flutter/flutter.hpp"
#include "src/march/response_fit.hpp"
#include "src/march/time_march.hpp"
#include "src/solvers/steady.hpp"

using namespace hopf;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// One response at ubar from the model's steady state, cycles of 2 pi / omega (the library's respond).
Response run(CoupledModel& m, double ubar, const MarchParams& mp, double omega) {
  return respond(m, mp, ubar, steps_per_cycle(mp, omega), mp.cycles, false);
}

}  // namespace

int main(int argc, char** argv) {
  MpiSession mpi(argc, argv);
  const Comm comm;
  std::string level = "coarse", out;
  bool study = true;
  for (int k = 1; k < argc; ++k)
    if (!std::strcmp(argv[k], "--level") && k + 1 < argc) level = argv[++k];
    else if (!std::strcmp(argv[k], "--no-study")) study = false;
    else out = argv[k];
  if (out.empty()) out = "bench/results/march_" + level + "_np" + std::to_string(comm.size()) + ".json";
  ModelParams p;  // light case, M = 0.5, the defaults
  p.flow.mach = 0.5;
  p.hopf.ubar_start = 1.6311, p.hopf.omega_start = 0.75;
  const auto L = make_layout(coarsen(make_cmesh(Airfoil::naca4("naca0012"), MeshParams{}), level_stride(level)), comm);
  double t = now();
  CoupledModel model = build_model(p, L, comm);
  const SteadyResult& sr = model.steady;
  const double t_steady = now() - t - model.problem_wall_s;  // the coupled problem's set-up counts to the Hopf point
  t = now();
  const HopfPoint pt = solve_point(model, false);
  const HopfState& hs = pt.state;
  const HopfResult& hr = pt.newton;
  const HopfParams& hp = p.hopf;
  const double t_hopf = now() - t + model.problem_wall_s;
  if (comm.root())
    std::printf("light case, M = 0.5, %s grid (%d cells), %d ranks\nsteady %.2f s (%s); Hopf point Ubar* = %.6f, "
                "omega = %.6f, %.2f s (%s, %d Newton steps)\n",
                level.c_str(), L->cells(), comm.size(), t_steady, sr.reason.c_str(), hs.mu, hs.omega, t_hopf,
                hr.reason.c_str(), hr.iterations);
  nlohmann::json j = {{"benchmark", "march"}, {"level", level}, {"cells", L->cells()}, {"ranks", comm.size()},
                      {"machine", bench::machine()}, {"mach", 0.5}, {"mu_s", 10.0},
                      {"hopf", {{"ubar", hs.mu}, {"omega", hs.omega}, {"wall_s", t_hopf}, {"newton_iterations", hr.iterations}}},
                      {"steady_wall_s", t_steady}};
  auto row = [&](const char* what, double value, const Response& r) {
    if (comm.root())
      std::printf("%-14s %8g  %+.5e  %.6f  %6.2f  %5d  %8.2f\n", what, value, r.fit.growth_rate, r.fit.frequency,
                  double(r.run.inner_iterations) / std::max<size_t>(1, r.run.history.size() - 1), r.run.steps_not_converged,
                  r.run.wall_s);
    return nlohmann::json{{what, value}, {"growth_rate", r.fit.growth_rate}, {"frequency", r.fit.frequency},
                          {"fit_ok", r.fit.ok}, {"inner_per_step", double(r.run.inner_iterations) / std::max<size_t>(1, r.run.history.size() - 1)},
                          {"steps_not_converged", r.run.steps_not_converged}, {"wall_s", r.run.wall_s}};
  };
  if (study) {
    HopfState at = hs;
    at.mu = 1.02 * hs.mu;
    const PowerResult ev = inverse_power(*model.problem, hs.omega, at, hp);
    if (comm.root())
      std::printf("\nresponses at 1.02 Ubar* = %.6f; critical eigenvalue there %+.5e %+.6f i\n%-14s %8s  %12s  %8s  %6s  %5s  %8s\n",
                  at.mu, ev.re, ev.im, "study", "value", "growth", "freq", "inner", "unconv", "wall_s");
    nlohmann::json dts = nlohmann::json::array(), inner = nlohmann::json::array();
    for (double dt : {0.5, 0.25, 0.125, 0.0625}) {
      MarchParams mp;
      mp.dt = dt;
      dts.push_back(row("dt", dt, run(model, at.mu, mp, hs.omega)));
    }
    for (double d : {2.0, 3.0, 4.0, 6.0}) {
      MarchParams mp;
      mp.inner_drop = d;
      inner.push_back(row("inner_drop", d, run(model, at.mu, mp, hs.omega)));
    }
    for (double a : {0.1, 0.01, 0.001}) {
      MarchParams mp;
      mp.pitch_deg = a;
      j["amplitude_study"].push_back(row("pitch_deg", a, run(model, at.mu, mp, hs.omega)));
    }
    j["eigenvalue_at_1.02"] = {ev.re, ev.im};
    j["dt_study"] = dts;
    j["inner_drop_study"] = inner;
  }
  // one flutter search by time marching, the defaults
  const MarchParams mp;
  t = now();
  long long inner_total = 0;
  const BracketResult br = bisect_flutter(0.95 * hs.mu, 1.05 * hs.mu, mp.bracket_width, [&](double u) {
    const Response r = run(model, u, mp, hs.omega);
    inner_total += r.run.inner_iterations;
    if (comm.root()) std::printf("  bracket run Ubar %.6f: growth %+.5e (%.1f s)\n", u, r.fit.growth_rate, r.run.wall_s);
    return r.fit.ok && r.run.ok ? r.fit.growth_rate : NAN;
  });
  const double t_bracket = now() - t;
  if (comm.root())
    std::printf("\nflutter search by time marching: %s, Ubar = %.6f (Hopf %.6f, %+.3f%%), %zu responses, %.1f s\n"
                "cost ratio time-marching search / Hopf point: %.1f (with the steady state in both: %.1f)\n",
                br.reason.c_str(), br.ubar_flutter, hs.mu, 100 * (br.ubar_flutter / hs.mu - 1), br.runs.size(), t_bracket,
                t_bracket / t_hopf, (t_bracket + t_steady) / (t_hopf + t_steady));
  j["bracket"] = {{"ok", br.ok}, {"ubar_flutter", br.ubar_flutter}, {"runs", br.runs.size()}, {"wall_s", t_bracket},
                  {"inner_iterations", inner_total}, {"ratio_to_hopf", t_bracket / t_hopf},
                  {"ratio_with_steady", (t_bracket + t_steady) / (t_hopf + t_steady)}};
  if (comm.root()) {
    write_json(out, j);
    std::printf("wrote %s\n", out.c_str());
  }
  return 0;
}
