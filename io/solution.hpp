#pragma once
// Flow solutions as files: the state gathered in global block layout (independent of the rank count),
// HDF5 with an XDMF description for ParaView (grid points, density, velocity, pressure, Mach, C_p per
// cell), and the wall C_p as CSV.
#include <string>
#include <vector>

#include "src/discretisation/global_state.hpp"

namespace hopf {

// Writes DIR/NAME.h5 and DIR/NAME.xdmf (rank 0 only; atomic); gamma and p_inf set p and the C_p reference.
void write_solution(const std::string& dir, const std::string& name, const std::vector<Block>& blocks,
                    const std::vector<double>& state, double gamma, double p_inf);

// Writes DIR/NAME.h5 and DIR/NAME.xdmf with named cell fields of 4 components each (global cell
// order, 4 values per cell), e.g. the real and imaginary parts of an eigenvector (rank 0 only).
void write_cell_fields(const std::string& dir, const std::string& name, const std::vector<Block>& blocks,
                       const std::vector<std::pair<std::string, std::vector<double>>>& fields);

}  // namespace hopf
