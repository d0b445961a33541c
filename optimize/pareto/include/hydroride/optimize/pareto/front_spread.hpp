// How evenly a front covers itself: figures that complement the hypervolume when two
// fronts of the same study are compared.
//
// - delta_spread: Deb's Delta (Deb, Pratap, Agarwal, Meyarivan 2002, eq. 1) of a 2-D
//   front, in raw objective units. The points are ordered by the first objective (then
//   the second); d_i are the N-1 Euclidean gaps between neighbours, d_mean their mean,
//   d_f and d_l the distances from the given extreme points of the true front to the
//   first and last point (0 in the overload without extremes):
//       Delta = (d_f + d_l + sum |d_i - d_mean|) / (d_f + d_l + (N-1) d_mean).
//   0 for evenly spaced points that reach the extremes; larger is less even.
// - nearest_neighbour_spacing: for any m, each point's Euclidean distance to its nearest
//   other point after every objective is scaled to [0, 1] by lower and upper (by the
//   front's own range in the overload without them; an objective of zero range is left
//   out); the mean and the largest of these distances. The largest is the widest hole.
// Every function needs at least two points of equal, matching size with finite values,
// and throws std::invalid_argument otherwise.
#pragma once

#include <vector>

namespace hydroride::optimize {

double delta_spread(const std::vector<std::vector<double>>& front);
double delta_spread(const std::vector<std::vector<double>>& front, const std::vector<double>& first_extreme,
                    const std::vector<double>& last_extreme);

struct NearestNeighbourSpacing {
  double mean = 0.0;
  double max = 0.0;
};

NearestNeighbourSpacing nearest_neighbour_spacing(const std::vector<std::vector<double>>& front);
NearestNeighbourSpacing nearest_neighbour_spacing(const std::vector<std::vector<double>>& front,
                                                  const std::vector<double>& lower,
                                                  const std::vector<double>& upper);

}  // namespace hydroride::optimize
