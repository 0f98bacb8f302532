#include "io/grid_setup.hpp"

#include "blocks/airfoil.hpp"
#include "blocks/cmesh.hpp"
#include "blocks/error.hpp"
#include "io/plot3d.hpp"

namespace hopf {

std::vector<Block> fine_grid(const Case& c) {
  if (!c.plot3d.empty()) {
    if (c.level == "xfine" || c.level == "xxfine")
      throw InputError("grid level '" + c.level + "' is generated; it cannot be taken from a Plot3D file");
    return read_plot3d(c.plot3d);
  }
  const Airfoil af = c.coordinates.empty() ? Airfoil::naca4(c.airfoil) : Airfoil::from_file(c.coordinates);
  return make_cmesh(af, c.level == "xxfine" ? refined(refined(c.mesh)) : c.level == "xfine" ? refined(c.mesh) : c.mesh);
}

std::vector<Block> case_grid(const Case& c) {
  const std::vector<Block> fine = fine_grid(c);
  try {
    return coarsen(fine, level_stride(c.level));
  } catch (const Error& e) {
    throw InputError("grid level '" + c.level + "': " + e.what());
  }
}

std::vector<std::vector<Block>> sequence_grids(const Case& c) {
  const std::vector<Block> fine = fine_grid(c);
  const int stride = level_stride(c.level);
  std::vector<std::vector<Block>> out{case_grid(c)};
  for (int k = 2;; k *= 2) {
    std::vector<Block> g;
    try {
      g = coarsen(fine, k * stride);
    } catch (const Error& e) {
      if (out.size() == 1) throw InputError("hopf.sequenced: no grid with half the cells of level '" + c.level + "': " + e.what());
      break;
    }
    int cells = 0;
    for (const Block& b : g) cells += b.cells();
    if (out.size() > 1 && cells < 1024) break;
    out.insert(out.begin(), std::move(g));
  }
  return out;
}

std::vector<std::vector<Block>> point_grids(const Case& c) {
  if (c.hopf.sequenced == Sequencing::on) return sequence_grids(c);
  std::vector<std::vector<Block>> one{case_grid(c)};
  int cells = 0;
  for (const Block& b : one[0]) cells += b.cells();
  if (c.hopf.sequenced == Sequencing::off || cells < kSequencedFromCells) return one;
  try {
    return sequence_grids(c);
  } catch (const InputError&) {  // no coarser grid (a Plot3D grid's odd point counts): the point on its own grid
    return one;
  }
}

}  // namespace hopf
