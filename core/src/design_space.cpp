// Design keys and the design space: keys resolved through the parameter tables.
#include "hydroride/design_space.hpp"

#include <cmath>
#include <stdexcept>

#include "hydroride/parameter_tables.hpp"

namespace hydroride {

namespace {

std::vector<std::string_view> split(std::string_view key) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string_view::npos ? dot : dot - start));
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

// The designable parameter `field` of `s` in its table, or nullptr: every real parameter
// of the tables (`hydroride params`) is a design key; counts and choices are not.
template <class S>
double* table_value(std::span<const Param<S>> table, S& s, std::string_view field) {
  const Param<S>* param = find_param(table, field);
  return param && param->designable() ? &param->real_of(s) : nullptr;
}

}  // namespace

double* candidate_value(Candidate& candidate, std::string_view key) {
  const auto parts = split(key);
  TruckParams& truck = candidate.truck;
  if (parts[0] == "truck") {
    if (parts.size() == 2) return table_value(truck_parameters(), truck, parts[1]);
    if (parts.size() == 3 && parts[1] == "front") return table_value(axle_parameters(), truck.front, parts[2]);
    if (parts.size() == 3 && parts[1] == "rear") return table_value(axle_parameters(), truck.rear, parts[2]);
    if (parts.size() == 4 && parts[1] == "load_case") {
      for (auto& load : truck.load_cases) {
        if (load.name == parts[2]) return table_value(load_case_parameters(), load, parts[3]);
      }
    }
    return nullptr;
  }
  if (parts[0] == "strut" && parts.size() == 3) {
    if (parts[1] == "front") return table_value(strut_parameters(), truck.strut_front, parts[2]);
    if (parts[1] == "rear") return table_value(strut_parameters(), truck.strut_rear, parts[2]);
    return nullptr;
  }
  if (parts[0] == "controller" && parts.size() == 3 && parts[1] == candidate.controller.name)
    return table_value(controller_parameters(), candidate.controller, parts[2]);
  return nullptr;
}

bool is_design_key(const Candidate& base, std::string_view key) {
  Candidate copy = base;
  return candidate_value(copy, key) != nullptr;
}

DesignSpace::DesignSpace(std::vector<DesignVariable> variables, const Candidate& base)
    : variables_(std::move(variables)) {
  for (const auto& v : variables_) {
    if (v.keys.empty()) throw std::invalid_argument(v.name + ": sets no key");
    for (const auto& key : v.keys) {
      if (!is_design_key(base, key))
        throw std::invalid_argument(key + ": not a numeric key of the truck, its struts or the "
                                          "controller being designed");
    }
    if (!(std::isfinite(v.lower) && std::isfinite(v.upper) && v.lower < v.upper))
      throw std::invalid_argument(v.name + ": bounds [" + std::to_string(v.lower) + ", " +
                                  std::to_string(v.upper) + "] must be finite with lower < upper");
    if (v.scale == Scale::log && !(v.lower > 0.0))
      throw std::invalid_argument(v.name + ": a log-scale variable needs lower > 0");
  }
}

double DesignSpace::value_of_unit(int variable, double unit) const {
  const DesignVariable& v = variables_[variable];
  if (v.scale == Scale::log) return v.lower * std::pow(v.upper / v.lower, unit);
  return v.lower + (v.upper - v.lower) * unit;
}

double DesignSpace::unit_of_value(int variable, double value) const {
  const DesignVariable& v = variables_[variable];
  if (v.scale == Scale::log) return std::log(value / v.lower) / std::log(v.upper / v.lower);
  return (value - v.lower) / (v.upper - v.lower);
}

Candidate DesignSpace::apply(const Candidate& base, const double* values) const {
  Candidate candidate = base;
  for (std::size_t i = 0; i < variables_.size(); ++i) {
    for (const auto& key : variables_[i].keys) *candidate_value(candidate, key) = values[i];
  }
  return candidate;
}

std::vector<Candidate> DesignSpace::apply(const Candidate& base, const Eigen::MatrixXd& batch) const {
  if (batch.rows() != dimension())
    throw std::invalid_argument("a batch needs one row per design variable (" +
                                std::to_string(dimension()) + "), not " + std::to_string(batch.rows()));
  std::vector<Candidate> candidates;
  candidates.reserve(batch.cols());
  for (Eigen::Index c = 0; c < batch.cols(); ++c) candidates.push_back(apply(base, batch.col(c).data()));
  return candidates;
}

}  // namespace hydroride
