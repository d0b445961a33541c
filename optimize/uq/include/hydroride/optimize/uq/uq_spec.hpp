// What `hydroride sensitivity` and `hydroride uncertainty` ask of a study: the sections
// [uncertain.<name>], [sensitivity] and [uncertainty], read and checked here, once, where
// they enter (every error is one line naming the file, the key and the value). The study
// also needs the optimiser's sections (optimize_spec.hpp): [optimize] names the designed
// controller and the evaluated scenarios, [design.<name>] the design variables.
//
// Every key of [uncertain.<name>], [sensitivity] and [uncertainty], with its default,
// bounds and an example, is documented in docs/study-files.md.
//
// How uncertain scenario keys reach the batched evaluator: the executor runs every
// candidate on every scenario, so a sample's payload and gas temperature are carried by
// its candidate, exactly: the payload as a load case of the candidate's truck built by
// payload_body (the evaluated scenarios then drive that load case), the gas temperature
// T by re-stating each strut's precharge at T for the same gas charge (n from the
// precharge at T0, the precharge becomes the van der Waals pressure of n at T). Every
// sample then runs on every evaluated scenario, in large batches, under MPI unchanged.
// An uncertain payload needs scenarios without a lateral payload offset.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <openturns/OT.hxx>

#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/optimize/uq/morris.hpp"
#include "hydroride/optimize/uq/sobol_analysis.hpp"
#include "hydroride/simulate.hpp"
#include "hydroride/studies/study_document.hpp"

namespace hydroride::optimize::uq {

enum class UncertainTarget { candidate_keys, payload_fraction, gas_temperature };

struct UncertainParameter {
  std::string name;
  UncertainTarget target = UncertainTarget::candidate_keys;
  std::vector<std::string> keys;  // candidate_keys: every key it sets
  bool factor = false;
  OT::Distribution distribution;  // of the value (or factor)
  std::string law;                // for reports: "normal(mean 1, std 0.02)"
};

// One output: a metric aggregated over the evaluated scenarios.
struct OutputSpec {
  std::string metric;
  int metric_index = 0;  // into DesignProblem::metric_names
  studies::AggregateSpec aggregate;
};

// An event per sample: the metric aggregated over the scenarios, compared with a value.
struct EventSpec {
  std::string name;  // "bumpstop_hits > 0"
  OutputSpec value;
  studies::EventOp op = studies::EventOp::greater;
  double threshold = 0.0;
};

struct SensitivitySpec {
  bool morris = true, sobol = true;
  bool design = true;
  std::vector<OutputSpec> outputs;
  SobolSettings sobol_settings;
  MorrisSettings morris_settings;
  int batch = 4096;
};

struct UncertaintySpec {
  int samples = 1000;
  bool latin_hypercube = true;
  std::uint64_t seed = 1;
  std::vector<OutputSpec> outputs;
  std::vector<EventSpec> events;
  int batch = 4096;
};

inline constexpr const char* kPayloadKey = "scenario.payload_fraction";
inline constexpr const char* kGasTemperatureKey = "scenario.gas_temperature_K";
inline constexpr int kMinSobolBootstrap = 20;
inline constexpr int kMinUncertaintySamples = 20;

// The [uncertain.*] tables (sorted by name), checked against `base` (the designed
// candidate) and the [design] variables (an uncertain key may not also be a design
// variable unless it is a factor on it). Empty when the study has none.
std::vector<UncertainParameter> read_uncertain(const studies::StudyDocument& document, const Candidate& base,
                                               const OptimizeSpec& spec);
// [sensitivity]; `metrics` are the candidate's metric names. Throws InputError when the
// table is absent, or when it asks for no input at all.
SensitivitySpec read_sensitivity_spec(const studies::StudyDocument& document, const std::vector<std::string>& metrics,
                                      bool has_uncertain, bool has_design);
// [uncertainty]. Throws InputError when the table is absent.
UncertaintySpec read_uncertainty_spec(const studies::StudyDocument& document, const std::vector<std::string>& metrics);

// The output's column name: "<metric>" for the mean, "<metric>.<aggregate>" otherwise
// ("max_stroke_use.worst"); units stay in the metric's name.
std::string output_name(const OutputSpec& output);

}  // namespace hydroride::optimize::uq
