// Writes simulation results for people and for other tools: metrics as JSON, the
// controller comparison as Markdown and CSV (improvements over a baseline beside the
// paper's), and recorded runs as CSV. Every column carries its unit.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hydroride/metrics.hpp"
#include "hydroride/simulate.hpp"
#include "hydroride/studies/study.hpp"

namespace hydroride::studies {

// results[s][c]: scenario s of the study, controller c.
using ResultGrid = std::vector<std::vector<RunResult>>;

// { "<scenario>": { "<controller>": { <metric>: value, ..., "status", "reason" } } }
void write_metrics_json(const std::filesystem::path& file, const Study& study,
                        const ResultGrid& results);
// Per group (a lone scenario, or a set's members together) and metric: each controller's
// value (a set's mean) and its improvement over `passive` (100 (1 - value / passive),
// paired road by road), the paper's figure where it gives one, then the member count and
// the 95% intervals of the mean and of the improvement (empty for a lone scenario).
void write_comparison_csv(const std::filesystem::path& file, const Study& study,
                          const ResultGrid& results);
void write_comparison_markdown(const std::filesystem::path& file, const Study& study,
                               const ResultGrid& results);
// The Markdown comparison as text (also printed by `simulate`).
std::string comparison_markdown(const Study& study, const ResultGrid& results);
// The terminal's short form of it: per group and controller the RMS heave, pitch and roll
// accelerations (a set's mean) and their improvements over `passive` (a set's with its
// 95% interval), one line each.
std::string comparison_summary(const Study& study, const ResultGrid& results);
// One row per recorded sample; `every` keeps every n-th row.
void write_timeseries_csv(const std::filesystem::path& file, const TimeSeries& series, int every);

// 100 (1 - value / reference), the improvement of docs/model.md 7.
double improvement_pct(double value, double reference);

}  // namespace hydroride::studies
