// The hypervolume indicator of a point set: the Lebesgue measure of the region the set
// dominates, bounded by a reference point. The figure a Pareto front study reports to
// compare fronts (larger is better).
//
// Contract:
// - Minimisation: the region is the union over the points p of the boxes
//   [p_1, r_1] x ... x [p_m, r_m]. A point that does not strictly dominate the reference
//   point r (p_i < r_i in every objective) contributes nothing and is ignored.
// - Any number m >= 1 of objectives, exact in every case (no sampling):
//   m = 2: sort and sweep, O(n log n); m = 3: slices along the third objective with a
//   sweep of the first two per slice, O(n^2); m >= 4: slicing recursion down to m = 3,
//   O(n^(m-1)), meant for small sets.
// - Order of the points, duplicates and dominated points change nothing.
// - Sizes are checked and every value must be finite; std::invalid_argument otherwise.
#pragma once

#include <vector>

namespace hydroride::optimize {

double hypervolume(const std::vector<std::vector<double>>& points, const std::vector<double>& reference);

// The exclusive contribution of each point: hypervolume(all) - hypervolume(all but it).
// Zero for a dominated point, for a point outside the reference box, and for each of a
// pair of duplicates. Costs one hypervolume per point.
std::vector<double> hypervolume_contributions(const std::vector<std::vector<double>>& points,
                                              const std::vector<double>& reference);

}  // namespace hydroride::optimize
