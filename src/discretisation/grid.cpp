// The discretisation's geometry: faces with their stencils, normals, lengths and grid speeds, cell
// volumes; the matrix patterns; fields to and from vectors.
#include "src/discretisation/euler.hpp"

#include <cmath>

namespace hopf {

Euler::Euler(const Layout& layout, const Comm& comm, FlowConfig cfg)
    : layout_(layout), comm_(comm), cfg_(cfg), halo_(layout, comm.rank()), shape_(layout, comm, 1) {
  build_faces();
  set_grid(GridState::at_rest(layout.blocks()));
  face_inf_.assign(faces_.size(), cfg_.inf);
  fault_ = injected_faults();
}

namespace {
FaultInjection g_faults;
}  // namespace

void inject_faults(const FaultInjection& f) { g_faults = f; }
const FaultInjection& injected_faults() { return g_faults; }

void Euler::build_faces() {
  const auto& subs = layout_.subs();
  std::vector<int> local_of(subs.size(), -1);
  for (int k = 0; k < shape_.local_count(); ++k) local_of[shape_.local_subs()[k]] = k;
  slot_local_.assign(shape_.slots(), -1);
  for (int k = 0; k < shape_.local_count(); ++k) {
    const SubBlock& sb = subs[shape_.local_subs()[k]];
    for (int lj = 0; lj < sb.ncj(); ++lj)
      for (int li = 0; li < sb.nci(); ++li) {
        slot_local_[shape_.slot(k, li, lj)] = int(cell_slot_.size());
        cell_slot_.push_back(shape_.slot(k, li, lj));
        cell_global_.push_back(layout_.global_id(layout_.to_block(shape_.local_subs()[k], li, lj)));
      }
  }
  slot_global_.assign(shape_.slots(), -1);
  for (size_t c = 0; c < cell_slot_.size(); ++c) slot_global_[cell_slot_[c]] = cell_global_[c];
  for (int k = 0; k < shape_.local_count(); ++k)
    layout_.for_each_ghost(shape_.local_subs()[k], [&](int li, int lj) {
      const Layout::Source src = layout_.ghost_source(shape_.local_subs()[k], li, lj);
      if (src.is_cell) slot_global_[shape_.slot(k, li, lj)] = layout_.global_id(layout_.to_block(src.sub, src.li, src.lj));
    });
  cell_faces_.assign(cell_slot_.size(), {-1, -1, -1, -1});
  for (int k = 0; k < shape_.local_count(); ++k) {
    const int s = shape_.local_subs()[k];
    const SubBlock& sb = subs[s];
    const int first = int(faces_.size());
    // dir 0: i-faces (f, j) between cells (f-1, j), (f, j); dir 1: j-faces (i, f) between (i, f-1), (i, f)
    for (int dir = 0; dir < 2; ++dir) {
      const int nf = dir == 0 ? sb.nci() + 1 : sb.ncj() + 1, nt = dir == 0 ? sb.ncj() : sb.nci();
      const int n_along = dir == 0 ? sb.nci() : sb.ncj();
      for (int t = 0; t < nt; ++t)
        for (int f = 0; f < nf; ++f) {
          Face fc;
          for (int p = 0; p < 4; ++p) {
            const int a = f - 2 + p;  // position along the direction
            const int li = dir == 0 ? a : t, lj = dir == 0 ? t : a;
            fc.kind[p] = kCell;
            if (a >= 0 && a < n_along) {
              fc.slot[p] = shape_.slot(k, li, lj);
              continue;
            }
            const Layout::Source src = layout_.ghost_source(s, li, lj);
            if (src.is_cell) {
              const int kk = local_of[src.sub];
              fc.slot[p] = kk >= 0 ? shape_.slot(kk, src.li, src.lj) : shape_.slot(k, li, lj);
              continue;
            }
            const int g = a < 0 ? -a : a - n_along + 1;  // ghost depth
            const int mirror = src.bc == BC::wall ? g - 1 : 0;
            const int ai = a < 0 ? mirror : n_along - 1 - mirror;
            fc.slot[p] = dir == 0 ? shape_.slot(k, ai, t) : shape_.slot(k, t, ai);
            fc.kind[p] = src.bc == BC::wall ? kWall : kFar;
            // the boundary face on this side, in this sub-block's face numbering
            const int bf = a < 0 ? 0 : nf - 1;
            fc.bface = first + (dir == 0 ? 0 : (sb.nci() + 1) * sb.ncj()) + t * nf + bf;
            fc.bsign = a < 0 ? -1.0 : 1.0;
          }
          // residual rows: only this sub-block's own cells (a neighbour computes its side itself)
          fc.left = f - 1 >= 0 ? slot_local_[fc.slot[1]] : -1;
          fc.right = f < n_along ? slot_local_[fc.slot[2]] : -1;
          if (fc.kind[1] == kWall) fc.type = kWallGhostLeft;
          else if (fc.kind[2] == kWall) fc.type = kWallGhostRight;
          else if (fc.kind[1] == kFar || fc.kind[2] == kFar) fc.type = kFarfield;
          faces_.push_back(fc);
          if (fc.right >= 0) cell_faces_[fc.right][2 * dir] = int(faces_.size()) - 1;
          if (fc.left >= 0) cell_faces_[fc.left][2 * dir + 1] = int(faces_.size()) - 1;
          const int pi = dir == 0 ? sb.i0 + f : sb.i0 + t, pj = dir == 0 ? sb.j0 + t : sb.j0 + f;
          face_origin_.push_back({sb.block, pi, pj});
          face_dir_.push_back(uint8_t(dir));
          if (fc.type == kWallGhostLeft)
            walls_.push_back({int(faces_.size()) - 1, fc.right, slot_local_[fc.slot[3]], 1.0});
          else if (fc.type == kWallGhostRight)
            walls_.push_back({int(faces_.size()) - 1, fc.left, slot_local_[fc.slot[0]], -1.0});
        }
    }
  }
}

void Euler::set_grid(const GridState& g) {
  for (size_t n = 0; n < faces_.size(); ++n) {
    Face& f = faces_[n];
    const auto [b, i, j] = face_origin_[n];
    const Block& P = g.points[b];
    const int i1 = face_dir_[n] == 0 ? i : i + 1, j1 = face_dir_[n] == 0 ? j + 1 : j;
    const double dx = P.X(i1, j1) - P.X(i, j), dy = P.Y(i1, j1) - P.Y(i, j);
    // i-face: n S = (dy, -dx); j-face: n S = (-dy, dx): both point towards increasing index
    const double sx = face_dir_[n] == 0 ? dy : -dy, sy = face_dir_[n] == 0 ? -dx : dx;
    f.S = std::hypot(sx, sy);
    f.nx = sx / f.S, f.ny = sy / f.S;
    f.mx = 0.5 * (P.X(i, j) + P.X(i1, j1)), f.my = 0.5 * (P.Y(i, j) + P.Y(i1, j1));
    const size_t p0 = size_t(j) * P.ni + i, p1 = size_t(j1) * P.ni + i1;
    // grid speeds are linear along a face under rigid motion: the midpoint value is exact
    const double vx = 0.5 * (g.xdot[b][p0] + g.xdot[b][p1]), vy = 0.5 * (g.ydot[b][p0] + g.ydot[b][p1]);
    f.wn = vx * f.nx + vy * f.ny;
  }
  volume_.resize(cell_slot_.size());
  cell_ij_.resize(cell_slot_.size());
  int c = 0;
  for (int k = 0; k < shape_.local_count(); ++k) {
    const SubBlock& sb = layout_.subs()[shape_.local_subs()[k]];
    for (int lj = 0; lj < sb.ncj(); ++lj)
      for (int li = 0; li < sb.nci(); ++li) {
        cell_ij_[c] = {sb.block, sb.i0 + li, sb.j0 + lj};
        volume_[c++] = g.points[sb.block].cell_area(sb.i0 + li, sb.j0 + lj);
      }
  }
}

void Euler::fill(Field& w, const Prim<double>& q) const {
  const Cons<double> u = to_cons(q, cfg_.gamma);
  for (size_t s = 0; s < w.slots(); ++s)
    for (int v = 0; v < 4; ++v) w.data()[s * 4 + v] = u[v];
}

void Euler::gather(const Field& f, double* v) const {
  for (size_t c = 0; c < cell_slot_.size(); ++c)
    for (int k = 0; k < 4; ++k) v[c * 4 + k] = f.data()[cell_slot_[c] * 4 + k];
}

void Euler::scatter(const double* v, Field& f) const {
  for (size_t c = 0; c < cell_slot_.size(); ++c)
    for (int k = 0; k < 4; ++k) f.data()[cell_slot_[c] * 4 + k] = v[c * 4 + k];
}

}  // namespace hopf
