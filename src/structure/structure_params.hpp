#pragma once
// Pitch-plunge section of eq. (8) (case file section [structure]; Table 1 of the paper).
#include "blocks/keys.hpp"

namespace hopf {

struct StructureParams {
  double mu_s = 10.0;     // airfoil-to-fluid mass ratio m / (pi rho b^2); required in the case file
  double r_alpha = 0.539; // radius of gyration about the elastic axis, semichords
  double x_alpha = -0.2;  // elastic axis to centre of mass, as eq. (8) uses it (DESIGN.md s1)
  double omega_r = 0.343; // plunge / pitch natural frequency ratio
  double x_ea = 0.4;      // elastic axis, chords from the leading edge
  double y_ea = 0.0;
  double k_alpha3 = 0.0;  // cubic pitch stiffness: spring moment K_alpha (alpha + k_alpha3 alpha^3), alpha in rad
};

template <class V>
void visit_keys(StructureParams& p, V& v) {  // [structure]
  v.real("mu_s", p.mu_s, "mass ratio m / (pi rho b^2)", positive("the mass ratio must be positive"), kRequired);
  v.real("r_alpha", p.r_alpha, "radius of gyration about the elastic axis, semichords",
         positive("the radius of gyration must be positive"));
  v.real("x_alpha", p.x_alpha, "elastic axis to centre of mass as eq. (8) uses it, semichords", open(-2, 2));
  v.real("omega_r", p.omega_r, "plunge / pitch natural frequency ratio", positive("the frequency ratio must be positive"));
  v.real("x_ea", p.x_ea, "elastic axis, chords from the leading edge", open(-10, 10));
  v.real("y_ea", p.y_ea, "elastic axis height, chords", open(-10, 10));
  v.real("k_alpha3", p.k_alpha3, "cubic pitch stiffness: moment K_alpha (alpha + k_alpha3 alpha^3), alpha in radians; > 0 hardening",
         open(-1e9, 1e9, "must be a finite number"));
}

void check(const StructureParams& p);  // the ranges, and r_alpha^2 > x_alpha^2

}  // namespace hopf
