// Deb's Delta spread and nearest-neighbour spacing of a front.
#include "hydroride/optimize/pareto/front_spread.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hydroride::optimize {

namespace {

using Points = std::vector<std::vector<double>>;

void check_front(const Points& front, std::size_t m, const char* what) {
  if (front.size() < 2) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(front.size()) +
                                " points: needs at least 2");
  }
  for (const auto& p : front) {
    if (p.size() != m) {
      throw std::invalid_argument(std::string(what) + ": a point has " + std::to_string(p.size()) +
                                  " objectives, expected " + std::to_string(m));
    }
    for (const double v : p) {
      if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + ": a non-finite objective");
    }
  }
}

void check_vector(const std::vector<double>& v, std::size_t m, const char* what, const char* name) {
  if (v.size() != m) {
    throw std::invalid_argument(std::string(what) + ": " + name + " has " + std::to_string(v.size()) +
                                " values, expected " + std::to_string(m));
  }
  for (const double x : v) {
    if (!std::isfinite(x)) throw std::invalid_argument(std::string(what) + ": " + name + " is not finite");
  }
}

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

double delta(Points front, double d_first, double d_last) {
  std::sort(front.begin(), front.end());  // lexicographic: first objective, then second
  std::vector<double> gaps;
  for (std::size_t i = 1; i < front.size(); ++i) gaps.push_back(distance(front[i - 1], front[i]));
  double mean = 0.0;
  for (const double d : gaps) mean += d;
  mean /= static_cast<double>(gaps.size());
  double deviation = 0.0;
  for (const double d : gaps) deviation += std::abs(d - mean);
  const double denominator = d_first + d_last + static_cast<double>(gaps.size()) * mean;
  if (denominator == 0.0) throw std::invalid_argument("delta_spread: every point coincides");
  return (d_first + d_last + deviation) / denominator;
}

NearestNeighbourSpacing spacing(const Points& front, const std::vector<double>& lower,
                                const std::vector<double>& upper) {
  const std::size_t m = lower.size();
  std::vector<double> scale(m);
  for (std::size_t i = 0; i < m; ++i) {
    const double range = upper[i] - lower[i];
    if (range < 0.0) throw std::invalid_argument("nearest_neighbour_spacing: upper < lower in objective " +
                                                 std::to_string(i));
    scale[i] = range > 0.0 ? 1.0 / range : 0.0;
  }
  NearestNeighbourSpacing out;
  for (std::size_t a = 0; a < front.size(); ++a) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < front.size(); ++b) {
      if (a == b) continue;
      double s = 0.0;
      for (std::size_t i = 0; i < m; ++i) {
        const double d = (front[a][i] - front[b][i]) * scale[i];
        s += d * d;
      }
      nearest = std::min(nearest, s);
    }
    nearest = std::sqrt(nearest);
    out.mean += nearest;
    out.max = std::max(out.max, nearest);
  }
  out.mean /= static_cast<double>(front.size());
  return out;
}

}  // namespace

double delta_spread(const Points& front) {
  check_front(front, 2, "delta_spread");
  return delta(front, 0.0, 0.0);
}

double delta_spread(const Points& front, const std::vector<double>& first_extreme,
                    const std::vector<double>& last_extreme) {
  check_front(front, 2, "delta_spread");
  check_vector(first_extreme, 2, "delta_spread", "first_extreme");
  check_vector(last_extreme, 2, "delta_spread", "last_extreme");
  const auto first = *std::min_element(front.begin(), front.end());
  const auto last = *std::max_element(front.begin(), front.end());
  return delta(front, distance(first_extreme, first), distance(last_extreme, last));
}

NearestNeighbourSpacing nearest_neighbour_spacing(const Points& front) {
  if (front.empty()) throw std::invalid_argument("nearest_neighbour_spacing: 0 points: needs at least 2");
  const std::size_t m = front.front().size();
  check_front(front, m, "nearest_neighbour_spacing");
  std::vector<double> lower = front.front(), upper = front.front();
  for (const auto& p : front) {
    for (std::size_t i = 0; i < m; ++i) {
      lower[i] = std::min(lower[i], p[i]);
      upper[i] = std::max(upper[i], p[i]);
    }
  }
  return spacing(front, lower, upper);
}

NearestNeighbourSpacing nearest_neighbour_spacing(const Points& front, const std::vector<double>& lower,
                                                  const std::vector<double>& upper) {
  if (front.empty()) throw std::invalid_argument("nearest_neighbour_spacing: 0 points: needs at least 2");
  const std::size_t m = front.front().size();
  check_front(front, m, "nearest_neighbour_spacing");
  check_vector(lower, m, "nearest_neighbour_spacing", "lower");
  check_vector(upper, m, "nearest_neighbour_spacing", "upper");
  return spacing(front, lower, upper);
}

}  // namespace hydroride::optimize
