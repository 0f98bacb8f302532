#include "io/solution.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "blocks/error.hpp"
#include "io/h5.hpp"
#include "io/output.hpp"

namespace hopf {

std::vector<double> gather_state(const Euler& E, const Field& w) {
  const int n = E.local_cells();
  std::vector<double> local(size_t(n) * 5);
  for (int c = 0; c < n; ++c) {
    local[5 * c] = E.cell_global()[c];
    for (int v = 0; v < 4; ++v) local[5 * c + 1 + v] = w.data()[E.cell_slot()[c] * 4 + v];
  }
  const Comm& comm = E.comm();
  const std::vector<double> all = comm.gather_root(local);
  std::vector<double> state;
  if (comm.root()) {
    state.assign(size_t(E.layout().cells()) * 4, 0.0);
    for (size_t k = 0; k < all.size(); k += 5)
      for (int v = 0; v < 4; ++v) state[size_t(all[k]) * 4 + v] = all[k + 1 + v];
  }
  return state;
}

void scatter_state(const Euler& E, const std::vector<double>& global, Field& w) {
  std::vector<double> g = global;
  g.resize(size_t(E.layout().cells()) * 4);
  E.comm().broadcast(g);
  for (int c = 0; c < E.local_cells(); ++c)
    for (int v = 0; v < 4; ++v) w.data()[E.cell_slot()[c] * 4 + v] = g[size_t(E.cell_global()[c]) * 4 + v];
}

void write_solution(const std::string& dir, const std::string& name, const std::vector<Block>& blocks,
                    const std::vector<double>& state, double gamma, double p_inf) {
  namespace fs = std::filesystem;
  const std::string h5path = (fs::path(dir) / (name + ".h5")).string(), tmp = h5path + ".tmp";
  {
    h5::Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.ok()) throw Error("cannot create '" + tmp + "'");
    h5::write_attr(file, "gamma", gamma);
    size_t offset = 0;
    for (size_t b = 0; b < blocks.size(); ++b) {
      const Block& B = blocks[b];
      const std::string g = "block" + std::to_string(b + 1);
      h5::Handle grp(H5Gcreate2(file, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      h5::write(grp, "x", B.x, {hsize_t(B.nj), hsize_t(B.ni)});
      h5::write(grp, "y", B.y, {hsize_t(B.nj), hsize_t(B.ni)});
      const size_t n = B.cells();
      std::vector<double> rho(n), vel(3 * n, 0.0), p(n), mach(n), cp(n), cons(4 * n);
      for (size_t c = 0; c < n; ++c) {
        Cons<double> u;
        for (int v = 0; v < 4; ++v) u[v] = cons[4 * c + v] = state[(offset + c) * 4 + v];
        const Prim<double> q = to_prim(u, gamma);
        rho[c] = q[0], vel[3 * c] = q[1], vel[3 * c + 1] = q[2], p[c] = q[3];
        mach[c] = std::hypot(q[1], q[2]) / std::sqrt(gamma * q[3] / q[0]);
        cp[c] = (q[3] - p_inf) / 0.5;
      }
      const hsize_t nj = B.ncj(), ni = B.nci();
      h5::write(grp, "density", rho, {nj, ni});
      h5::write(grp, "velocity", vel, {nj, ni, 3});
      h5::write(grp, "pressure", p, {nj, ni});
      h5::write(grp, "mach", mach, {nj, ni});
      h5::write(grp, "cp", cp, {nj, ni});
      h5::write(grp, "conserved", cons, {nj, ni, 4});
      offset += n;
    }
    H5Fflush(file, H5F_SCOPE_GLOBAL);
  }
  if (std::rename(tmp.c_str(), h5path.c_str()) != 0) throw Error("cannot rename '" + tmp + "'");
  write_file_atomic((fs::path(dir) / (name + ".xdmf")).string(), [&](std::ostream& o) {
    const std::string h5 = name + ".h5";
    o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"" << name << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
    for (size_t b = 0; b < blocks.size(); ++b) {
      const Block& B = blocks[b];
      const std::string g = "block" + std::to_string(b + 1);
      std::ostringstream pts, cells;
      pts << B.nj << " " << B.ni;
      cells << B.ncj() << " " << B.nci();
      auto item = [&](const std::string& dims, const std::string& set) {
        o << "      <DataItem Dimensions=\"" << dims << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
          << ":/" << g << "/" << set << "</DataItem>\n";
      };
      o << "   <Grid Name=\"" << g << "\" GridType=\"Uniform\">\n"
        << "    <Topology TopologyType=\"2DSMesh\" Dimensions=\"" << pts.str() << "\"/>\n"
        << "    <Geometry GeometryType=\"X_Y\">\n";
      item(pts.str(), "x");
      item(pts.str(), "y");
      o << "    </Geometry>\n";
      for (const char* s : {"density", "pressure", "mach", "cp"}) {
        o << "    <Attribute Name=\"" << s << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
        item(cells.str(), s);
        o << "    </Attribute>\n";
      }
      o << "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Cell\">\n";
      item(cells.str() + " 3", "velocity");
      o << "    </Attribute>\n   </Grid>\n";
    }
    o << "  </Grid>\n </Domain>\n</Xdmf>\n";
  });
}

void write_cell_fields(const std::string& dir, const std::string& name, const std::vector<Block>& blocks,
                       const std::vector<std::pair<std::string, std::vector<double>>>& fields) {
  namespace fs = std::filesystem;
  const std::string h5path = (fs::path(dir) / (name + ".h5")).string(), tmp = h5path + ".tmp";
  const char* comp[] = {"rho", "rhou", "rhov", "rhoE"};
  {
    h5::Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.ok()) throw Error("cannot create '" + tmp + "'");
    size_t offset = 0;
    for (size_t b = 0; b < blocks.size(); ++b) {
      const Block& B = blocks[b];
      const std::string g = "block" + std::to_string(b + 1);
      h5::Handle grp(H5Gcreate2(file, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      h5::write(grp, "x", B.x, {hsize_t(B.nj), hsize_t(B.ni)});
      h5::write(grp, "y", B.y, {hsize_t(B.nj), hsize_t(B.ni)});
      const size_t n = B.cells();
      for (const auto& [fname, data] : fields)
        for (int v = 0; v < 4; ++v) {
          std::vector<double> d(n);
          for (size_t c = 0; c < n; ++c) d[c] = data[(offset + c) * 4 + v];
          h5::write(grp, fname + "_" + comp[v], d, {hsize_t(B.ncj()), hsize_t(B.nci())});
        }
      offset += n;
    }
    H5Fflush(file, H5F_SCOPE_GLOBAL);
  }
  if (std::rename(tmp.c_str(), h5path.c_str()) != 0) throw Error("cannot rename '" + tmp + "'");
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
      for (const auto& f : fields)
        for (const char* c : comp) {
          o << "    <Attribute Name=\"" << f.first << "_" << c << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
          item(cells, f.first + "_" + c);
          o << "    </Attribute>\n";
        }
      o << "   </Grid>\n";
    }
    o << "  </Grid>\n </Domain>\n</Xdmf>\n";
  });
}

}  // namespace hopf
