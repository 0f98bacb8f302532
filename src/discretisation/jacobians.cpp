// The Jacobians of R (DESIGN.md s4): the exact A_ff ("second order", the 9-cell stencil, Dual<16>),
// the modified-order Abar_ff (the two MUSCL face states, Dual<8>) and exact products A v (Dual<1>).
#include "src/discretisation/face_kernel.hpp"

#include <cmath>
#include <stdexcept>

namespace hopf {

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

void Euler::jacobian_exact(const Field& w, BlockMatrix<4>& A) const {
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

void Euler::jacobian_modified(const Field& w, BlockMatrix<4>& A) const {
  const double* W = w.data();
  using D8 = Dual<8>;
  const double g = cfg_.gamma;
  std::vector<FaceBlocks>& fb = face_scratch(faces_.size());
  for (size_t n = 0; n < faces_.size(); ++n) {
    const Face& f = faces_[n];
    if (f.left < 0 && f.right < 0) continue;
    std::array<Prim<double>, 4> q;
    const Face& bf = f.bface >= 0 ? faces_[f.bface] : f;
    const FaceNormal<double> bn{bf.nx, bf.ny, bf.wn};
    for (int p = 0; p < 4; ++p) {
      Cons<double> c;
      for (int v = 0; v < 4; ++v) c[v] = W[f.slot[p] * 4 + v];
      q[p] = position_state(f, p, c, bn);
    }
    wall_ghosts(f, q, bn);
    Prim<double> L, R;
    muscl_face(q[0], q[1], q[2], q[3], cfg_.muscl, limiter_eps(cfg_.muscl, cfg_.inf, f.S), L, R,
             limiter_weight(q, cfg_.muscl, cfg_.gamma));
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
    const Cons<D8> F = osher_flux(qL, qR, f.nx, f.ny, f.wn, g, cfg_.contact_band, cfg_.sonic_band);
    BlockMatrix<4>::Block DL, DR;
    for (int a = 0; a < 4; ++a)
      for (int c = 0; c < 4; ++c) DL(a, c) = F[a].d[c] * f.S, DR(a, c) = F[a].d[4 + c] * f.S;
    // assign to the cells beside the face; a boundary state's dependence goes to the interior cell
    FaceBlocks& fbn = fb[n];
    if (f.kind[1] != kCell) fbn.n = 1, fbn.slot[0] = f.slot[2], fbn.D[0] = DL + DR;
    else if (f.kind[2] != kCell) fbn.n = 1, fbn.slot[0] = f.slot[1], fbn.D[0] = DL + DR;
    else {
      // the shock dissipation's coefficient frozen: -k (w_2 - w_1)
      if (cfg_.shock.k2 > 0.0) {
        const double k = cfg_.shock.k2 * f.S * shock_dissipation_coefficient(q, f.nx, f.ny, f.wn, g, cfg_.shock.theta, cfg_.shock.mach_on);
        DL += k * BlockMatrix<4>::Block::Identity(), DR -= k * BlockMatrix<4>::Block::Identity();
      }
      fbn.n = 2, fbn.slot[0] = f.slot[1], fbn.D[0] = DL, fbn.slot[1] = f.slot[2], fbn.D[1] = DR;
    }
  }
  assemble(A, fb, cell_faces_, volume_);
}

namespace {

// A face's normal and speed as dual numbers carrying their rates.
template <class Face>
Euler::FaceNormal<Dual<1>> moving_normal(const Face& f, const std::array<double, 3>& r) {
  Euler::FaceNormal<Dual<1>> g{Dual<1>(f.nx), Dual<1>(f.ny), Dual<1>(f.wn)};
  g.nx.d[0] = r[0], g.ny.d[0] = r[1], g.wn.d[0] = r[2];
  return g;
}

}  // namespace

std::pair<double, double> Euler::wall_pressure_rate(const WallFace& wf, const Field& w,
                                                    const std::vector<std::array<double, 3>>& rate) const {
  using D1 = Dual<1>;
  const Face& f = faces_[wf.face];
  const size_t bn = f.bface >= 0 ? size_t(f.bface) : size_t(wf.face);
  Cons<D1> a, b;
  for (int v = 0; v < 4; ++v) a[v] = D1(w.data()[cell_slot_[wf.cell0] * 4 + v]), b[v] = D1(w.data()[cell_slot_[wf.cell1] * 4 + v]);
  const D1 p = wall_pressure_at(wf, a, b, moving_normal(f, rate[wf.face]), moving_normal(faces_[bn], rate[bn]));
  return {p.v, p.d[0]};
}

// dR along a state direction v (null: none) and a geometry motion at the given face rates (null: none):
// one Dual<1> evaluation of the face kernel, assembled as the residual.
void Euler::dual_derivative(const Field& w, const Field* v, const std::vector<std::array<double, 3>>* rate, Field& out) const {
  std::fill(out.data(), out.data() + out.slots() * 4, 0.0);
  using D1 = Dual<1>;
  const double* W = w.data();
  std::vector<Cons<double>> dF(faces_.size());
  for (size_t n = 0; n < faces_.size(); ++n) {
    const Face& f = faces_[n];
    if (f.left < 0 && f.right < 0) continue;
    std::array<Cons<D1>, 4> st;
    for (int p = 0; p < 4; ++p)
      for (int c = 0; c < 4; ++c) {
        st[p][c] = D1(W[f.slot[p] * 4 + c]);
        if (v) st[p][c].d[0] = v->data()[f.slot[p] * 4 + c];
      }
    const size_t bn = f.bface >= 0 ? size_t(f.bface) : n;
    const Cons<D1> F = rate ? face_flux_at(f, st, moving_normal(f, (*rate)[n]), moving_normal(faces_[bn], (*rate)[bn]))
                            : face_flux(f, st);
    for (int c = 0; c < 4; ++c) dF[n][c] = F[c].d[0];
  }
  for (size_t c = 0; c < cell_faces_.size(); ++c) {
    const auto& cf = cell_faces_[c];
    double* r = out.data() + cell_slot_[c] * 4;
    for (int k = 0; k < 4; ++k) r[k] = ((dF[cf[0]][k] - dF[cf[1]][k]) + (dF[cf[2]][k] - dF[cf[3]][k])) / volume_[c];
  }
}

void Euler::geometry_jvp(const Field& w, const std::vector<std::array<double, 3>>& rate, Field& out) const {
  dual_derivative(w, nullptr, &rate, out);
}

void Euler::jvp(const Field& w, const Field& v, Field& Av) const { dual_derivative(w, &v, nullptr, Av); }

}  // namespace hopf
