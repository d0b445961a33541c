// An OpenTURNS function whose whole input sample goes to one C++ batch evaluator: the
// bridge that lets OpenTURNS' designs of experiments and estimators drive hydroride's
// batched, threaded (or MPI) evaluation of candidates. OpenTURNS calls
// operator()(const Sample&) once per sample it evaluates; the batch evaluator decides
// how to cut it (SimulatorEvaluator spreads it over the executor's cells). A single point is a
// batch of one.
//
// The batch evaluator must return one row per input row with output_dimension columns;
// a mismatch throws std::logic_error (a programming error, not a user's). Exceptions of
// the evaluator pass through unchanged (OpenTURNS does not catch them).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <openturns/OT.hxx>

namespace hydroride::optimize::uq {

using SampleFunction = std::function<OT::Sample(const OT::Sample&)>;

class BatchEvaluation final : public OT::EvaluationImplementation {
 public:
  BatchEvaluation(SampleFunction evaluator, const std::vector<std::string>& inputs,
                  const std::vector<std::string>& outputs);

  BatchEvaluation* clone() const override { return new BatchEvaluation(*this); }
  OT::Point operator()(const OT::Point& point) const override;
  OT::Sample operator()(const OT::Sample& sample) const override;
  OT::UnsignedInteger getInputDimension() const override { return input_dimension_; }
  OT::UnsignedInteger getOutputDimension() const override { return output_dimension_; }
  // How many batches the evaluator was called with (a test checks it is one per design).
  int batch_calls() const { return *batch_calls_; }

 private:
  SampleFunction evaluator_;
  OT::UnsignedInteger input_dimension_, output_dimension_;
  std::shared_ptr<int> batch_calls_ = std::make_shared<int>(0);  // shared by clones
};

// The OpenTURNS function of a batch evaluator.
OT::Function batch_function(SampleFunction evaluator, const std::vector<std::string>& inputs,
                            const std::vector<std::string>& outputs);

}  // namespace hydroride::optimize::uq
