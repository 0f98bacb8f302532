#include "io/results.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "blocks/error.hpp"
#include "src/flutter/lyapunov.hpp"

namespace hopf {

namespace {
// a point's outcome in boundary.csv and summary.json: a Hopf point, a finding (the spectral restart found
// no crossing to start from: no flutter onset within its scan), or a solver failure
const char* outcome(const SweepPoint& p) { return p.converged ? "converged" : p.no_onset ? "no_onset" : "failed"; }
}  // namespace

void write_boundary(const std::string& dir, const std::vector<SweepPoint>& unsorted, const SweepInfo& info) {
  namespace fs = std::filesystem;
  // the step control finishes inserted points late; a trace keeps its order along the curve
  const std::vector<SweepPoint> pts = info.trace ? unsorted : by_mach(unsorted);
  bool with_l1 = false;  // sweep.lyapunov: the criticality columns, keys and plot panel
  bool with_eq = false;  // at incidence: the static equilibrium of each point
  for (const SweepPoint& p : pts) with_l1 = with_l1 || p.has_lyapunov, with_eq = with_eq || !p.equilibrium.empty();
  write_file_atomic((fs::path(dir) / "boundary.csv").string(), [&](std::ostream& f) {
    f.precision(15);
    f << "mach,ubar,omega,omega_over_omega_alpha,flutter_speed_index,newton_iterations,converged,seconds";
    if (with_l1) f << ",lyapunov_l1,criticality,dreal_dubar,lco_pitch_amplitude_coefficient,lco_plunge_amplitude_coefficient";
    if (with_eq) f << ",equilibrium_alpha_deg,equilibrium_h,equilibrium_static_margin";
    f << ",plunge_pitch_ratio,plunge_phase_deg";
    if (info.trace) f << ",arclength,station";
    f << ",outcome\n";
    for (const SweepPoint& p : pts) {
      f << p.mach << "," << p.ubar << "," << p.omega << "," << p.omega * p.ubar / 2 << "," << p.ubar / std::sqrt(info.mu_s)
        << "," << p.newton_iterations << "," << (p.converged ? 1 : 0) << "," << p.wall_s;
      if (with_l1 && p.has_lyapunov)
        f << "," << p.lyapunov_l1 << "," << p.criticality() << "," << p.dreal_dubar << "," << p.lco_pitch_amplitude_coefficient
          << "," << p.lco_plunge_amplitude_coefficient;
      else if (with_l1)
        f << ",nan,,nan,nan,nan";
      if (with_eq && p.equilibrium.size() == 4)
        f << "," << p.equilibrium[2] * 180 / M_PI << "," << p.equilibrium[0] << "," << p.static_margin;
      else if (with_eq) f << ",nan,nan,nan";
      const ModeMix mix = mode_mix(p);
      f << "," << mix.plunge_pitch_ratio << "," << mix.plunge_phase_deg;
      if (info.trace) f << "," << p.arclength << "," << (p.trace_station ? 1 : 0);
      f << "," << outcome(p) << "\n";
    }
  });
  Series u{"Ubar (Hopf)", {}, {}, "linespoints"}, w{"omega / omega_alpha", {}, {}, "linespoints"},
      fail{"failed", {}, {}, "points"}, none{"no flutter onset found (NO ONSET)", {}, {}, "points pt 9 ps 1.5"};
  for (const SweepPoint& p : pts) {
    if (!p.converged) {
      Series& s = p.no_onset ? none : fail;
      s.x.push_back(p.mach), s.y.push_back(0.0);
      continue;
    }
    u.x.push_back(p.mach), u.y.push_back(p.ubar);
    w.x.push_back(p.mach), w.y.push_back(p.omega * p.ubar / 2);
  }
  std::vector<Series> top{u};
  if (!fail.x.empty()) top.push_back(fail);
  if (!none.x.empty()) top.push_back(none);
  if (!info.folds.empty()) {
    Series folds{"folds (dMach/ds = 0)", {}, {}, "points pt 4 ps 2"};
    for (const CurveFold& x : info.folds) folds.x.push_back(x.nu), folds.y.push_back(x.mu);
    top.push_back(folds);
  }
  std::vector<PlotSpec> panels{{"Flutter boundary: " + info.title, "Mach", "Ubar", top},
                               {"Flutter frequency", "Mach", "omega / omega_alpha", {w}}};
  if (with_l1) {  // l1 by criticality; the undetermined ones (step-sensitive) apart
    Series sup{"supercritical (l1 < 0)", {}, {}, "points pt 7 ps 1.5"}, sub{"subcritical (l1 > 0)", {}, {}, "points pt 5 ps 1.5"},
        und{"undetermined (l1 depends on the step)", {}, {}, "points pt 6 ps 1.5"};
    for (const SweepPoint& p : pts) {
      if (!p.has_lyapunov) continue;
      const std::string c = p.criticality();
      Series& s = c == "supercritical" ? sup : c == "subcritical" ? sub : und;
      s.x.push_back(p.mach), s.y.push_back(p.lyapunov_l1);
    }
    std::vector<Series> l1;
    for (Series* s : {&sup, &sub, &und})
      if (!s->x.empty()) l1.push_back(*s);
    panels.push_back({"First Lyapunov coefficient at the flutter point", "Mach", "l1", l1});
  }
  plot_png((fs::path(dir) / "boundary.png").string(), panels);
  nlohmann::json list = nlohmann::json::array();
  for (const SweepPoint& p : pts) {
    nlohmann::json j = {{"mach", p.mach}, {"ubar", p.ubar}, {"omega", p.omega}, {"converged", p.converged},
                        {"outcome", outcome(p)}, {"newton_iterations", p.newton_iterations}, {"inserted", p.inserted}, {"reason", p.reason},
                        {"steady_wall_s", p.steady_wall_s}, {"hopf_wall_s", p.hopf_wall_s}, {"wall_s", p.wall_s}};
    const ModeMix mix = mode_mix(p);
    if (std::isfinite(mix.plunge_pitch_ratio)) j.update({{"plunge_pitch_ratio", mix.plunge_pitch_ratio}, {"plunge_phase_deg", mix.plunge_phase_deg}});
    if (info.trace) j.update({{"arclength", p.arclength}, {"station", p.trace_station}});
    if (p.equilibrium.size() == 4)
      j.update({{"equilibrium_alpha_deg", p.equilibrium[2] * 180 / M_PI}, {"equilibrium_h", p.equilibrium[0]},
                {"equilibrium_static_margin", std::isfinite(p.static_margin) ? nlohmann::json(p.static_margin) : nlohmann::json(nullptr)}});
    if (p.has_lyapunov)
      j.update(criticality_json(p.lyapunov_l1, p.lyapunov_step_sensitivity, p.dreal_dubar, p.lco_pitch_amplitude_coefficient,
                                p.lco_plunge_amplitude_coefficient, p.lyapunov_wall_s));
    list.push_back(j);
  }
  nlohmann::json summary = {{"command", info.trace ? "trace" : "sweep"}, {"case", info.case_path}, {"level", info.level},
                            {"mu_s", info.mu_s}, {"ranks", info.ranks}, {"points", list}, {"wall_s", info.wall_s}};
  if (info.trace) {
    nlohmann::json folds = nlohmann::json::array();
    for (const CurveFold& x : info.folds)
      folds.push_back({{"mach", x.nu}, {"ubar", x.mu}, {"omega", x.omega}, {"located", x.located}, {"solves", x.solves},
                       {"ubar_change", x.vertex_change}, {"kind", x.maximum ? "turns back" : "turns forward"}, {"reason", x.reason}});
    summary.update({{"folds", folds}, {"reached_end", info.reached_end}, {"stopped", info.reason}});
    write_file_atomic((fs::path(dir) / "folds.csv").string(), [&](std::ostream& f) {
      f.precision(15);
      f << "mach,ubar,omega,omega_over_omega_alpha,kind,located,solves,ubar_change\n";
      for (const CurveFold& x : info.folds)
        f << x.nu << "," << x.mu << "," << x.omega << "," << x.omega * x.mu / 2 << "," << (x.maximum ? "turns_back" : "turns_forward")
          << "," << (x.located ? 1 : 0) << "," << x.solves << "," << x.vertex_change << "\n";
    });
  }
  write_json((fs::path(dir) / "summary.json").string(), summary);
}

nlohmann::json criticality_json(double l1, double step_sensitivity, double dreal_dubar, double pitch_coefficient,
                                double plunge_coefficient, double wall_s) {
  return {{"lyapunov_l1", l1}, {"criticality", criticality_of(l1, step_sensitivity)}, {"dreal_dubar", dreal_dubar},
          {"lco_pitch_amplitude_coefficient", pitch_coefficient}, {"lco_plunge_amplitude_coefficient", plunge_coefficient},
          {"lyapunov_step_sensitivity", step_sensitivity}, {"lyapunov_wall_s", wall_s}};
}

nlohmann::json write_vg(const std::string& base, const VgDiagram& d, const std::string& title) {
  write_file_atomic(base + ".csv", [&](std::ostream& f) {
    f.precision(15);
    const bool statics = !d.static_margin.empty();
    f << "ubar,mode,real,imag,damping,omega_over_omega_alpha,pitch_fraction,overlap"
      << (statics ? ",equilibrium_alpha_deg,static_margin\n" : "\n");
    for (size_t j = 0; j < d.ubar.size(); ++j)
      for (size_t k = 0; k < d.modes.size(); ++k) {
        const VgSample& s = d.modes[k].samples[j];
        f << s.ubar << "," << k + 1 << "," << s.lambda.real() << "," << s.lambda.imag() << "," << s.damping() << ","
          << s.frequency_ratio() << "," << s.pitch_fraction << "," << s.overlap;
        if (statics) f << "," << d.equilibrium_alpha[j] * 180 / M_PI << "," << d.static_margin[j];
        f << "\n";
      }
  });
  PlotSpec g{"Damping: " + title, "Ubar", "g = 2 Re(lambda) / Im(lambda)", {}},
      w{"Frequency", "Ubar", "omega / omega_alpha", {}};
  for (size_t k = 0; k < d.modes.size(); ++k) {
    const char* kind = k == 0 ? " (plunge-like)" : k == 1 ? " (pitch-like)" : "";
    Series sg{"mode " + std::to_string(k + 1) + kind, {}, {}, "linespoints"}, sw = sg;
    for (const VgSample& s : d.modes[k].samples)
      sg.x.push_back(s.ubar), sg.y.push_back(s.damping()), sw.x.push_back(s.ubar), sw.y.push_back(s.frequency_ratio());
    g.series.push_back(sg), w.series.push_back(sw);
  }
  Series hg{"Hopf points (g = 0)", {}, {}, "points pt 7 ps 2"}, hw = hg;
  nlohmann::json list = nlohmann::json::array();
  for (const VgCrossing& c : d.crossings) {
    if (c.mode < 0) {  // static divergence
      list.push_back({{"mode", nullptr}, {"kind", "static divergence"}, {"ubar", c.ubar}, {"destabilising", c.destabilising}});
      continue;
    }
    hg.x.push_back(c.ubar), hg.y.push_back(0.0), hw.x.push_back(c.ubar), hw.y.push_back(c.omega * c.ubar / 2);
    list.push_back({{"mode", c.mode + 1}, {"kind", "hopf"}, {"ubar", c.ubar}, {"omega", c.omega},
                    {"omega_over_omega_alpha", c.omega * c.ubar / 2}, {"destabilising", c.destabilising}});
  }
  if (!hg.x.empty()) g.series.push_back(hg), w.series.push_back(hw);
  plot_png(base + ".png", std::vector<PlotSpec>{g, w});
  return {{"crossings", list}, {"modes", int(d.modes.size())}, {"ubar_values", int(d.ubar.size())},
          {"min_overlap", d.min_overlap}, {"factorisations", d.factorisations}, {"vg_wall_s", d.wall_s}};
}

std::vector<BoundaryPoint> read_boundary(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("--check '" + path + "': cannot open");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> cols;
  {
    std::istringstream h(line);
    for (std::string c; std::getline(h, c, ',');) cols.push_back(c);
  }
  auto col = [&](const char* name) {
    for (size_t k = 0; k < cols.size(); ++k)
      if (cols[k] == name) return int(k);
    throw InputError("--check '" + path + "': no column '" + name + "' (not a hopf sweep boundary.csv)");
  };
  const int cm = col("mach"), cu = col("ubar"), co = col("omega"), cc = col("converged");
  std::vector<BoundaryPoint> pts;
  for (int row = 2; std::getline(in, line); ++row) {
    std::vector<std::string> fields;
    std::istringstream r(line);
    for (std::string f; std::getline(r, f, ',');) fields.push_back(f);
    if (line.size() > 0 && line.back() == ',') fields.emplace_back();
    if (int(fields.size()) != int(cols.size()))
      throw InputError("--check '" + path + "': line " + std::to_string(row) + " has " + std::to_string(fields.size()) +
                  " fields, the header " + std::to_string(cols.size()));
    // the columns used are numbers; others may be words (outcome, criticality)
    auto number = [&](int k) {
      try {
        size_t used = 0;
        const double x = std::stod(fields[k], &used);
        if (used == fields[k].size()) return x;
      } catch (...) {
      }
      throw InputError("--check '" + path + "': line " + std::to_string(row) + ": '" + fields[k] + "' is not a number");
    };
    const double m = number(cm), u = number(cu), o = number(co), conv = number(cc);
    if (conv == 1 && u > 0 && o > 0) pts.push_back({m, u, o});
  }
  if (pts.empty()) throw InputError("--check '" + path + "': no converged point");
  return pts;
}

void write_history(const std::string& path, const MarchResult& m) {
  write_file_atomic(path, [&](std::ostream& f) {
    f.precision(12);
    f << "t,h,alpha,CL,CM,inner_iterations,inner_drop_orders\n";
    for (const MarchSample& s : m.history)
      f << s.t << "," << s.h << "," << s.alpha << "," << s.CL << "," << s.CM << "," << s.inner << "," << s.drop << "\n";
  });
}

nlohmann::json response_json(const Response& r) {
  return {{"ubar", r.ubar},
          {"growth_rate", r.fit.growth_rate},
          {"frequency", r.fit.frequency},
          {"growth_rate_peaks", r.fit.growth_rate_peaks},
          {"frequency_peaks", r.fit.frequency_peaks},
          {"fit_ok", r.fit.ok},
          {"fit_reason", r.fit.reason},
          {"stable", r.fit.growth_rate < 0},
          {"pitch_amplitude_deg", r.settled.pitch_amplitude * 180 / M_PI},
          {"plunge_amplitude", r.settled.plunge_amplitude},
          {"amplitude_change_per_cycle", r.settled.change_per_cycle},
          {"settling", r.settled.state},
          {"march_ok", r.run.ok},
          {"march_reason", r.run.reason},
          {"inner_iterations", r.run.inner_iterations},
          {"linear_iterations", r.run.linear_iterations},
          {"steps_not_converged", r.run.steps_not_converged},
          {"wall_s", r.run.wall_s}};
}

std::vector<PlotSpec> response_plot(const std::vector<Response>& runs, const std::string& title) {
  PlotSpec a{title, "t = U t / c", "alpha (rad)", {}}, h{"Plunge", "t = U t / c", "h / c", {}};
  for (const Response& r : runs) {
    std::ostringstream name;
    name << "Ubar " << r.ubar;
    Series sa{name.str(), {}, {}, "lines"}, sh = sa;
    for (const MarchSample& m : r.run.history)
      sa.x.push_back(m.t), sa.y.push_back(m.alpha), sh.x.push_back(m.t), sh.y.push_back(m.h);
    a.series.push_back(sa), h.series.push_back(sh);
  }
  return {a, h};
}

}  // namespace hopf
