#include "io/convergence.hpp"

#include <cmath>
#include <filesystem>
#include <ostream>

#include "io/output.hpp"

namespace hopf {

namespace {

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json band_json(const GridConvergence& g) {
  return {{"extrapolated", number(g.extrapolated)}, {"observed_order", number(g.observed_order)}, {"gci", number(g.gci)},
          {"low", number(g.low)}, {"high", number(g.high)}, {"convergence", g.kind}};
}

}  // namespace

void write_convergence(const std::string& dir, const LevelSweeps& s, const std::string& title, const nlohmann::json& extra) {
  namespace fs = std::filesystem;
  const std::vector<ConvergencePoint> table = convergence_table(s);
  write_file_atomic((fs::path(dir) / "convergence.csv").string(), [&](std::ostream& f) {
    f.precision(15);
    f << "mach";
    for (const std::string& l : s.levels) f << ",ubar_" << l;
    f << ",ubar_extrapolated,observed_order,gci,gci_relative,ubar_low,ubar_high,convergence,max_mach,formal_order";
    for (const std::string& l : s.levels) f << ",omega_" << l;
    f << ",omega_extrapolated,omega_gci\n";
    for (const ConvergencePoint& c : table) {
      const GridConvergence& u = c.ubar_band;
      const double finest = c.ubar.back();
      f << c.mach;
      for (double x : c.ubar) f << "," << x;
      f << "," << u.extrapolated << "," << u.observed_order << "," << u.gci << "," << u.gci / finest << "," << u.low << ","
        << u.high << "," << (u.kind == "two levels" ? "two_levels" : u.kind) << "," << c.max_mach << "," << c.formal_order;
      for (double x : c.omega) f << "," << x;
      f << "," << c.omega_band.extrapolated << "," << c.omega_band.gci << "\n";
    }
  });
  std::vector<Series> series;
  for (size_t l = 0; l < s.levels.size(); ++l) {
    Series lv{s.levels[l], {}, {}, "linespoints"};
    for (const ConvergencePoint& c : table)
      if (std::isfinite(c.ubar[l])) lv.x.push_back(c.mach), lv.y.push_back(c.ubar[l]);
    series.push_back(std::move(lv));
  }
  Series ext{"Richardson extrapolate", {}, {}, "lines lw 3"}, lo{"band: finest -+ GCI", {}, {}, "lines dt 2 lc rgb 'black'"},
      hi{"", {}, {}, "lines dt 2 lc rgb 'black'"};
  for (const ConvergencePoint& c : table) {
    if (!std::isfinite(c.ubar_band.gci)) continue;
    ext.x.push_back(c.mach), ext.y.push_back(c.ubar_band.extrapolated);
    lo.x.push_back(c.mach), lo.y.push_back(c.ubar_band.low);
    hi.x.push_back(c.mach), hi.y.push_back(c.ubar_band.high);
  }
  for (Series* x : {&ext, &lo, &hi})
    if (!x->x.empty()) series.push_back(*x);
  plot_png((fs::path(dir) / "convergence.png").string(),
           PlotSpec{"Flutter boundary and its grid convergence band: " + title, "Mach", "Ubar", series});
  nlohmann::json points = nlohmann::json::array();
  for (const ConvergencePoint& c : table) {
    nlohmann::json u = nlohmann::json::object(), w = nlohmann::json::object();
    for (size_t l = 0; l < s.levels.size(); ++l) u[s.levels[l]] = number(c.ubar[l]), w[s.levels[l]] = number(c.omega[l]);
    points.push_back({{"mach", c.mach}, {"ubar", u}, {"omega", w}, {"max_mach", number(c.max_mach)},
                      {"formal_order", c.formal_order}, {"ubar_band", band_json(c.ubar_band)},
                      {"omega_band", band_json(c.omega_band)}});
  }
  nlohmann::json summary = extra;
  summary.update({{"command", "sweep --levels"}, {"levels", s.levels}, {"points", points},
                  {"refinement_ratio", 2},
                  {"safety_factor", {{"three_levels", kGciSafetyThree}, {"two_levels", kGciSafetyTwo}}}});
  write_json((fs::path(dir) / "summary.json").string(), summary);
}

}  // namespace hopf
