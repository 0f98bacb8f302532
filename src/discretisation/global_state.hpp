#pragma once
// A field moved over the ranks: the state of every cell in global block layout (independent of the
// rank count), for checkpoints, solution files and starts from another run.
#include <vector>

#include "src/discretisation/euler.hpp"

namespace hopf {

// On rank 0: the conserved state of every cell, 4 values per cell, in global cell id order (block by
// block, j-major). Empty on other ranks. Collective.
std::vector<double> gather_state(const Euler& E, const Field& w);
// The inverse: each rank takes its cells from a global-order array given on rank 0. Collective.
void scatter_state(const Euler& E, const std::vector<double>& global, Field& w);

}  // namespace hopf
