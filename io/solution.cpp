#include "io/solution.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "blocks/error.hpp"
#include "io/h5.hpp"
#include "io/output.hpp"

namespace hopf {

namespace {

// Per-cell fields over all blocks in global cell order: scalars (1 value per cell) and 2D vectors
// (3 values per cell, z = 0, as ParaView wants them).
struct CellField {
  std::string name;
  int components;  // 1 or 3
  std::vector<double> values;
};

// DIR/NAME.h5 (per block: x, y of the points and each field on the cells) and DIR/NAME.xdmf.
void write_fields(const std::string& dir, const std::string& name, const std::vector<Block>& blocks,
                  const std::vector<CellField>& fields, const std::vector<std::pair<std::string, double>>& attrs) {
  namespace fs = std::filesystem;
  const std::string h5path = (fs::path(dir) / (name + ".h5")).string(), tmp = h5path + ".tmp";
  {
    h5::Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.ok()) throw InternalError("cannot create '" + tmp + "'");
    for (const auto& [k, v] : attrs) h5::write_attr(file, k, v);
    size_t offset = 0;
    for (size_t b = 0; b < blocks.size(); ++b) {
      const Block& B = blocks[b];
      const std::string g = "block" + std::to_string(b + 1);
      h5::Handle grp(H5Gcreate2(file, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      h5::write(grp, "x", B.x, {hsize_t(B.nj), hsize_t(B.ni)});
      h5::write(grp, "y", B.y, {hsize_t(B.nj), hsize_t(B.ni)});
      const size_t n = B.cells();
      for (const CellField& f : fields) {
        const size_t m = size_t(f.components);
        const std::vector<double> d(f.values.begin() + offset * m, f.values.begin() + (offset + n) * m);
        std::vector<hsize_t> dims = {hsize_t(B.ncj()), hsize_t(B.nci())};
        if (m > 1) dims.push_back(m);
        h5::write(grp, f.name, d, dims);
      }
      offset += n;
    }
    H5Fflush(file, H5F_SCOPE_GLOBAL);
  }
  if (std::rename(tmp.c_str(), h5path.c_str()) != 0) throw InternalError("cannot rename '" + tmp + "'");
  write_file_atomic((fs::path(dir) / (name + ".xdmf")).string(), [&](std::ostream& o) {
    o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"" << name << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
    for (size_t b = 0; b < blocks.size(); ++b) {
      const Block& B = blocks[b];
      const std::string g = "block" + std::to_string(b + 1);
      const std::string pts = std::to_string(B.nj) + " " + std::to_string(B.ni);
      const std::string cells = std::to_string(B.ncj()) + " " + std::to_string(B.nci());
      auto item = [&](const std::string& dims, const std::string& set) {
        o << "      <DataItem Dimensions=\"" << dims << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << name
          << ".h5:/" << g << "/" << set << "</DataItem>\n";
      };
      o << "   <Grid Name=\"" << g << "\" GridType=\"Uniform\">\n"
        << "    <Topology TopologyType=\"2DSMesh\" Dimensions=\"" << pts << "\"/>\n    <Geometry GeometryType=\"X_Y\">\n";
      item(pts, "x");
      item(pts, "y");
      o << "    </Geometry>\n";
      for (const CellField& f : fields) {
        o << "    <Attribute Name=\"" << f.name << "\" AttributeType=\"" << (f.components > 1 ? "Vector" : "Scalar")
          << "\" Center=\"Cell\">\n";
        item(f.components > 1 ? cells + " 3" : cells, f.name);
        o << "    </Attribute>\n";
      }
      o << "   </Grid>\n";
    }
    o << "  </Grid>\n </Domain>\n</Xdmf>\n";
  });
}

}  // namespace

void write_solution(const std::string& dir, const std::string& name, const std::vector<Block>& blocks,
                    const std::vector<double>& state, double gamma, double p_inf) {
  const size_t n = state.size() / 4;
  CellField rho{"density", 1, std::vector<double>(n)}, vel{"velocity", 3, std::vector<double>(3 * n, 0.0)},
      p{"pressure", 1, std::vector<double>(n)}, mach{"mach", 1, std::vector<double>(n)}, cp{"cp", 1, std::vector<double>(n)};
  for (size_t c = 0; c < n; ++c) {
    const Prim<double> q = to_prim(Cons<double>{state[4 * c], state[4 * c + 1], state[4 * c + 2], state[4 * c + 3]}, gamma);
    rho.values[c] = q[0], vel.values[3 * c] = q[1], vel.values[3 * c + 1] = q[2], p.values[c] = q[3];
    mach.values[c] = std::hypot(q[1], q[2]) / std::sqrt(gamma * q[3] / q[0]);
    cp.values[c] = (q[3] - p_inf) / 0.5;
  }
  write_fields(dir, name, blocks, {rho, vel, p, mach, cp}, {{"gamma", gamma}});
}

void write_cell_fields(const std::string& dir, const std::string& name, const std::vector<Block>& blocks,
                       const std::vector<std::pair<std::string, std::vector<double>>>& fields) {
  const char* comp[] = {"rho", "rhou", "rhov", "rhoE"};
  std::vector<CellField> out;
  for (const auto& [fname, data] : fields)
    for (int v = 0; v < 4; ++v) {
      CellField f{fname + "_" + comp[v], 1, std::vector<double>(data.size() / 4)};
      for (size_t c = 0; c < f.values.size(); ++c) f.values[c] = data[4 * c + v];
      out.push_back(std::move(f));
    }
  write_fields(dir, name, blocks, out, {});
}

}  // namespace hopf
