// hopf mesh: the grid at a level, its quality, its blocks and their layout over the ranks.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>

#include "blocks/cmesh.hpp"
#include "blocks/layout.hpp"
#include "blocks/error.hpp"
#include "cases/app/commands.hpp"
#include "io/grid_setup.hpp"
#include "io/output.hpp"
#include "io/plot3d.hpp"

namespace hopf {
namespace {

struct WallStats {
  double mean_spacing = 0, min_spacing = 1e300, max_spacing = 0, max_skew_deg = 0, farfield_distance = 1e300;
};

WallStats wall_stats(const Layout& L) {
  WallStats w;
  int n = 0;
  std::vector<Vec2> wall, far;
  for (const BoundaryPatch& p : L.connectivity().boundaries()) {
    const Block& b = L.blocks()[p.face.block];
    for (int t = p.begin; t <= p.end; ++t) {
      const Vec2 q = b.face_point(p.face.face, t);
      (p.bc == BC::wall ? wall : far).push_back(q);
    }
    if (p.bc != BC::wall || p.face.face != Face::jmin) continue;
    for (int i = p.begin; i <= p.end; ++i) {
      const double dx = b.X(i, 1) - b.X(i, 0), dy = b.Y(i, 1) - b.Y(i, 0), d = std::hypot(dx, dy);
      w.mean_spacing += d, ++n;
      w.min_spacing = std::min(w.min_spacing, d);
      w.max_spacing = std::max(w.max_spacing, d);
      if (i > 0 && i < b.ni - 1) {
        const double tx = b.X(i + 1, 0) - b.X(i - 1, 0), ty = b.Y(i + 1, 0) - b.Y(i - 1, 0);
        const double c = (tx * dx + ty * dy) / (std::hypot(tx, ty) * d);
        w.max_skew_deg = std::max(w.max_skew_deg, std::abs(90.0 - std::acos(c) * 180.0 / M_PI));
      }
    }
  }
  w.mean_spacing /= std::max(n, 1);
  for (const Vec2& a : wall)
    for (const Vec2& f : far) w.farfield_distance = std::min(w.farfield_distance, std::hypot(a[0] - f[0], a[1] - f[1]));
  return w;
}

// Grid lines as polylines separated by NaN, for gnuplot.
Series grid_lines(const std::vector<Block>& blocks) {
  Series s{"grid", {}, {}, "lines"};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Block& b : blocks) {
    for (int j = 0; j < b.nj; ++j) {
      for (int i = 0; i < b.ni; ++i) s.x.push_back(b.X(i, j)), s.y.push_back(b.Y(i, j));
      s.x.push_back(nan), s.y.push_back(nan);
    }
    for (int i = 0; i < b.ni; ++i) {
      for (int j = 0; j < b.nj; ++j) s.x.push_back(b.X(i, j)), s.y.push_back(b.Y(i, j));
      s.x.push_back(nan), s.y.push_back(nan);
    }
  }
  return s;
}

}  // namespace

int run_mesh(const Options& o, const Comm& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o);
  if (comm.root()) std::cout << c.echo() << std::flush;
  const std::vector<Block> grid = case_grid(c);
  const Layout layout(grid, comm.size(), c.partition);
  const GridQuality q = grid_quality(grid);
  const WallStats w = wall_stats(layout);
  prepare_output(o, comm);
  if (!comm.root()) return 0;
  namespace fs = std::filesystem;
  write_plot3d((fs::path(o.out) / "grid.xyz").string(), grid);
  nlohmann::json blocks = nlohmann::json::array(), subs = nlohmann::json::array();
  for (const Block& b : grid) blocks.push_back({{"ni", b.ni}, {"nj", b.nj}});
  for (const SubBlock& s : layout.subs())
    subs.push_back({{"block", s.block + 1}, {"i", {s.i0, s.i1}}, {"j", {s.j0, s.j1}}, {"rank", s.rank}});
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json j = {{"command", "mesh"},
                      {"case", c.path},
                      {"level", c.level},
                      {"blocks", blocks},
                      {"cells", layout.cells()},
                      {"min_cell_area", q.min_cell_area},
                      {"max_aspect_ratio", q.max_aspect_ratio},
                      {"negative_cells", q.negative_cells},
                      {"wall_spacing", w.mean_spacing},
                      {"wall_spacing_min", w.min_spacing},
                      {"wall_spacing_max", w.max_spacing},
                      {"wall_max_skew_deg", w.max_skew_deg},
                      {"farfield_distance", w.farfield_distance},
                      {"ranks", comm.size()},
                      {"subblocks", subs},
                      {"rank_cells", layout.rank_cells()},
                      {"imbalance", layout.imbalance()},
                      {"wall_s", wall_s}};
  write_json((fs::path(o.out) / "summary.json").string(), j);
  PlotSpec whole{"C-mesh, level " + c.level, "x/c", "y/c", {grid_lines(grid)}, true};
  plot_png((fs::path(o.out) / "grid.png").string(), whole);
  PlotSpec zoom = whole;
  zoom.title += " (near the airfoil)";
  zoom.xmin = -0.3, zoom.xmax = 1.5, zoom.ymin = -0.6, zoom.ymax = 0.6;
  plot_png((fs::path(o.out) / "grid_zoom.png").string(), zoom);
  std::cout << "hopf mesh: level " << c.level << ", " << grid.size() << " blocks, " << layout.cells()
            << " cells; min cell area " << q.min_cell_area << ", " << q.negative_cells << " negative cells; "
            << "wall spacing " << w.mean_spacing << " (min " << w.min_spacing << ", max " << w.max_spacing
            << "), far field at " << w.farfield_distance << " chords\n"
            << "  " << layout.subs().size() << " sub-blocks on " << comm.size() << " ranks, imbalance "
            << 100.0 * layout.imbalance() << "%\n"
            << layout.connectivity().describe() << "  wrote " << o.out << "/grid.xyz, summary.json, grid.png\n";
  return 0;
}

}  // namespace hopf
