// Exact hypervolume by dimension sweep: a 2-D staircase sweep, 3-D slices along the
// last objective, and the slicing recursion for more objectives.
#include "hydroride/optimize/pareto/hypervolume.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace hydroride::optimize {

namespace {

using Points = std::vector<std::vector<double>>;

void check_input(const Points& points, const std::vector<double>& reference) {
  if (reference.empty()) throw std::invalid_argument("hypervolume: the reference point has no objectives");
  for (std::size_t i = 0; i < reference.size(); ++i) {
    if (!std::isfinite(reference[i])) {
      throw std::invalid_argument("hypervolume: reference[" + std::to_string(i) + "] = " +
                                  std::to_string(reference[i]) + ": must be finite");
    }
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (points[k].size() != reference.size()) {
      throw std::invalid_argument("hypervolume: point " + std::to_string(k) + " has " +
                                  std::to_string(points[k].size()) + " objectives, the reference point " +
                                  std::to_string(reference.size()));
    }
    for (const double v : points[k]) {
      if (!std::isfinite(v)) {
        throw std::invalid_argument("hypervolume: point " + std::to_string(k) + " has a non-finite objective");
      }
    }
  }
}

// Area dominated by points already sorted by (x, y) ascending, each strictly inside
// the reference box. Each point adds the strip between its y and the lowest y seen so
// far, which runs from its x to the reference (later points have larger x).
template <typename Visit>
double staircase_area(double ref_x, double ref_y, Visit&& for_each_in_x_order) {
  double area = 0.0, lowest_y = ref_y;
  for_each_in_x_order([&](double x, double y) {
    if (y < lowest_y) {
      area += (ref_x - x) * (lowest_y - y);
      lowest_y = y;
    }
  });
  return area;
}

std::vector<std::size_t> order_by(const Points& p, std::size_t first_key, std::size_t second_key) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (p[a][first_key] != p[b][first_key]) return p[a][first_key] < p[b][first_key];
    return p[a][second_key] < p[b][second_key];
  });
  return order;
}

double hv2(const Points& p, const std::vector<double>& r) {
  const auto order = order_by(p, 0, 1);
  return staircase_area(r[0], r[1], [&](auto&& visit) {
    for (const std::size_t i : order) visit(p[i][0], p[i][1]);
  });
}

// Slices between consecutive third objectives: the slice above z_k is dominated exactly
// by the 2-D staircase of the points with z <= z_k. The points are kept in (x, y) order
// once; a slice activates one point and sweeps the active ones.
double hv3(const Points& p, const std::vector<double>& r) {
  const std::size_t n = p.size();
  const auto by_x = order_by(p, 0, 1);
  std::vector<std::size_t> x_rank(n);
  for (std::size_t k = 0; k < n; ++k) x_rank[by_x[k]] = k;
  const auto by_z = order_by(p, 2, 0);

  std::vector<char> active(n, 0);
  double volume = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = by_z[k];
    active[x_rank[i]] = 1;
    const double z_top = k + 1 < n ? p[by_z[k + 1]][2] : r[2];
    if (z_top <= p[i][2]) continue;  // equal z: the next point belongs to the same slice
    const double area = staircase_area(r[0], r[1], [&](auto&& visit) {
      for (std::size_t a = 0; a < n; ++a) {
        if (active[a]) visit(p[by_x[a]][0], p[by_x[a]][1]);
      }
    });
    volume += area * (z_top - p[i][2]);
  }
  return volume;
}

double hv_inside(const Points& p, const std::vector<double>& r);

// m >= 4: slices along the last objective, each the (m-1)-D hypervolume of the points
// below it.
double hv_slicing(const Points& p, const std::vector<double>& r) {
  const std::size_t m = r.size(), last = m - 1;
  const auto by_last = order_by(p, last, 0);
  const std::vector<double> r_lower(r.begin(), r.end() - 1);
  Points below;
  double volume = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto& q = p[by_last[k]];
    below.emplace_back(q.begin(), q.end() - 1);
    const double top = k + 1 < p.size() ? p[by_last[k + 1]][last] : r[last];
    if (top > q[last]) volume += hv_inside(below, r_lower) * (top - q[last]);
  }
  return volume;
}

// Every point strictly inside the reference box.
double hv_inside(const Points& p, const std::vector<double>& r) {
  if (p.empty()) return 0.0;
  switch (r.size()) {
    case 1: {
      double lowest = r[0];
      for (const auto& q : p) lowest = std::min(lowest, q[0]);
      return r[0] - lowest;
    }
    case 2: return hv2(p, r);
    case 3: return hv3(p, r);
    default: return hv_slicing(p, r);
  }
}

bool strictly_dominates_reference(const std::vector<double>& q, const std::vector<double>& r) {
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!(q[i] < r[i])) return false;
  }
  return true;
}

}  // namespace

double hypervolume(const Points& points, const std::vector<double>& reference) {
  check_input(points, reference);
  Points inside;
  for (const auto& q : points) {
    if (strictly_dominates_reference(q, reference)) inside.push_back(q);
  }
  return hv_inside(inside, reference);
}

std::vector<double> hypervolume_contributions(const Points& points, const std::vector<double>& reference) {
  check_input(points, reference);
  const double total = hypervolume(points, reference);
  std::vector<double> contributions(points.size(), 0.0);
  Points others;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!strictly_dominates_reference(points[i], reference)) continue;
    others = points;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(i));
    // Rounding may leave a dominated point a tiny negative share; it has none.
    contributions[i] = std::max(0.0, total - hypervolume(others, reference));
  }
  return contributions;
}

}  // namespace hydroride::optimize
