// The method's front and the peer's judged alike (docs/model.md 20): each front's
// hypervolume and widest gap on the training roads and, for the points that keep every
// constraint there, on the validation roads, and how many of each front's points a point
// of the other front dominates.
#pragma once

#include <limits>
#include <vector>

namespace hydroride::optimize {

// How many points of `of` some point of `by` dominates (each counted once).
int dominated_count(const std::vector<std::vector<double>>& by, const std::vector<std::vector<double>>& of);

// One front as the comparison sees it: its points' training objectives and, when the
// study validates, the same points' validation objectives and feasibility there.
struct FrontSide {
  std::vector<std::vector<double>> training;
  bool validated = false;                        // the study has validation roads
  std::vector<std::vector<double>> validation;   // parallel to training when validated
  std::vector<bool> validation_feasible;         // parallel to validation
};

// Figures of one front against the other. On the validation roads the front is the
// non-dominated set of the points feasible there, by their validation objectives.
struct FrontJudgement {
  int points = 0;
  double hypervolume = 0.0;
  double widest_gap = std::numeric_limits<double>::quiet_NaN();  // NaN below two points
  int dominated_by_other = 0;              // of its points, those the other front dominates
  bool validated = false;
  int validation_feasible = 0;             // points that keep every constraint there
  int validation_points = 0;               // of those, mutually non-dominated there
  double validation_hypervolume = 0.0;
  double validation_widest_gap = std::numeric_limits<double>::quiet_NaN();
  int validation_dominated_by_other = 0;   // of its validation front, those the other's dominates
};

struct FrontComparison {
  bool ran = false;
  FrontJudgement ours, peer;
};

// Throws std::invalid_argument when a side's validation vectors do not match its points.
FrontComparison compare_fronts(const FrontSide& ours, const FrontSide& peer,
                               const std::vector<double>& reference_point);

}  // namespace hydroride::optimize
