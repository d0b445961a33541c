// The files of `hydroride sensitivity`, each written whole or not at all (atomic_file.hpp):
//   DIR/sensitivity.json   inputs (name, law, keys), outputs, settings, Morris effects and
//                          Sobol indices with their intervals and the convergence verdict
//   DIR/summary.md         per output: inputs ranked by total Sobol index (and by Morris
//                          mu*), with intervals, and whether the sample was large enough
//   DIR/sobol_indices.csv  output,input,first,first_low,first_high,total,total_low,total_high,resolved
//   DIR/morris_effects.csv output,input,mu,mu_star,sigma (the output's unit per input range)
// scripts/plot_uq.py draws the bar chart of the indices and the Morris mu*-sigma plane.
// Throws InputError naming a file that cannot be written.
#pragma once

#include <filesystem>

#include "hydroride/optimize/uq/sensitivity_run.hpp"

namespace hydroride::optimize::uq {

void write_sensitivity_outputs(const std::filesystem::path& dir, const SensitivityRun& run);

}  // namespace hydroride::optimize::uq
