#include "blocks/connectivity.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include "blocks/error.hpp"

namespace hopf {

const char* bc_name(BC bc) { return bc == BC::wall ? "wall" : "farfield"; }

Patch Patch::inverse() const {
  // t_b = offset + sign t_a  <=>  t_a = -sign offset + sign t_b  (sign = +-1)
  const int lo = std::min(map(begin), map(end - 1));
  const int hi = std::max(map(begin), map(end - 1)) + 1;
  return Patch{b, lo, hi, a, -sign * offset, sign};
}

CellRef cell_inside(const Block& b, int block, Face f, int t, int d) {
  switch (f) {
    case Face::imin: return {block, d, t};
    case Face::imax: return {block, b.nci() - 1 - d, t};
    case Face::jmin: return {block, t, d};
    default: return {block, t, b.ncj() - 1 - d};
  }
}

namespace {

struct Edge {
  FaceRef f;
  int t;
  Vec2 p, q;  // end points in face order
  double mid_x;
};

bool same(Vec2 a, Vec2 b, double tol) { return std::abs(a[0] - b[0]) <= tol && std::abs(a[1] - b[1]) <= tol; }

std::string where(const Edge& e) {
  std::ostringstream m;
  m << "block " << e.f.block + 1 << " face " << face_name(e.f.face) << " cell face " << e.t << " (" << e.p[0] << ", "
    << e.p[1] << ") - (" << e.q[0] << ", " << e.q[1] << ")";
  return m.str();
}

// Blocks that should meet and do not (a grid file written with an offset or a wrong point count on one
// side): two unmatched cell faces whose midpoints lie within a tenth of their length, their ends apart by
// more than the matching tolerance; and, with more than one block, a block that shares no face with any
// other. Edges sorted by mid_x.
void check_blocks_meet(const std::vector<Block>& blocks, const std::vector<Edge>& edges, const std::vector<int>& partner) {
  for (size_t k = 0; k < edges.size(); ++k) {
    if (partner[k] >= 0) continue;
    const Edge& e = edges[k];
    const double len = std::hypot(e.q[0] - e.p[0], e.q[1] - e.p[1]), tol = 0.1 * len;
    for (size_t l = k + 1; l < edges.size() && edges[l].mid_x - e.mid_x <= tol; ++l) {
      const Edge& o = edges[l];
      if (partner[l] >= 0 || same(e.p, o.p, 1e-6 * len) || same(e.p, o.q, 1e-6 * len) || same(e.q, o.p, 1e-6 * len) ||
          same(e.q, o.q, 1e-6 * len))
        continue;  // neighbours along a boundary (the two wall faces at a sharp trailing edge)
      const double dy = 0.5 * (o.p[1] + o.q[1]) - 0.5 * (e.p[1] + e.q[1]), dx = o.mid_x - e.mid_x;
      if (std::hypot(dx, dy) <= tol)
        throw InputError("grid: " + where(e) + " and " + where(o) + " nearly coincide but their ends differ by more than 1e-6 of "
                         "the face's length: the blocks do not meet there (a shifted block, or a different point count on each side)");
    }
  }
  if (blocks.size() < 2) return;
  std::vector<int> touches(blocks.size(), 0);
  for (size_t k = 0; k < edges.size(); ++k)
    if (partner[k] >= 0 && edges[partner[k]].f.block != edges[k].f.block) touches[edges[k].f.block] = 1;
  for (size_t b = 0; b < blocks.size(); ++b)
    if (!touches[b])
      throw InputError("grid: block " + std::to_string(b + 1) + " of " + std::to_string(blocks.size()) +
                       " shares no cell face with any other block: the blocks do not meet");
}

}  // namespace

Connectivity Connectivity::from_points(const std::vector<Block>& blocks) {
  std::vector<Edge> edges;
  Connectivity c;
  c.lookup_.resize(blocks.size());
  for (int b = 0; b < int(blocks.size()); ++b) {
    c.lookup_[b].resize(4);
    for (int f = 0; f < 4; ++f) {
      const Face face = Face(f);
      const int n = blocks[b].face_cells(face);
      c.lookup_[b][f].assign(n, 0);
      for (int t = 0; t < n; ++t) {
        const Vec2 p = blocks[b].face_point(face, t), q = blocks[b].face_point(face, t + 1);
        edges.push_back({{b, face}, t, p, q, 0.5 * (p[0] + q[0])});
      }
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.mid_x < b.mid_x; });
  // partner[k]: index of the edge matching edge k, and whether it runs the other way
  std::vector<int> partner(edges.size(), -1);
  std::vector<int> reversed(edges.size(), 0);
  for (size_t k = 0; k < edges.size(); ++k) {
    const Edge& e = edges[k];
    const double len = std::hypot(e.q[0] - e.p[0], e.q[1] - e.p[1]), tol = 1e-6 * len;
    if (len <= 0.0) {
      std::ostringstream m;
      m << "grid: block " << e.f.block + 1 << " face " << face_name(e.f.face) << " cell face " << e.t
        << " has zero length (collapsed face)";
      throw InputError(m.str());
    }
    for (size_t l = k + 1; l < edges.size() && edges[l].mid_x - e.mid_x <= tol; ++l) {
      const Edge& o = edges[l];
      const bool fwd = same(e.p, o.p, tol) && same(e.q, o.q, tol);
      const bool rev = same(e.p, o.q, tol) && same(e.q, o.p, tol);
      if (!fwd && !rev) continue;
      if (partner[k] >= 0 || partner[l] >= 0) throw InputError("grid: a cell face is shared by more than two blocks");
      partner[k] = int(l);
      partner[l] = int(k);
      reversed[k] = reversed[l] = rev;
    }
  }
  check_blocks_meet(blocks, edges, partner);
  // Group runs of consecutive cell faces with one mapping into patches. Order by (block, face, t).
  std::vector<size_t> order(edges.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto key = [&](size_t k) { return std::make_tuple(edges[k].f.block, int(edges[k].f.face), edges[k].t); };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key(a) < key(b); });
  for (size_t n = 0; n < order.size();) {
    const Edge& e = edges[order[n]];
    const int p = partner[order[n]];
    size_t m = n + 1;
    if (p >= 0) {
      // this edge's mapping; extend while the next edge continues it
      const Edge& o = edges[p];
      const int sign = reversed[order[n]] ? -1 : 1, offset = o.t - sign * e.t;
      while (m < order.size()) {
        const Edge& e2 = edges[order[m]];
        const int p2 = partner[order[m]];
        if (!(e2.f == e.f) || e2.t != edges[order[m - 1]].t + 1 || p2 < 0 || !(edges[p2].f == o.f) ||
            edges[p2].t != offset + sign * e2.t || (reversed[order[m]] ? -1 : 1) != sign)
          break;
        ++m;
      }
      c.patches_.push_back(Patch{e.f, e.t, edges[order[m - 1]].t + 1, o.f, offset, sign});
      for (size_t r = n; r < m; ++r) c.lookup_[e.f.block][int(e.f.face)][edges[order[r]].t] = int(c.patches_.size()) - 1;
    } else {
      auto bc_of = [&](const Edge& x) {
        const double d = std::hypot(0.5 * (x.p[0] + x.q[0]) - 0.5, 0.5 * (x.p[1] + x.q[1]));
        return d < 1.0 ? BC::wall : BC::farfield;
      };
      const BC bc = bc_of(e);
      while (m < order.size()) {
        const Edge& e2 = edges[order[m]];
        if (!(e2.f == e.f) || partner[order[m]] >= 0 || bc_of(e2) != bc) break;
        ++m;
      }
      c.bounds_.push_back(BoundaryPatch{e.f, e.t, edges[order[m - 1]].t + 1, bc});
      for (size_t r = n; r < m; ++r) c.lookup_[e.f.block][int(e.f.face)][edges[order[r]].t] = -int(c.bounds_.size());
    }
    n = m;
  }
  return c;
}

Connectivity::Across Connectivity::across(const std::vector<Block>& blocks, int block, Face f, int t,
                                          int g) const {
  const int idx = lookup_.at(block).at(int(f)).at(t);
  if (idx < 0) return {false, {}, bounds_[-1 - idx].bc};
  const Patch& p = patches_[idx];
  return {true, cell_inside(blocks[p.b.block], p.b.block, p.b.face, p.map(t), g - 1), BC::wall};
}

std::string Connectivity::describe() const {
  std::ostringstream s;
  for (const Patch& p : patches_)
    s << "  block " << p.a.block + 1 << " " << face_name(p.a.face) << " [" << p.begin << "," << p.end
      << ") <-> block " << p.b.block + 1 << " " << face_name(p.b.face) << " t' = " << p.offset
      << (p.sign > 0 ? " + t" : " - t") << "\n";
  for (const BoundaryPatch& b : bounds_)
    s << "  block " << b.face.block + 1 << " " << face_name(b.face.face) << " [" << b.begin << "," << b.end
      << ") " << bc_name(b.bc) << "\n";
  return s.str();
}

}  // namespace hopf
