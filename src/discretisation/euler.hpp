#pragma once
// The semi-discrete Euler equations dw/dt = R(w) on this rank's sub-blocks (paper eq. 6, residual sign
// of dynamic systems: R = -(1/volume) sum of face fluxes). One templated face kernel serves the
// residual (double), the exact "second-order" Jacobian A_ff (Dual<16>: the four stencil cells),
// the "modified-order" Jacobian Abar_ff (Dual<8>: the two MUSCL face states, assigned to the two
// cells beside the face) and exact Jacobian-vector products (Dual<1>).
#include <array>
#include <cstdint>
#include <vector>

#include "mpi/halo.hpp"
#include "src/linalg/block_matrix.hpp"
#include "src/physics/gas.hpp"
#include "src/physics/grid_state.hpp"
#include "src/physics/muscl.hpp"
#include "src/physics/shock_dissipation.hpp"

namespace hopf {

struct FlowConfig {
  double gamma = 1.4;
  Prim<double> inf{1.0, 1.0, 0.0, 1.0 / (1.4 * 0.25)};  // free stream (rho, u, v, p)
  MusclParams muscl;
  // Far-field state corrected by the point vortex of the airfoil's circulation Gamma = C_l / 2 at
  // the quarter chord, with the Prandtl-Glauert factor of Usab & Murman (1983). Off by default.
  bool farfield_vortex = false;
  double vortex_x = 0.25, vortex_y = 0.0;
  double contact_band = 0.0;  // Osher's contact path blended over |q*| < band a (0: switched; osher.hpp)
  double sonic_band = 0.0;    // Osher's sonic switches smoothed over |lambda| < band a (0: switched; osher.hpp)
  ShockDissipationParams shock;  // the sensor-switched second-difference dissipation (shock_dissipation.hpp)
};

// A test hook for fault handling: from the call-th residual on, a NaN in rank `rank`'s first cell, or
// (throw_instead) at the call-th residual an exception on that rank only. Set by the command line
// from HOPF_INJECT_NAN / HOPF_INJECT_THROW=RANK:CALL; taken by every Euler made afterwards.
struct FaultInjection {
  int rank = -1;
  long call = 0;
  bool throw_instead = false;
};
void inject_faults(const FaultInjection& f);
const FaultInjection& injected_faults();

class Euler {
 public:
  enum Kind : uint8_t { kCell = 0, kWall = 1, kFar = 2 };  // what a stencil position holds
  enum Type : uint8_t { kInterior = 0, kWallGhostLeft, kWallGhostRight, kFarfield };
  struct Face {
    std::array<size_t, 4> slot;  // per stencil position; for kWall/kFar the interior cell it derives from
    std::array<uint8_t, 4> kind;
    int bface = -1;      // boundary face whose geometry the kWall/kFar positions use
    double bsign = 1.0;  // +1 when that face's normal points out of the domain
    int left = -1, right = -1;  // local cell ids beside the face, -1 for ghosts
    uint8_t type = kInterior;
    double nx = 0, ny = 0, S = 0, wn = 0, mx = 0, my = 0;  // unit normal (low -> high index), length, speed, midpoint
  };
  // A face's unit normal and normal speed in the number type N of the face kernel's geometry.
  template <class N>
  struct FaceNormal {
    N nx, ny, wn;
  };

  Euler(const Layout& layout, const Comm& comm, FlowConfig cfg);

  const Layout& layout() const { return layout_; }
  const Comm& comm() const { return comm_; }
  const HaloPlan& halo() const { return halo_; }
  FlowConfig& config() { return cfg_; }
  const FlowConfig& config() const { return cfg_; }
  const std::vector<Face>& faces() const { return faces_; }
  int local_cells() const { return int(cell_slot_.size()); }
  const std::vector<size_t>& cell_slot() const { return cell_slot_; }
  const std::vector<double>& volume() const { return volume_; }
  // the global (rank-independent) id of each local cell, and of the cell behind every slot
  // (interior or halo; -1 for boundary ghosts)
  const std::vector<int>& cell_global() const { return cell_global_; }
  const std::vector<int>& slot_global() const { return slot_global_; }

  void set_grid(const GridState& g);  // face normals, lengths, speeds, midpoints; cell volumes

  Field make_field() const { return Field(layout_, comm_, 4); }
  void fill(Field& w, const Prim<double>& q) const;  // uniform state

  // Fills f's halo from the ranks and blocks around (the kernels below read it and never fill it).
  void fill_halo(Field& f) const { exchange_halo(halo_, f); }

  // R(w) on the interior cells; w's halo filled by the caller (fill_halo). extended: the face fluxes and their sums
  // in binary128 (quad.hpp), R rounded to double once at the end. Its round-off is then far below that
  // of the converged state's own rounding, so Newton steps on it end on the double nearest the root
  // (to an ulp or so), whatever path, and whatever rank count, led there. About 115x the cost.
  void residual(const Field& w, Field& R, bool extended = false) const;
  // Exact A = dR/dw, and the modified-order Abar, on their patterns (w's halo filled).
  void jacobian_exact(const Field& w, BlockMatrix<4>& A) const;
  void jacobian_modified(const Field& w, BlockMatrix<4>& A) const;
  BlockMatrix<4> pattern_exact() const;     // cross stencil, two cells each way
  BlockMatrix<4> pattern_modified() const;  // face neighbours only
  // Av = A v exactly (v's and w's halos filled by the caller).
  void jvp(const Field& w, const Field& v, Field& Av) const;
  // dR/de at fixed w for a change of the grid's face normals and speeds at the rates rate[f] =
  // (dnx/de, dny/de, dwn/de) per face (face lengths and cell volumes fixed: a rigid motion), exact (dual
  // numbers through the face kernel). w's halo filled by the caller.
  void geometry_jvp(const Field& w, const std::vector<std::array<double, 3>>& rate, Field& out) const;
  // Far-field states for a circulation C_l (only with FlowConfig::farfield_vortex).
  void set_farfield_circulation(double CL);
  // A new free stream (config().inf and every far-field face's reference state; the vortex correction,
  // where on, is reset to none until the next set_farfield_circulation): a change of Mach number.
  void set_freestream(const Prim<double>& inf) {
    cfg_.inf = inf;
    face_inf_.assign(faces_.size(), inf);
  }
  // Local pseudo-time steps dt_i = cfl vol_i / sum_faces (|q| + a) S.
  void local_timestep(const Field& w, double cfl, std::vector<double>& dt) const;

  // Block number and cell indices (i, j) within the block of local cell c (for messages).
  std::array<int, 3> cell_block_ij(int c) const { return cell_ij_[c]; }

  // Field <-> vector over local cells (4 per cell).
  void gather(const Field& f, double* v) const;
  void scatter(const double* v, Field& f) const;

  // The wall faces of the local cells, each with the two cells beside it along the wall normal.
  struct WallFace {
    int face, cell0, cell1;  // face index, local cell ids at depth 0 and 1
    double sign;             // +1 when the face normal points into the fluid
  };
  const std::vector<WallFace>& wall_faces() const { return walls_; }
  // The scheme's own wall pressure: the normal momentum flux per unit length of the slip-wall face's
  // mirrored Riemann problem (the same number the residual uses), from the conserved states of the
  // two cells beside the face (its whole stencil). T = double or Dual<8> (seeds of w0 then w1).
  template <class T>
  T wall_pressure(const WallFace& wf, const Cons<T>& w0, const Cons<T>& w1) const;
  // The wall pressure of wf at the state w (its two cells) and its rate along a grid motion (rate as in
  // geometry_jvp), exact.
  std::pair<double, double> wall_pressure_rate(const WallFace& wf, const Field& w,
                                               const std::vector<std::array<double, 3>>& rate) const;

 private:
  template <class T>
  void residual_as(const Field& w, Field& R) const;
  void dual_derivative(const Field& w, const Field* v, const std::vector<std::array<double, 3>>* rate, Field& out) const;
  template <class T>
  Cons<T> face_flux(const Face& f, const std::array<Cons<T>, 4>& w) const;
  template <class T, class N>
  Cons<T> face_flux_at(const Face& f, const std::array<Cons<T>, 4>& w, const FaceNormal<N>& n, const FaceNormal<N>& b) const;
  template <class T, class N>
  T wall_pressure_at(const WallFace& wf, const Cons<T>& w0, const Cons<T>& w1, const FaceNormal<N>& n,
                     const FaceNormal<N>& b) const;
  template <class T, class N>
  Prim<T> position_state(const Face& f, int pos, const Cons<T>& w, const FaceNormal<N>& b) const;
  template <class T, class N>
  void wall_ghosts(const Face& f, std::array<Prim<T>, 4>& q, const FaceNormal<N>& b) const;
  void build_faces();

  const Layout& layout_;
  Comm comm_;
  FlowConfig cfg_;
  HaloPlan halo_;
  Field shape_;  // slot arithmetic
  std::vector<Face> faces_;
  std::vector<size_t> cell_slot_;
  std::vector<int> slot_local_;  // slot -> local cell id, -1 for halo slots
  std::vector<int> cell_global_, slot_global_;
  std::vector<double> volume_;
  std::vector<WallFace> walls_;
  std::vector<std::array<int, 3>> cell_ij_;  // per local cell: block, i, j
  FaultInjection fault_;                      // the test hook, as injected_faults() was at construction
  mutable long residual_calls_ = 0;
  std::vector<std::array<int, 3>> face_origin_;  // local sub-block, i, j of the face's first point (block indices)
  std::vector<uint8_t> face_dir_;                // 0: i-face, 1: j-face
  std::vector<Prim<double>> face_inf_;           // far-field reference state per face
  // per local cell its four faces (i-low, i-high, j-low, j-high): residuals, products and Jacobians are
  // summed cell by cell in this fixed order, so they are bitwise the same on any number of ranks
  std::vector<std::array<int, 4>> cell_faces_;
};

}  // namespace hopf
