// Two fronts judged alike (see the header).
#include "hydroride/optimize/pareto/front_comparison.hpp"

#include <stdexcept>
#include <string>

#include "hydroride/optimize/pareto/front_spread.hpp"
#include "hydroride/optimize/pareto/hypervolume.hpp"
#include "hydroride/optimize/pareto/pareto_archive.hpp"

namespace hydroride::optimize {

namespace {

double widest_gap(const std::vector<std::vector<double>>& front) {
  if (front.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  return nearest_neighbour_spacing(front).max;
}

// The side's front on the validation roads: its feasible points' validation objectives,
// the non-dominated ones.
std::vector<std::vector<double>> validation_front(const FrontSide& side) {
  if (side.validation.size() != side.training.size() || side.validation_feasible.size() != side.training.size())
    throw std::invalid_argument("compare_fronts: " + std::to_string(side.validation.size()) +
                                " validation points and " + std::to_string(side.validation_feasible.size()) +
                                " feasibility flags for " + std::to_string(side.training.size()) + " points");
  std::vector<std::vector<double>> feasible, front;
  for (std::size_t k = 0; k < side.validation.size(); ++k) {
    if (side.validation_feasible[k]) feasible.push_back(side.validation[k]);
  }
  for (const std::size_t k : non_dominated(feasible)) front.push_back(feasible[k]);
  return front;
}

}  // namespace

int dominated_count(const std::vector<std::vector<double>>& by, const std::vector<std::vector<double>>& of) {
  int count = 0;
  for (const auto& b : of) {
    for (const auto& a : by) {
      if (dominates(a, b)) {
        ++count;
        break;
      }
    }
  }
  return count;
}

FrontComparison compare_fronts(const FrontSide& ours, const FrontSide& peer,
                               const std::vector<double>& reference_point) {
  FrontComparison out;
  out.ran = true;
  const auto judge_training = [&](const FrontSide& side, const FrontSide& other, FrontJudgement& j) {
    j.points = static_cast<int>(side.training.size());
    j.hypervolume = hypervolume(side.training, reference_point);
    j.widest_gap = widest_gap(side.training);
    j.dominated_by_other = dominated_count(other.training, side.training);
  };
  judge_training(ours, peer, out.ours);
  judge_training(peer, ours, out.peer);
  if (!ours.validated || !peer.validated) return out;
  const auto ours_front = validation_front(ours), peer_front = validation_front(peer);
  const auto judge_validation = [&](const FrontSide& side, const std::vector<std::vector<double>>& front,
                                    const std::vector<std::vector<double>>& other, FrontJudgement& j) {
    j.validated = true;
    for (const bool f : side.validation_feasible) j.validation_feasible += f ? 1 : 0;
    j.validation_points = static_cast<int>(front.size());
    j.validation_hypervolume = hypervolume(front, reference_point);
    j.validation_widest_gap = widest_gap(front);
    j.validation_dominated_by_other = dominated_count(other, front);
  };
  judge_validation(ours, ours_front, peer_front, out.ours);
  judge_validation(peer, peer_front, ours_front, out.peer);
  return out;
}

}  // namespace hydroride::optimize
