#include "src/physics/euler.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "src/physics/boundary.hpp"
#include "src/physics/dual.hpp"
#include "src/physics/quad.hpp"
#include "src/physics/osher.hpp"

namespace hopf {

Euler::Euler(const Layout& layout, const Comm& comm, FlowConfig cfg)
    : layout_(layout), comm_(comm), cfg_(cfg), halo_(layout, comm.rank()), shape_(layout, comm, 1) {
  build_faces();
  set_grid(GridState::at_rest(layout.blocks()));
  face_inf_.assign(faces_.size(), cfg_.inf);
  if (const char* e = std::getenv("HOPF_INJECT_NAN")) std::sscanf(e, "%d:%ld", &inject_rank_, &inject_call_);
  if (const char* e = std::getenv("HOPF_INJECT_THROW")) {
    std::sscanf(e, "%d:%ld", &inject_rank_, &inject_call_);
    inject_throw_ = true;
  }
}

void Euler::set_farfield_circulation(double CL) {
  const Prim<double>& inf = cfg_.inf;
  const double U = std::hypot(inf[1], inf[2]), alpha = std::atan2(inf[2], inf[1]), g = cfg_.gamma;
  const double a2inf = g * inf[3] / inf[0], M2 = U * U / a2inf, beta = std::sqrt(1.0 - M2);
  const double Gamma = 0.5 * U * CL;  // Kutta-Joukowski: C_l = 2 Gamma / (U c)
  for (size_t n = 0; n < faces_.size(); ++n) {
    const Face& f = faces_[n];
    const double dx = f.mx - cfg_.vortex_x, dy = f.my - cfg_.vortex_y, r = std::hypot(dx, dy), th = std::atan2(dy, dx);
    const double s = std::sin(th - alpha), k = Gamma * beta / (2.0 * M_PI * r * (1.0 - M2 * s * s));
    const double u = inf[1] + k * std::sin(th), v = inf[2] - k * std::cos(th);
    // same total enthalpy and entropy as the free stream
    const double a2 = a2inf + 0.5 * (g - 1.0) * (U * U - u * u - v * v), ratio = a2 / a2inf;
    face_inf_[n] = {inf[0] * std::pow(ratio, 1.0 / (g - 1.0)), u, v, inf[3] * std::pow(ratio, g / (g - 1.0))};
  }
}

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

template <class T>
Prim<T> Euler::position_state(const Face& f, int pos, const Cons<T>& w) const {
  const Prim<T> q = to_prim(w, cfg_.gamma);
  if (f.kind[pos] == kCell) return q;
  const Face& b = faces_[f.bface];
  const double nx = f.bsign * b.nx, ny = f.bsign * b.ny, wn = f.bsign * b.wn;  // out of the domain
  if (f.kind[pos] == kWall) return wall_mirror(q, nx, ny, wn);
  return farfield_state(q, face_inf_[f.bface], nx, ny, wn, cfg_.gamma);
}

// The first ghost layer behind a slip wall (depth 1, the mirror of wall cell a, with b the next cell
// inward): the relative normal velocity is odd about the wall (mirrored), density, pressure and the
// tangential velocity are even plus their linear trend (extrapolated: g = a + (a - b)). A plain mirror
// of those would give them zero slope at the wall, and the limiter would then reconstruct the wall
// face and the face next to it first order (the wall pressure = the wall cell's pressure).
// The second ghost layer only enters the discarded outer state of the wall face and stays the mirror.
template <class T>
void Euler::wall_ghosts(const Face& f, std::array<Prim<T>, 4>& q) const {
  int g = -1, a = -1, b = -1;
  if (f.kind[1] == kWall) g = 1, a = 2, b = 3;
  else if (f.kind[0] == kWall) g = 0, a = 1, b = 2;
  else if (f.kind[2] == kWall) g = 2, a = 1, b = 0;
  else if (f.kind[3] == kWall) g = 3, a = 2, b = 1;
  if (g < 0) return;
  const Face& bf = faces_[f.bface];
  const double nx = f.bsign * bf.nx, ny = f.bsign * bf.ny;
  const T du = q[a][1] - q[b][1], dv = q[a][2] - q[b][2], dn = du * nx + dv * ny;
  q[g][0] += q[a][0] - q[b][0];
  q[g][1] += du - dn * nx;
  q[g][2] += dv - dn * ny;
  q[g][3] += q[a][3] - q[b][3];
}

// Flux times face length through face f, from the conserved states at its four stencil positions.
template <class T>
Cons<T> Euler::face_flux(const Face& f, const std::array<Cons<T>, 4>& w) const {
  std::array<Prim<T>, 4> q;
  for (int p = 0; p < 4; ++p) q[p] = position_state(f, p, w[p]);
  wall_ghosts(f, q);
  Prim<T> L, R;
  muscl_face(q[0], q[1], q[2], q[3], cfg_.muscl, limiter_eps(cfg_.muscl, cfg_.inf, f.S), L, R);
  // slip wall: the state beyond it is the mirror of the interior face state
  if (f.type == kWallGhostLeft) L = wall_mirror(R, f.nx, f.ny, f.wn);
  if (f.type == kWallGhostRight) R = wall_mirror(L, f.nx, f.ny, f.wn);
  Cons<T> F = osher_flux(L, R, f.nx, f.ny, f.wn, cfg_.gamma);
  for (auto& x : F) x *= f.S;
  return F;
}

template <class T>
T Euler::wall_pressure(const WallFace& wf, const Cons<T>& w0, const Cons<T>& w1) const {
  const Face& f = faces_[wf.face];
  // stencil along the wall normal, either side: cell 1, cell 0 | cell 0, cell 1 (the wall side mirrored)
  const Cons<T> F = face_flux(f, std::array<Cons<T>, 4>{w1, w0, w0, w1});
  return (F[1] * f.nx + F[2] * f.ny) / f.S;
}
template double Euler::wall_pressure(const WallFace&, const Cons<double>&, const Cons<double>&) const;
template Dual<8> Euler::wall_pressure(const WallFace&, const Cons<Dual<8>>&, const Cons<Dual<8>>&) const;

namespace {
double to_double(double x) { return x; }
double to_double(const Quad& x) { return x.to_double(); }
}  // namespace

// T = double, or Quad for the extended-precision residual of the final Newton polish.
template <class T>
void Euler::residual_as(Field& w, Field& R) const {
  exchange_halo(halo_, w);
  std::fill(R.data(), R.data() + R.slots() * 4, 0.0);
  const double* W = w.data();
  std::vector<Cons<T>> F(faces_.size());
  for (size_t n = 0; n < faces_.size(); ++n) {
    const Face& f = faces_[n];
    if (f.left < 0 && f.right < 0) continue;
    std::array<Cons<T>, 4> st;
    for (int p = 0; p < 4; ++p)
      for (int v = 0; v < 4; ++v) st[p][v] = W[f.slot[p] * 4 + v];
    F[n] = face_flux(f, st);
  }
  // dw/dt = -(1/vol) sum of outward fluxes; the low faces' normals point into the cell
  for (size_t c = 0; c < cell_faces_.size(); ++c) {
    const auto& cf = cell_faces_[c];
    double* r = R.data() + cell_slot_[c] * 4;
    for (int v = 0; v < 4; ++v) r[v] = to_double(((F[cf[0]][v] - F[cf[1]][v]) + (F[cf[2]][v] - F[cf[3]][v])) / T(volume_[c]));
  }
}

void Euler::residual(Field& w, Field& R, bool extended) const {
  if (extended) residual_as<Quad>(w, R);
  else residual_as<double>(w, R);
  // test hook: from the CALL-th residual on, a NaN in rank RANK's first cell (tests of fault handling)
  // HOPF_INJECT_THROW: instead, at the CALL-th residual, an exception on that rank only (an MPI fault)
  if (inject_rank_ == comm_.rank() && ++residual_calls_ >= inject_call_ && !cell_slot_.empty()) {
    if (inject_throw_) throw std::runtime_error("injected fault in the residual (HOPF_INJECT_THROW)");
    R.data()[cell_slot_[0] * 4] = std::nan("");
  }
}

namespace {

// Adds s * D to the block of column slot in row r.
void add_block(BlockMatrix<4>& A, int r, size_t slot, const BlockMatrix<4>::Block& D, double s) {
  const int k = A.find(r, slot);
  A.val[k] += s * D;
}

}  // namespace

BlockMatrix<4> Euler::pattern_exact() const {
  std::vector<std::vector<std::pair<size_t, int>>> rows(cell_slot_.size());
  for (const Face& f : faces_)
    for (int side : {f.left, f.right})
      if (side >= 0)
        for (int p = 0; p < 4; ++p) rows[side].push_back({f.slot[p], slot_local_[f.slot[p]]});
  for (size_t c = 0; c < rows.size(); ++c) rows[c].push_back({cell_slot_[c], int(c)});
  return make_pattern<4>(rows, cell_slot_);
}

BlockMatrix<4> Euler::pattern_modified() const {
  std::vector<std::vector<std::pair<size_t, int>>> rows(cell_slot_.size());
  for (const Face& f : faces_)
    for (int side : {f.left, f.right})
      if (side >= 0)
        for (int p = 1; p <= 2; ++p) rows[side].push_back({f.slot[p], slot_local_[f.slot[p]]});
  for (size_t c = 0; c < rows.size(); ++c) rows[c].push_back({cell_slot_[c], int(c)});
  return make_pattern<4>(rows, cell_slot_);
}

namespace {

// Derivative blocks of one face's flux with respect to the cells (slots) it depends on.
struct FaceBlocks {
  int n = 0;
  std::array<size_t, 4> slot;
  std::array<BlockMatrix<4>::Block, 4> D;
};

// Per-face scratch, kept between calls: a fresh megabyte-sized vector per Jacobian cost as much as the
// Jacobian itself on the coarse grid (page faults and zeroing; measured with perf in hopf march).
std::vector<FaceBlocks>& face_scratch(size_t faces) {
  thread_local std::vector<FaceBlocks> fb;
  fb.resize(faces);
  for (FaceBlocks& b : fb) b.n = 0;
  return fb;
}

// Adds the faces' blocks to each cell's row in the cell's fixed face order (bitwise the same on any
// number of ranks): low faces with +1/vol, high faces with -1/vol.
void assemble(BlockMatrix<4>& A, const std::vector<FaceBlocks>& fb, const std::vector<std::array<int, 4>>& cell_faces,
              const std::vector<double>& volume) {
  A.set_zero();
  for (size_t c = 0; c < cell_faces.size(); ++c)
    for (int q = 0; q < 4; ++q) {
      const FaceBlocks& b = fb[cell_faces[c][q]];
      const double s = (q % 2 == 0 ? 1.0 : -1.0) / volume[c];
      for (int u = 0; u < b.n; ++u) add_block(A, int(c), b.slot[u], b.D[u], s);
    }
}

}  // namespace

void Euler::jacobian_exact(Field& w, BlockMatrix<4>& A) const {
  exchange_halo(halo_, w);
  const double* W = w.data();
  using D16 = Dual<16>;
  std::vector<FaceBlocks>& fb = face_scratch(faces_.size());
  for (size_t n = 0; n < faces_.size(); ++n) {
    const Face& f = faces_[n];
    if (f.left < 0 && f.right < 0) continue;
    // distinct cells among the four positions, each seeded with four derivative directions
    FaceBlocks& b = fb[n];
    std::array<int, 4> which;
    for (int p = 0; p < 4; ++p) {
      int u = 0;
      while (u < b.n && b.slot[u] != f.slot[p]) ++u;
      if (u == b.n) b.slot[b.n++] = f.slot[p];
      which[p] = u;
    }
    std::array<Cons<D16>, 4> st;
    for (int p = 0; p < 4; ++p)
      for (int v = 0; v < 4; ++v) st[p][v] = D16::seed(W[f.slot[p] * 4 + v], 4 * which[p] + v);
    const Cons<D16> F = face_flux(f, st);
    for (int u = 0; u < b.n; ++u)
      for (int a = 0; a < 4; ++a)
        for (int c = 0; c < 4; ++c) b.D[u](a, c) = F[a].d[4 * u + c];
  }
  assemble(A, fb, cell_faces_, volume_);
}

void Euler::jacobian_modified(Field& w, BlockMatrix<4>& A) const {
  exchange_halo(halo_, w);
  const double* W = w.data();
  using D8 = Dual<8>;
  const double g = cfg_.gamma;
  std::vector<FaceBlocks>& fb = face_scratch(faces_.size());
  for (size_t n = 0; n < faces_.size(); ++n) {
    const Face& f = faces_[n];
    if (f.left < 0 && f.right < 0) continue;
    std::array<Prim<double>, 4> q;
    for (int p = 0; p < 4; ++p) {
      Cons<double> c;
      for (int v = 0; v < 4; ++v) c[v] = W[f.slot[p] * 4 + v];
      q[p] = position_state(f, p, c);
    }
    wall_ghosts(f, q);
    Prim<double> L, R;
    muscl_face(q[0], q[1], q[2], q[3], cfg_.muscl, limiter_eps(cfg_.muscl, cfg_.inf, f.S), L, R);
    // seed the conserved face states: derivatives w.r.t. U_L (0..3) and U_R (4..7)
    const Cons<double> UL = to_cons(L, g), UR = to_cons(R, g);
    Cons<D8> uL, uR;
    for (int v = 0; v < 4; ++v) uL[v] = D8::seed(UL[v], v), uR[v] = D8::seed(UR[v], 4 + v);
    Prim<D8> qL = to_prim(uL, g), qR = to_prim(uR, g);
    // beyond a boundary the state is a function of the interior face state
    const Face* b = f.bface >= 0 ? &faces_[f.bface] : nullptr;
    if (f.type == kWallGhostLeft) qL = wall_mirror(qR, f.nx, f.ny, f.wn);
    if (f.type == kWallGhostRight) qR = wall_mirror(qL, f.nx, f.ny, f.wn);
    if (f.type == kFarfield) {
      const double nx = f.bsign * b->nx, ny = f.bsign * b->ny, wn = f.bsign * b->wn;
      if (f.kind[1] == kFar) qL = farfield_state(qR, face_inf_[f.bface], nx, ny, wn, g);
      else qR = farfield_state(qL, face_inf_[f.bface], nx, ny, wn, g);
    }
    const Cons<D8> F = osher_flux(qL, qR, f.nx, f.ny, f.wn, g);
    BlockMatrix<4>::Block DL, DR;
    for (int a = 0; a < 4; ++a)
      for (int c = 0; c < 4; ++c) DL(a, c) = F[a].d[c] * f.S, DR(a, c) = F[a].d[4 + c] * f.S;
    // assign to the cells beside the face; a boundary state's dependence goes to the interior cell
    FaceBlocks& fbn = fb[n];
    if (f.kind[1] != kCell) fbn.n = 1, fbn.slot[0] = f.slot[2], fbn.D[0] = DL + DR;
    else if (f.kind[2] != kCell) fbn.n = 1, fbn.slot[0] = f.slot[1], fbn.D[0] = DL + DR;
    else fbn.n = 2, fbn.slot[0] = f.slot[1], fbn.D[0] = DL, fbn.slot[1] = f.slot[2], fbn.D[1] = DR;
  }
  assemble(A, fb, cell_faces_, volume_);
}

void Euler::jvp(Field& w, Field& v, Field& Av) const {
  exchange_halo(halo_, w);
  exchange_halo(halo_, v);
  std::fill(Av.data(), Av.data() + Av.slots() * 4, 0.0);
  using D1 = Dual<1>;
  const double *W = w.data(), *V = v.data();
  std::vector<Cons<double>> dF(faces_.size());
  for (size_t n = 0; n < faces_.size(); ++n) {
    const Face& f = faces_[n];
    if (f.left < 0 && f.right < 0) continue;
    std::array<Cons<D1>, 4> st;
    for (int p = 0; p < 4; ++p)
      for (int c = 0; c < 4; ++c) {
        st[p][c] = D1(W[f.slot[p] * 4 + c]);
        st[p][c].d[0] = V[f.slot[p] * 4 + c];
      }
    const Cons<D1> F = face_flux(f, st);
    for (int c = 0; c < 4; ++c) dF[n][c] = F[c].d[0];
  }
  for (size_t c = 0; c < cell_faces_.size(); ++c) {
    const auto& cf = cell_faces_[c];
    double* r = Av.data() + cell_slot_[c] * 4;
    for (int k = 0; k < 4; ++k) r[k] = ((dF[cf[0]][k] - dF[cf[1]][k]) + (dF[cf[2]][k] - dF[cf[3]][k])) / volume_[c];
  }
}

void Euler::local_timestep(const Field& w, double cfl, std::vector<double>& dt) const {
  std::vector<double> lam(cell_slot_.size(), 0.0);
  const double* W = w.data();
  for (const Face& f : faces_)
    for (int c : {f.left, f.right}) {
      if (c < 0) continue;
      Cons<double> u;
      for (int v = 0; v < 4; ++v) u[v] = W[cell_slot_[c] * 4 + v];
      const Prim<double> q = to_prim(u, cfg_.gamma);
      lam[c] += (std::abs(q[1] * f.nx + q[2] * f.ny - f.wn) + sound_speed(q, cfg_.gamma)) * f.S;
    }
  dt.resize(cell_slot_.size());
  for (size_t c = 0; c < dt.size(); ++c) dt[c] = cfl * volume_[c] / lam[c];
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
