// The files of `hydroride uncertainty`, each written whole or not at all:
//   DIR/uncertainty.json  inputs, outputs, events, settings; per design the statistics of
//                         every output (mean, std, quantiles, each with low/high) and every
//                         event's probability with its Wilson interval; the comparison
//   DIR/summary.md        the same as tables, and the paired comparison read out
//   DIR/samples.csv       sample, each input (physical value), then per design each output
//                         (<design>.<output>, the metric's unit in its name) and event
//                         (1, 0; empty where the sample did not run): for histograms/ECDFs
// scripts/plot_uq.py draws histograms and empirical CDFs from samples.csv.
// Throws InputError naming a file that cannot be written.
#pragma once

#include <filesystem>

#include "hydroride/optimize/uq/uncertainty_run.hpp"

namespace hydroride::optimize::uq {

void write_uncertainty_outputs(const std::filesystem::path& dir, const UncertaintyRun& run);

}  // namespace hydroride::optimize::uq
