// `hydroride modes --compare-seeds N`: the spectral RMS against the mean of N time-domain
// simulations on N road seeds, for each passive operating point, twice: with the real
// orifice dampers (how good the statistical linearisation is) and with linear struts of
// the same rates and equivalent damping (where the spectral result is exact in
// expectation, so it must fall inside the Monte Carlo interval).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "modes_report.hpp"

namespace hydroride::app {

// `study` and `overrides` are the study file and the command line's --set, and each
// point carries its candidate; each seed re-reads the study with scenario.<name>.seed = k (k = 1..seeds) for every analysed
// scenario. Writes DIR/time_domain_comparison.json and .md and returns the Markdown.
std::string compare_with_simulation(const std::string& study, const std::vector<std::string>& overrides,
                                    const std::vector<OperatingPoint>& points, int seeds,
                                    const std::filesystem::path& out);

}  // namespace hydroride::app
