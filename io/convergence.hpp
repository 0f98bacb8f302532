#pragma once
// The result files of hopf sweep --levels: DIR/convergence.csv (per Mach number each level's Ubar and omega,
// the Richardson extrapolate, the observed order, the grid convergence index and the band), convergence.png
// (each level's boundary, the extrapolate and its band) and the levels' part of DIR/summary.json.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "src/flutter/levels.hpp"

namespace hopf {

// Rank 0 only. title: the section and case for the plot, e.g. "NACA0012, mu_s = 10".
void write_convergence(const std::string& dir, const LevelSweeps& s, const std::string& title, const nlohmann::json& extra);

}  // namespace hopf
