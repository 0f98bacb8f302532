// hopf vg: the damping (V-g) and frequency (V-f) diagram at one Mach number: the aeroelastic modes'
// eigenvalues followed along a list of Ubar values (src/flutter/vg.hpp).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "blocks/error.hpp"
#include "cases/app/commands.hpp"
#include "io/grid_setup.hpp"
#include "io/results.hpp"
#include "src/flutter/flutter.hpp"

namespace hopf {

int run_vg(const Options& o, const Comm& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o);
  if (!o.ubar_range) throw InputError("--ubar LO:HI:N is required");
  const std::vector<double> ubar = parse_range(*o.ubar_range, "command line: --ubar");
  const int modes = o.modes.value_or(2);
  if (comm.root()) std::cout << c.echo() << std::flush;
  prepare_output(o, comm);
  CoupledModel m = static_model(model_params(c), make_layout(case_grid(c), comm, c.partition), comm, ubar.front(), true);
  const VgDiagram d = damping_diagram(m, ubar, modes);
  if (!comm.root()) return 0;
  std::ostringstream title;
  title << section_name(c) << ", mu_s = " << c.structure.mu_s << ", M = " << c.flow.mach << ", " << c.level << " grid";
  nlohmann::json j = {{"command", "vg"}, {"case", c.path}, {"mach", c.flow.mach}, {"level", c.level},
                      {"cells", m.cells()}, {"ranks", comm.size()}, {"ubar_range", {ubar.front(), ubar.back()}},
                      {"alpha_inf_deg", c.flow.alpha_deg}, {"system", m.symmetric ? "symmetric" : "general"},
                      {"steady_wall_s", m.steady.wall_s}};
  j.update(write_vg((std::filesystem::path(o.out) / "vg").string(), d, title.str()));
  j["wall_s"] = seconds_since(t0);
  write_json((std::filesystem::path(o.out) / "summary.json").string(), j);
  for (const VgCrossing& x : d.crossings)
    if (x.mode < 0)
      std::printf("  the static margin changes sign at Ubar = %.6f: %s\n", x.ubar,
                  x.destabilising ? "static divergence" : "the equilibrium restabilises statically");
    else
      std::printf("  mode %d crosses the axis at Ubar = %.8f, omega = %.8f (omega/omega_alpha = %.5f)%s\n", x.mode + 1, x.ubar,
                x.omega, x.omega * x.ubar / 2, x.destabilising ? ": flutter onset" : ": restabilises");
  if (d.crossings.empty()) std::printf("  no mode crosses the axis between Ubar %g and %g\n", ubar.front(), ubar.back());
  if (d.min_overlap < 0.5)
    std::printf("  warning: smallest eigenvector overlap between neighbouring Ubar values %.3f: refine the Ubar list\n",
                d.min_overlap);
  std::printf("hopf vg: wrote %s/vg.csv, vg.png, summary.json (%.1f s)\n", o.out.c_str(), seconds_since(t0));
  return 0;
}

}  // namespace hopf
