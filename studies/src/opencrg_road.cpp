// A drive's wheel tracks on an OpenCRG surface (see opencrg_road.hpp).
#include "hydroride/studies/opencrg_road.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "hydroride/input_error.hpp"

namespace hydroride::studies {

namespace {

std::string text_of(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// Grid height of cell (i, j), a NaN replaced by the nearest valid height of the cross
// section towards lower v, else towards higher v.
double filled(const CrgSurface& s, std::size_t i, std::size_t j) {
  const double z = s.grid(i, j);
  if (!std::isnan(z)) return z;
  for (std::size_t k = j; k-- > 0;)
    if (!std::isnan(s.grid(i, k))) return s.grid(i, k);
  for (std::size_t k = j + 1; k < s.v_m.size(); ++k)
    if (!std::isnan(s.grid(i, k))) return s.grid(i, k);
  throw InputError(s.source + ": the cross section at u = " + text_of(s.u_m(i)) + " m has no valid height");
}

// Heading change from a to b, in (-pi, pi].
double turn(double a, double b) {
  double d = std::remainder(b - a, 2.0 * std::numbers::pi);
  return d == -std::numbers::pi ? std::numbers::pi : d;
}

// Piecewise-linear z over increasing x, held at the ends.
struct Polyline {
  const std::vector<double>& x;
  const std::vector<double>& z;
  double at(double where) const {
    if (!(where > x.front())) return z.front();
    if (where >= x.back()) return z.back();
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), where) - x.begin()) - 1;
    const double f = (where - x[i]) / (x[i + 1] - x[i]);
    return z[i] + f * (z[i + 1] - z[i]);
  }
};

}  // namespace

std::vector<double> crg_heights_along(const CrgSurface& s, double v_m) {
  const auto& v = s.v_m;
  if (!(v_m >= v.front() && v_m <= v.back()))
    throw InputError(s.source + ": a wheel track at v = " + text_of(v_m) + " m is off the surface (v = " +
                     text_of(v.front()) + " .. " + text_of(v.back()) + " m)");
  const std::size_t j = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(v.begin(), v.end(), v_m) - v.begin()) - 1, v.size() - 2);
  const double b = (v_m - v[j]) / (v[j + 1] - v[j]);
  std::vector<double> z(s.n_u);
  for (std::size_t i = 0; i < s.n_u; ++i) {
    // On a long section itself its height as stored (a -0 stays -0: a written road reads back bit for bit).
    const double z0 = filled(s, i, j), z1 = filled(s, i, j + 1);
    z[i] = b == 0.0 ? z0 : b == 1.0 ? z1 : (1.0 - b) * z0 + b * z1;
    const double reference = s.reference_z_m[i] + s.banking[i] * v_m;
    if (reference != 0.0) z[i] += reference;
  }
  return z;
}

std::vector<double> crg_distance_along(const CrgSurface& s, double v_m) {
  // Segment i (i >= 1) ends at node i; its heading, unwrapped, relative to segment 1's.
  // A node's heading is the mean of its two segments', the end nodes' extrapolated by
  // half a turn, so that on a circular arc it grows by exactly one turn per step.
  const std::size_t n = s.n_u;
  std::vector<double> segment(n + 1, 0.0);
  for (std::size_t i = 2; i < n; ++i) segment[i] = segment[i - 1] + turn(s.heading_rad[i - 1], s.heading_rad[i]);
  segment[0] = n > 2 ? -segment[2] : 0.0;                                // before the first segment
  segment[n] = n > 2 ? 2.0 * segment[n - 1] - segment[n - 2] : segment[n - 1];  // after the last
  const double first = 0.5 * (segment[0] + segment[1]);
  std::vector<double> distance(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double heading = 0.5 * (segment[i] + segment[i + 1]) - first;
    distance[i] = static_cast<double>(i) * s.du_m - v_m * heading;
    if (i > 0 && !(distance[i] > distance[i - 1]))
      throw InputError(s.source + ": the line at v = " + text_of(v_m) +
                       " m turns tighter than its offset between u = " +
                       text_of(s.u_m(i - 1)) + " and " + text_of(s.u_m(i)) + " m (its length would not grow)");
  }
  return distance;
}

CrgRoad crg_drive_road(const CrgSurface& s, const CrgDrive& drive, double x_start_m, double length_m, double dx_m) {
  const double half = 0.5 * drive.track_m;
  const std::vector<double> left = crg_heights_along(s, drive.lateral_offset_m + half);
  const std::vector<double> right = crg_heights_along(s, drive.lateral_offset_m - half);
  (void)crg_distance_along(s, drive.lateral_offset_m + half);  // the wheels too must not cross
  (void)crg_distance_along(s, drive.lateral_offset_m - half);  // the centre of a turn
  std::vector<double> x = crg_distance_along(s, drive.lateral_offset_m);
  if (!(drive.start_u_m >= s.u_start_m && drive.start_u_m <= s.u_end_m()))
    throw InputError(s.source + ": start u = " + text_of(drive.start_u_m) + " m is off the surface (u = " +
                     text_of(s.u_start_m) + " .. " + text_of(s.u_end_m()) + " m)");
  std::vector<double> u(s.n_u);
  for (std::size_t i = 0; i < s.n_u; ++i) u[i] = s.u_m(i);
  const double start = Polyline{u, x}.at(drive.start_u_m);
  for (double& xi : x) xi -= start;
  const Polyline on_left{x, left}, on_right{x, right};
  const double datum = 0.5 * (on_left.at(0.0) + on_right.at(0.0));
  CrgRoad road;
  road.profile = zero_road_grid(x_start_m, length_m, dx_m);
  for (std::size_t k = 0; k < road.profile.z_left_m.size(); ++k) {
    const double at = x_start_m + static_cast<double>(k) * dx_m;
    road.profile.z_left_m[k] = on_left.at(at) - datum;
    road.profile.z_right_m[k] = on_right.at(at) - datum;
  }
  road.surface_end_x_m = x.back();
  return road;
}

}  // namespace hydroride::studies
