// A lane's metrics in the reference loop (docs/model.md 7, 12): the sums of each sample over
// the window, and the metrics of the result from any lane's sums (finish_metrics()).
#include "lane_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "metric_sums.hpp"

namespace hydroride::detail {

void DeferredPushes::flush() {
  for (int n = 0; n < size_; ++n) counters_[n]->push(points_[n]);
  size_ = 0;
}

double accumulate(Lane& lane, const std::array<double, 3>& body_acc, const CornerForces& f,
                  const WkFilter& wk, double dt, bool in_window) {
  const LaneConfig& c = lane.config;
  Accumulator& a = lane.acc;
  const double heave = body_acc[0], pitch = body_acc[1], roll = body_acc[2];
  const double weighted = wk.step(heave, a.wk_state);
  accumulate_points(lane, body_acc, wk, in_window);
  bool any_lift = false;
  for (int i = 0; i < kCorners; ++i) {
    const double s = f.stroke[i];
    const bool stopped = in_stop(s, c.strut[i].stroke_max_m());
    if (in_window) {
      if (stopped && !a.in_stop[i]) ++a.hits;
      add_corner_sample<false>(s, c.strut[i].static_stroke_m(), f.tyre[i], c.tyre_static_N[i],
                               c.inv_tyre_static[i], c.inv_stroke_max[i], f.damper[i], f.velocity[i], dt,
                               a.sum_travel2[i], a.sum_tyre_ratio2[i], a.max_use, a.min_use, a.energy_J);
      any_lift = any_lift || f.tyre[i] <= 0.0;
    }
    a.in_stop[i] = stopped;
  }
  if (!in_window) return weighted;
  ++a.samples;
  if (any_lift) ++a.lift_samples;
  add_body_sample<false>(heave, pitch, roll, weighted, dt,
                         {a.sum_heave2, a.sum_pitch2, a.sum_roll2, a.peak_heave, a.peak_pitch,
                          a.peak_roll, a.sum_wk2, a.sum_wk4_dt});
  return weighted;
}

void accumulate_points(Lane& lane, const std::array<double, 3>& body_acc, const WkFilter& wk,
                       bool in_window, DeferredPushes* deferred) {
  const LaneConfig& c = lane.config;
  Accumulator& a = lane.acc;
  const double heave = body_acc[0], pitch = body_acc[1], roll = body_acc[2];
  for (std::size_t p = 0; p < c.points.size(); ++p) {
    const PointGeometry& g = c.points[p];
    const double vertical = body_at_corner<false>(g.x_m, g.y_m, heave, pitch, roll);
    const double point_weighted = wk.step(vertical, a.points[p].wk_state);
    if (in_window) {
      add_square<false>(a.points[p].sum_wk2, point_weighted);
      add_square<false>(a.points[p].sum_vertical2, vertical);
      const double lateral = -g.h_m * roll, longitudinal = g.h_m * pitch;
      add_square<false>(a.points[p].sum_lateral2, lateral);
      add_square<false>(a.points[p].sum_longitudinal2, longitudinal);
      if (!c.fatigue.enabled) continue;
      rainflow::Counter& counter = a.points[p].vertical_counter;
      if (deferred) {
        double point = 0.0;
        const bool turned = counter.advance(vertical, point);
        deferred->add(point, &counter, turned);
      } else {
        counter.add(vertical);
      }
    }
  }
}

void accumulate_frame(Lane& lane, const CornerForces& f, const double (&road_height_m)[kCorners],
                      double x_m) {
  const LaneConfig& c = lane.config;
  Accumulator::Frame& a = lane.acc.frame;
  double dev[kCorners], strut[kCorners], y[kCorners], q[kCorners];
  for (int i = 0; i < kCorners; ++i) {
    strut[i] = f.strut[i];
    dev[i] = f.strut[i] - c.strut_static_N[i];
    y[i] = c.y[i];
    q[i] = road_height_m[i];
  }
  const double twist = twist_load_N(dev), moment = twist_moment_Nm(y, dev), road_twist = road_twist_m(q);
  // Fused, in both paths (the kernel's frame_pass() too).
  add_square<true>(a.sum_twist2, twist);
  add_peak(a.peak_twist, twist);
  add_square<true>(a.sum_moment2, moment);
  add_peak(a.peak_moment, moment);
  add_square<true>(a.sum_road2, road_twist);
  add_peak(a.peak_road, road_twist);
  if (!a.started) a.window_start_x_m = x_m;
  a.started = true;
  double channel[kFatigueChannels];
  frame_channels(strut, twist, channel);
  for (int k = 0; k < kFatigueChannels; ++k) a.counters[k].add(channel[k]);
}

namespace {

// N_ref of the DELs: the truck's rate over the counted window.
double del_reference_cycles(const FatigueParams& fatigue, double window_s) {
  return fatigue.del_reference_cycles_per_hour * window_s / 3600.0;
}

// The frame keys' values (kFrameMetricKeys' order) from a lane's accumulators.
std::array<double, kFrameMetricKeys.size()> frame_values(const LaneConfig& c, const Accumulator& acc,
                                                         double dt) {
  const Accumulator::Frame& a = acc.frame;
  const double n = static_cast<double>(std::max(1L, acc.samples));
  const double window_s = acc.samples * dt, window_m = a.window_end_x_m - a.window_start_x_m;
  std::array<double, kFrameMetricKeys.size()> v{};
  std::size_t k = 0;
  for (const double value : {std::sqrt(a.sum_twist2 / n), a.peak_twist, std::sqrt(a.sum_moment2 / n),
                             a.peak_moment, std::sqrt(a.sum_road2 / n), a.peak_road})
    v[k++] = value;
  const double reference_cycles = del_reference_cycles(c.fatigue, window_s);
  for (int channel = 0; channel < kFatigueChannels; ++channel) {
    const SnCurve& sn = c.fatigue.channels[channel];
    const double sum = a.counters[channel].damage_sum(0);
    const double damage = rainflow::miner_damage(sum, sn.wohler_exponent, sn.reference_range_N, sn.reference_cycles);
    v[k++] = rainflow::damage_equivalent_load(sum, sn.wohler_exponent, reference_cycles);
    v[k++] = damage * (3600.0 / window_s);
    v[k++] = window_m > 0.0 ? damage * (1.0e6 / window_m) : 0.0;
  }
  return v;
}

}  // namespace

void finish_metrics(Lane& lane, double dt) {
  const Accumulator& a = lane.acc;
  const double n = static_cast<double>(std::max(1L, a.samples));
  auto rms = [n](double sum) { return std::sqrt(sum / n); };
  double worst_travel = 0, worst_tyre = 0;
  for (int i = 0; i < kCorners; ++i) {
    worst_travel = std::max(worst_travel, rms(a.sum_travel2[i]));
    worst_tyre = std::max(worst_tyre, rms(a.sum_tyre_ratio2[i]));
  }
  const std::array<double, kMetricKeys.size()> values = {
      rms(a.sum_heave2), rms(a.sum_pitch2), rms(a.sum_roll2),
      a.peak_heave, a.peak_pitch, a.peak_roll,
      rms(a.sum_wk2), std::pow(a.sum_wk4_dt, 0.25),
      worst_travel, a.max_use, a.min_use, static_cast<double>(a.hits),
      worst_tyre, a.lift_samples / n, a.energy_J};
  auto& metrics = lane.result.metrics;
  metrics.clear();
  for (std::size_t k = 0; k < kMetricKeys.size(); ++k) metrics.emplace_back(kMetricKeys[k], values[k]);
  for (double value : values) {
    if (!std::isfinite(value)) {  // never pass a NaN on as a result
      lane.result.status = RunStatus::diverged;
      lane.result.reason = "a metric is not finite (the weighting filter or a state overflowed)";
      metrics.clear();
      return;
    }
  }
  for (std::size_t p = 0; p < a.points.size(); ++p) {
    const auto& point = a.points[p];
    const std::string& name = lane.config.point_names[p];
    const std::array<double, 4> point_values = {rms(point.sum_wk2), rms(point.sum_vertical2),
                                                rms(point.sum_lateral2),
                                                rms(point.sum_longitudinal2)};
    for (std::size_t k = 0; k < kPointMetricSuffixes.size(); ++k) {
      const std::string key = name + "_" + kPointMetricSuffixes[k];
      if (!std::isfinite(point_values[k])) {  // a point far off the body: its lever arm overflows
        lane.result.status = RunStatus::diverged;
        lane.result.reason = "a metric is not finite (" + key + ")";
        metrics.clear();
        return;
      }
      metrics.emplace_back(key, point_values[k]);
    }
  }
  if (!lane.config.fatigue.enabled) return;
  const auto frame = frame_values(lane.config, a, dt);
  for (std::size_t k = 0; k < kFrameMetricKeys.size(); ++k) {
    if (!std::isfinite(frame[k])) {
      lane.result.status = RunStatus::diverged;
      lane.result.reason = std::string("a metric is not finite (") + kFrameMetricKeys[k] + ")";
      metrics.clear();
      return;
    }
    metrics.emplace_back(kFrameMetricKeys[k], frame[k]);
  }
  // The body points' vertical-acceleration DEL, after the frame keys.
  const double m = lane.config.fatigue.body_point_wohler_exponent;
  const double reference_cycles = del_reference_cycles(lane.config.fatigue, a.samples * dt);
  for (std::size_t p = 0; p < a.points.size(); ++p) {
    const std::string key = lane.config.point_names[p] + "_" + kBodyPointDelSuffix;
    const double del = rainflow::damage_equivalent_load(a.points[p].vertical_counter.damage_sum(0), m, reference_cycles);
    if (!std::isfinite(del)) {
      lane.result.status = RunStatus::diverged;
      lane.result.reason = "a metric is not finite (" + key + ")";
      metrics.clear();
      return;
    }
    metrics.emplace_back(key, del);
  }
}

}  // namespace hydroride::detail
