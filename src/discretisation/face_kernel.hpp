#pragma once
// The face kernel of the discretisation, templated on the number type: the states at the four stencil
// positions of a face (interior cells, slip-wall and far-field ghosts), the MUSCL face states and
// Osher's flux through the face with its grid speed (DESIGN.md s3). T = double (residual), Quad
// (binary128 polish), Dual<N> (exact Jacobian blocks and products). Included by the .cpp files of the
// discretisation only.
#include "src/discretisation/euler.hpp"
#include "src/physics/boundary.hpp"
#include "src/physics/dual.hpp"
#include "src/physics/osher.hpp"
#include "src/physics/quad.hpp"

namespace hopf {

// b: the normal and speed of the face's boundary face f.bface (the ghost positions' geometry).
template <class T, class N>
Prim<T> Euler::position_state(const Face& f, int pos, const Cons<T>& w, const FaceNormal<N>& b) const {
  const Prim<T> q = to_prim(w, cfg_.gamma);
  if (f.kind[pos] == kCell) return q;
  const N nx = f.bsign * b.nx, ny = f.bsign * b.ny, wn = f.bsign * b.wn;  // out of the domain
  if (f.kind[pos] == kWall) return wall_mirror(q, nx, ny, wn);
  return farfield_state(q, face_inf_[f.bface], nx, ny, wn, cfg_.gamma);
}

// The first ghost layer behind a slip wall (depth 1, the mirror of wall cell a, with b the next cell
// inward): the relative normal velocity is odd about the wall (mirrored), density, pressure and the
// tangential velocity are even plus their linear trend (extrapolated: g = a + (a - b)). A plain mirror
// of those would give them zero slope at the wall, and the limiter would then reconstruct the wall
// face and the face next to it first order (the wall pressure = the wall cell's pressure).
// The second ghost layer only enters the discarded outer state of the wall face and stays the mirror.
template <class T, class N>
void Euler::wall_ghosts(const Face& f, std::array<Prim<T>, 4>& q, const FaceNormal<N>& bf) const {
  int g = -1, a = -1, b = -1;
  if (f.kind[1] == kWall) g = 1, a = 2, b = 3;
  else if (f.kind[0] == kWall) g = 0, a = 1, b = 2;
  else if (f.kind[2] == kWall) g = 2, a = 1, b = 0;
  else if (f.kind[3] == kWall) g = 3, a = 2, b = 1;
  if (g < 0) return;
  const N nx = f.bsign * bf.nx, ny = f.bsign * bf.ny;
  const T du = q[a][1] - q[b][1], dv = q[a][2] - q[b][2], dn = du * nx + dv * ny;
  q[g][0] += q[a][0] - q[b][0];
  q[g][1] += du - dn * nx;
  q[g][2] += dv - dn * ny;
  q[g][3] += q[a][3] - q[b][3];
}

// Flux times face length through face f, from the conserved states at its four stencil positions, with
// the face's normal and speed n and those of its boundary face b (N = double: the grid's own).
template <class T, class N>
Cons<T> Euler::face_flux_at(const Face& f, const std::array<Cons<T>, 4>& w, const FaceNormal<N>& n,
                            const FaceNormal<N>& b) const {
  std::array<Prim<T>, 4> q;
  for (int p = 0; p < 4; ++p) q[p] = position_state(f, p, w[p], b);
  wall_ghosts(f, q, b);
  Prim<T> L, R;
  muscl_face(q[0], q[1], q[2], q[3], cfg_.muscl, limiter_eps(cfg_.muscl, cfg_.inf, f.S), L, R,
             limiter_weight(q, cfg_.muscl, cfg_.gamma));
  // slip wall: the state beyond it is the mirror of the interior face state
  if (f.type == kWallGhostLeft) L = wall_mirror(R, n.nx, n.ny, n.wn);
  if (f.type == kWallGhostRight) R = wall_mirror(L, n.nx, n.ny, n.wn);
  Cons<T> F = osher_flux(L, R, n.nx, n.ny, n.wn, cfg_.gamma, cfg_.contact_band, cfg_.sonic_band);
  if (cfg_.shock.k2 > 0.0 && f.kind[1] == kCell && f.kind[2] == kCell) {
    const T k = cfg_.shock.k2 * shock_dissipation_coefficient(q, n.nx, n.ny, n.wn, cfg_.gamma, cfg_.shock.theta, cfg_.shock.mach_on);
    for (int v = 0; v < 4; ++v) F[v] -= k * (w[2][v] - w[1][v]);
  }
  for (auto& x : F) x *= f.S;
  return F;
}

template <class T>
Cons<T> Euler::face_flux(const Face& f, const std::array<Cons<T>, 4>& w) const {
  const Face& b = f.bface >= 0 ? faces_[f.bface] : f;
  return face_flux_at(f, w, FaceNormal<double>{f.nx, f.ny, f.wn}, FaceNormal<double>{b.nx, b.ny, b.wn});
}

template <class T>
T Euler::wall_pressure(const WallFace& wf, const Cons<T>& w0, const Cons<T>& w1) const {
  const Face& f = faces_[wf.face];
  // stencil along the wall normal, either side: cell 1, cell 0 | cell 0, cell 1 (the wall side mirrored)
  const Cons<T> F = face_flux(f, std::array<Cons<T>, 4>{w1, w0, w0, w1});
  return (F[1] * f.nx + F[2] * f.ny) / f.S;
}

// The same with the face geometry n, b of face_flux_at (the normal's number type N).
template <class T, class N>
T Euler::wall_pressure_at(const WallFace& wf, const Cons<T>& w0, const Cons<T>& w1, const FaceNormal<N>& n,
                          const FaceNormal<N>& b) const {
  const Face& f = faces_[wf.face];
  const Cons<T> F = face_flux_at(f, std::array<Cons<T>, 4>{w1, w0, w0, w1}, n, b);
  return (F[1] * n.nx + F[2] * n.ny) / f.S;
}

}  // namespace hopf
