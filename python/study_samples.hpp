// The samples of a study's uncertainty or sensitivity analysis, as the Python module runs
// them: the model `hydroride sensitivity` and `hydroride uncertainty` build
// (optimize::uq::UqModel), fed rows exactly as their evaluations.csv records them, so a
// row read back from that file gives its metrics and outputs bit for bit.
//
// A row is one value per input, in the order of input_names(): first the [design]
// variables as their unit coordinate in [0, 1] when the analysis varies them (a
// sensitivity study with `design = true`; their physical value is the design's map of
// it, a log scale evenly in log), then each [uncertain.<name>] parameter's value. The
// outputs are the [sensitivity] (or, without one, [uncertainty]) table's metrics
// aggregated over the scenarios with the study's weights.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/uq/uq_model.hpp"
#include "hydroride/studies/run_budget.hpp"
#include "hydroride/studies/study_document.hpp"

namespace hydroride::python {

class StudySamples {
 public:
  // Reads the [uncertain.*] tables and the analysis table of `document`; InputError with
  // the command line's message for a bad one.
  StudySamples(const studies::StudyDocument& document, const studies::Study& study, const optimize::OptimizeSpec& spec);

  const std::vector<std::string>& input_names() const { return model_->input_names(); }
  const std::vector<std::string>& output_names() const { return output_names_; }
  const optimize::DesignProblem& problem() const { return model_->problem(); }

  struct Answers {
    std::vector<optimize::PointResult> points;  // [row]
    std::vector<double> outputs;                // [row][output]; NaN unless the row ran
  };
  // Rows (row-major, rows x input_names().size()) through the model on this process's
  // threads. InputError naming the row and input of a value outside its range (a unit
  // coordinate outside [0, 1], a value the parameter's law cannot take), and for a
  // batch past `budget` before any of it is built.
  Answers evaluate(const std::vector<double>& values, int rows, int columns, int threads,
                   const studies::RunBudget& budget) const;

 private:
  std::unique_ptr<optimize::uq::UqModel> model_;
  std::vector<optimize::uq::OutputSpec> outputs_;
  std::vector<std::string> output_names_;
};

}  // namespace hydroride::python
