// `hydroride uncertainty`: the study's [uncertain.*] laws propagated through one design,
// or two on the same samples (common random numbers), over the evaluated scenarios. One
// sample (Monte Carlo or LHS, [uncertainty] samples = N, seed) of the uncertain inputs
// runs through each design (search 0: the design, 1: the baseline of DIR/evaluations.csv,
// so a killed run resumes); per output (a metric aggregated over the scenarios) the mean,
// std and 5/50/95% quantiles with 95% intervals (sample_statistics.hpp), per event its
// probability with a Wilson interval, and, with a baseline, the paired difference design
// - baseline of each output and of each event's indicator with Student-t intervals.
// The intervals treat the samples as independent draws: exact in law for Monte Carlo,
// conservative for LHS (whose stratification makes means vary less than that).
//
// A sample that does not run on some scenario (a payload or temperature where the truck
// cannot stand) is counted, with its own probability and interval, and left out of the
// outputs' statistics (and of a comparison, for both designs). Deterministic for a seed
// at any thread count, batch size or rank count.
#pragma once

#include <string>
#include <vector>

#include "hydroride/optimize/uq/sample_run.hpp"
#include "hydroride/optimize/uq/sample_statistics.hpp"
#include "hydroride/optimize/uq/sensitivity_run.hpp"
#include "hydroride/optimize/uq/uq_spec.hpp"

namespace hydroride::optimize::uq {

// One design: its study (with the design's values applied) and its optimiser sections.
struct DesignUnderStudy {
  std::string label;  // "design", "baseline", or the design file's name
  const studies::StudyDocument* document = nullptr;
  const studies::Study* study = nullptr;
  const OptimizeSpec* spec = nullptr;
};

struct DesignOutcome {
  std::string label;
  std::vector<std::vector<double>> outputs;  // [output][sample]; NaN where it did not run
  std::vector<std::vector<double>> events;   // [event][sample]: 1 when it holds, 0, NaN
  int failed = 0;
  std::string first_failure;
  studies::ProportionInterval failure;       // P(a sample does not run)
  std::vector<OutputSummary> summaries;      // [output], over the samples that ran
  std::vector<studies::ProportionInterval> event_rates;  // [event], over the samples that ran
};

struct UncertaintyRun {
  std::string study;
  std::vector<InputInfo> inputs;
  std::vector<std::string> outputs, events, scenarios;
  UncertaintySpec spec;
  std::vector<std::vector<double>> sample;  // [sample][input], physical values
  std::vector<DesignOutcome> designs;       // one or two
  // With two designs: design - baseline, over the samples both ran.
  std::vector<studies::MeanInterval> output_differences, event_differences;
  int session_evaluations = 0, replayed = 0;
  double session_time_s = 0.0;
};

inline const std::vector<double> kReportedQuantiles = {0.05, 0.5, 0.95};

// `designs`: one or two (the second is the baseline of the comparison); the uncertain
// laws and [uncertainty] are read from the first's document.
UncertaintyRun run_uncertainty(const std::vector<DesignUnderStudy>& designs, SampleRunOptions options);

}  // namespace hydroride::optimize::uq
