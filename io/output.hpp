#pragma once
// Result files: written to a new file, flushed and renamed over the old one, so an interrupted write
// never leaves a half-written result; JSON summaries; plots through gnuplot.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hopf {

// Creates the folder (and parents) if needed and locks it for this process (io/run_guard.hpp:
// claim_output_dir); throws naming the folder if another run holds it, if it cannot be written, or if
// it already holds results (a summary.json or checkpoint.h5) and overwrite is false.
void prepare_output_dir(const std::string& dir, bool overwrite);

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write);
void write_json(const std::string& path, const nlohmann::json& j);

class Comm;
// What a run cost the machine, for summary.json (collective; every rank gets the same object):
// peak resident memory per rank (max and sum over ranks, MiB) and the MPI figures of mpi_stats():
// seconds in MPI calls (max over ranks) and their share of wall_s, collective calls, halo exchanges,
// and per exchange the messages and bytes a rank sends (max over ranks).
nlohmann::json run_figures(const Comm& comm, double wall_s);

// A line plot as PNG through gnuplot: series of (x, y) with a title each. Returns false (with a
// warning on stderr) when gnuplot is not installed; the data files are written either way.
struct Series {
  std::string title;
  std::vector<double> x, y;
  std::string style = "lines";  // gnuplot style: lines, points, linespoints
};
struct PlotSpec {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  bool equal_axes = false;
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;  // both of a pair zero: automatic
  bool reverse_y = false;
};
bool plot_png(const std::string& png_path, const PlotSpec& spec);
// Several panels stacked vertically in one PNG.
bool plot_png(const std::string& png_path, const std::vector<PlotSpec>& panels);

}  // namespace hopf
