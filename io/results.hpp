#pragma once
// Result files of the flutter library's answers: a sweep's boundary (CSV, plot, JSON), a hopf sweep
// boundary.csv read back, time-marching histories and their summaries.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/output.hpp"
#include "src/flutter/response.hpp"
#include "src/flutter/sweep.hpp"

namespace hopf {

// DIR/boundary.csv, boundary.png and summary.json of a sweep (points in Mach order), rank 0 only.
// title: the section and case for the plot, e.g. "NACA0012, mu_s = 10, coarse grid".
struct SweepInfo {
  std::string case_path, level, title;
  double mu_s = 0;
  int ranks = 1;
  double wall_s = 0;
};
void write_boundary(const std::string& dir, const std::vector<SweepPoint>& points, const SweepInfo& info);

// The converged points of a hopf sweep boundary.csv (columns by name); throws naming the file and line.
std::vector<BoundaryPoint> read_boundary(const std::string& path);

// t, h, alpha, CL, CM, inner iterations and drop per real step.
void write_history(const std::string& path, const MarchResult& m);
nlohmann::json response_json(const Response& r);
// Pitch and plunge against time, one line per response.
std::vector<PlotSpec> response_plot(const std::vector<Response>& runs, const std::string& title);

}  // namespace hopf
