#pragma once
// Airfoil section geometry: NACA 4-digit sections (closed trailing edge) or a coordinate file,
// both presented as a smooth curve parametrised by arc length from the leading edge.
#include <array>
#include <string>
#include <vector>

namespace hopf {

using Vec2 = std::array<double, 2>;

class Airfoil {
 public:
  // "naca0012", "NACA2412", ... (4 digits). Closed trailing edge (last coefficient -0.1036).
  static Airfoil naca4(const std::string& name);
  // Two columns x y; Selig order (upper TE -> LE -> lower TE) or Lednicer order (upper LE->TE, lower
  // LE->TE) are both accepted; lines that do not parse as two numbers are skipped as headers.
  static Airfoil from_file(const std::string& path);

  const std::string& name() const { return name_; }
  // Arc length of the upper (side = +1) or lower (side = -1) surface, LE to TE.
  double length(int side) const;
  // Point at arc length s from the leading edge along the given side.
  Vec2 at(int side, double s) const;

 private:
  struct Side {
    std::vector<double> s, x, y;  // dense polyline, s = cumulative arc length from the LE
  };
  static Side make_side(std::vector<Vec2> pts);
  Vec2 interp(const Side& c, double s) const;

  std::string name_;
  Side upper_, lower_;
};

}  // namespace hopf
