#pragma once
// Pitch-plunge section of eq. (8) (case file section [structure]; Table 1 of the paper).
namespace hopf {

struct StructureParams {
  double mu_s = 10.0;     // airfoil-to-fluid mass ratio m / (pi rho b^2); required in the case file
  double r_alpha = 0.539; // radius of gyration about the elastic axis, semichords
  double x_alpha = -0.2;  // elastic axis to centre of mass, as eq. (8) uses it (DESIGN.md s1)
  double omega_r = 0.343; // plunge / pitch natural frequency ratio
  double x_ea = 0.4;      // elastic axis, chords from the leading edge
  double y_ea = 0.0;
};

void check(const StructureParams& p);

}  // namespace hopf
