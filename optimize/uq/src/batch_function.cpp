// The OpenTURNS evaluation that forwards whole samples to a batch evaluator.
#include "hydroride/optimize/uq/batch_function.hpp"

#include <stdexcept>

namespace hydroride::optimize::uq {

namespace {

OT::Description description_of(const std::vector<std::string>& names) {
  OT::Description description(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) description[i] = names[i];
  return description;
}

}  // namespace

BatchEvaluation::BatchEvaluation(SampleFunction evaluator, const std::vector<std::string>& inputs,
                                 const std::vector<std::string>& outputs)
    : evaluator_(std::move(evaluator)), input_dimension_(inputs.size()), output_dimension_(outputs.size()) {
  setInputDescription(description_of(inputs));
  setOutputDescription(description_of(outputs));
}

OT::Sample BatchEvaluation::operator()(const OT::Sample& sample) const {
  if (sample.getDimension() != input_dimension_)
    throw std::logic_error("BatchEvaluation: a sample of dimension " + std::to_string(sample.getDimension()) +
                           " for a function of " + std::to_string(input_dimension_) + " inputs");
  ++*batch_calls_;
  OT::Sample result = evaluator_(sample);
  if (result.getSize() != sample.getSize() || result.getDimension() != output_dimension_)
    throw std::logic_error("BatchEvaluation: the evaluator answered " + std::to_string(result.getSize()) + " x " +
                           std::to_string(result.getDimension()) + " for " + std::to_string(sample.getSize()) +
                           " x " + std::to_string(output_dimension_));
  result.setDescription(getOutputDescription());
  callsNumber_.fetchAndAdd(sample.getSize());
  return result;
}

OT::Point BatchEvaluation::operator()(const OT::Point& point) const {
  OT::Sample one(1, point);
  return (*this)(one)[0];
}

OT::Function batch_function(SampleFunction evaluator, const std::vector<std::string>& inputs,
                            const std::vector<std::string>& outputs) {
  return OT::Function(new BatchEvaluation(std::move(evaluator), inputs, outputs));
}

}  // namespace hydroride::optimize::uq
