#pragma once
// One-dimensional point distributions on [0, L] with prescribed end spacings.
#include <vector>

namespace hopf {

// n intervals, first spacing d0, total length L; spacing grows (or shrinks) geometrically.
// Returns n + 1 coordinates from 0 to L.
std::vector<double> geometric_distribution(int n, double d0, double L);

// n intervals on [0, L] with spacings d0 at 0 and d1 at L, by Vinokur's two-sided tanh stretching
// (J. Comput. Phys. 50, 1983); the end spacings are then matched to 1e-6 by a few corrections.
std::vector<double> two_sided_distribution(int n, double d0, double d1, double L);

}  // namespace hopf
