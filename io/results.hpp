#pragma once
// Result files of the flutter library's answers: a sweep's boundary (CSV, plot, JSON), a hopf sweep
// boundary.csv read back, time-marching histories and their summaries.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/output.hpp"
#include "src/flutter/response.hpp"
#include "src/flutter/sweep.hpp"
#include "src/hopf/continuation.hpp"
#include "src/flutter/vg.hpp"

namespace hopf {

// DIR/boundary.csv, boundary.png and summary.json of a sweep (points in Mach order), rank 0 only.
// title: the section and case for the plot, e.g. "NACA0012, mu_s = 10, coarse grid".
struct SweepInfo {
  std::string case_path, level, title;
  double mu_s = 0;
  int ranks = 1;
  double wall_s = 0;
  // hopf trace: the points stay in trace order (the curve may turn back in Mach), boundary.csv gains the
  // arclength, the plot and summary.json the folds; DIR/folds.csv is written beside them
  bool trace = false;
  std::vector<CurveFold> folds{};
  bool reached_end = false;
  std::string reason{};
};
void write_boundary(const std::string& dir, const std::vector<SweepPoint>& points, const SweepInfo& info);

// The first Lyapunov coefficient's summary keys (hopf point --lyapunov, each sweep point with
// sweep.lyapunov): lyapunov_l1, criticality, dreal_dubar, lco_pitch/plunge_amplitude_coefficient,
// lyapunov_step_sensitivity, lyapunov_wall_s.
nlohmann::json criticality_json(double l1, double step_sensitivity, double dreal_dubar, double pitch_coefficient,
                                double plunge_coefficient, double wall_s);

// The converged points of a hopf sweep boundary.csv (columns by name); throws naming the file and line.
std::vector<BoundaryPoint> read_boundary(const std::string& path);

// BASE.csv (one row per Ubar and mode) and BASE.png (damping and frequency against Ubar, one line per
// mode, the crossings marked) of a damping diagram, rank 0 only, e.g. base DIR/vg; the crossings and
// the run's figures as JSON (for summary.json). title: the section, case, Mach number and grid.
nlohmann::json write_vg(const std::string& base, const VgDiagram& d, const std::string& title);

// t, h, alpha, CL, CM, inner iterations and drop per real step.
void write_history(const std::string& path, const MarchResult& m);
nlohmann::json response_json(const Response& r);
// Pitch and plunge against time, one line per response.
std::vector<PlotSpec> response_plot(const std::vector<Response>& runs, const std::string& title);

}  // namespace hopf
