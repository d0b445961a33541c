// A named design space (STYLE.md 3): the numeric keys of a study that a vector of numbers
// sets, with bounds and scales, mapping each column of a batch matrix onto a candidate.
//
// Keys name a value of a candidate the way a study file does:
//   truck.wheelbase_m, truck.front.tyre_stiffness_Npm, truck.load_case.loaded.cg_height_m,
//   strut.rear.valve_diameter_m, strut.front.precharge_Pa,
//   controller.<controller name>.c_sky_front_Nspm
// One variable may set several keys at once (a tie: front and rear struts together).
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "hydroride/simulate.hpp"

namespace hydroride {

enum class Scale { linear, log };

struct DesignVariable {
  std::string name;               // how reports label it (the first key, or the study's name)
  std::vector<std::string> keys;  // every key it sets; more than one is a tie
  double lower = 0.0, upper = 1.0;
  Scale scale = Scale::linear;
};

// The numeric value `key` names in `candidate`, or nullptr when the key names none
// (unknown, or a controller other than the candidate's). Throws nothing.
double* candidate_value(Candidate& candidate, std::string_view key);
// True when `key` names a numeric value of some candidate of this truck.
bool is_design_key(const Candidate& base, std::string_view key);

class DesignSpace {
 public:
  DesignSpace() = default;
  // Checks every key against `base` and the bounds; throws std::invalid_argument naming
  // the variable and what is wrong.
  DesignSpace(std::vector<DesignVariable> variables, const Candidate& base);

  int dimension() const { return static_cast<int>(variables_.size()); }
  const std::vector<DesignVariable>& variables() const { return variables_; }

  // Unit-cube coordinate in [0, 1] to the variable's value (geometric for log scale),
  // and back.
  double value_of_unit(int variable, double unit) const;
  double unit_of_value(int variable, double value) const;

  // The base candidate with the variables set to `values` (physical units).
  Candidate apply(const Candidate& base, const double* values) const;
  // One candidate per column of `batch` (rows: variables, physical units).
  std::vector<Candidate> apply(const Candidate& base, const Eigen::MatrixXd& batch) const;

 private:
  std::vector<DesignVariable> variables_;
};

}  // namespace hydroride
