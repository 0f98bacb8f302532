#include "io/plot3d.hpp"

#include <fstream>
#include <sstream>

#include "blocks/error.hpp"
#include "io/output.hpp"

namespace hopf {

void write_plot3d(const std::string& path, const std::vector<Block>& blocks) {
  write_file_atomic(path, [&](std::ostream& out) {
    out.precision(17);
    out << blocks.size() << "\n";
    for (const Block& b : blocks) out << b.ni << " " << b.nj << "\n";
    for (const Block& b : blocks)
      for (const std::vector<double>* c : {&b.x, &b.y}) {
        for (size_t k = 0; k < c->size(); ++k) out << (*c)[k] << ((k % 4 == 3 || k + 1 == c->size()) ? "\n" : " ");
      }
  });
}

std::vector<Block> read_plot3d(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("Plot3D file '" + path + "': cannot open it");
  auto fail = [&](const std::string& what) -> void { throw InputError("Plot3D file '" + path + "': " + what); };
  long long nb = 0;
  if (!(in >> nb)) fail("cannot read the block count on the first line");
  if (nb < 1 || nb > 100000) fail("block count " + std::to_string(nb) + " is not plausible");
  std::vector<Block> blocks;
  for (long long b = 0; b < nb; ++b) {
    long long ni = 0, nj = 0;
    if (!(in >> ni >> nj)) fail("cannot read the dimensions of block " + std::to_string(b + 1));
    if (ni < 2 || nj < 2 || ni * nj > 100000000LL)
      fail("block " + std::to_string(b + 1) + " has implausible dimensions " + std::to_string(ni) + " x " +
           std::to_string(nj));
    blocks.emplace_back(int(ni), int(nj));
  }
  for (size_t b = 0; b < blocks.size(); ++b)
    for (std::vector<double>* c : {&blocks[b].x, &blocks[b].y})
      for (size_t k = 0; k < c->size(); ++k)
        if (!(in >> (*c)[k]))
          fail("truncated or malformed in block " + std::to_string(b + 1) + " (" + (c == &blocks[b].x ? "x" : "y") +
               " coordinate " + std::to_string(k + 1) + " of " + std::to_string(c->size()) + ")");
  std::string extra;
  if (in >> extra) fail("unexpected data after the last block ('" + extra + "')");
  for (size_t b = 0; b < blocks.size(); ++b)
    for (int j = 0; j < blocks[b].ncj(); ++j)
      for (int i = 0; i < blocks[b].nci(); ++i)
        if (!(blocks[b].cell_area(i, j) > 0.0) || !(blocks[b].cell_min_corner_jacobian(i, j) > 0.0)) {
          std::ostringstream m;
          m << "block " << b + 1 << " cell (" << i << ", " << j << ") has "
            << (blocks[b].cell_area(i, j) > 0.0 ? "a folded corner" : "non-positive area " + std::to_string(blocks[b].cell_area(i, j)))
            << " (the grid must be right-handed, without folded cells)";
          fail(m.str());
        }
  return blocks;
}

}  // namespace hopf
