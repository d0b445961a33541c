// Rainflow counting (ASTM E1049-85 5.4.4) against the standard's worked example and
// histories whose cycles are known exactly, and the damage-equivalent load built on it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "hydroride/rainflow.hpp"

using namespace hydroride;
using namespace hydroride::rainflow;

namespace {

// Counts summed per range (ranges of these histories are integers or exact).
std::map<double, double> counts_by_range(const std::vector<Cycle>& cycles) {
  std::map<double, double> out;
  for (const Cycle& c : cycles) out[c.range] += c.count;
  return out;
}

// The ranges of the cycles counted `count` times (1: full cycles, 0.5: half), in order.
std::vector<double> sorted_ranges(const std::vector<Cycle>& cycles, double count) {
  std::vector<double> out;
  for (const Cycle& c : cycles) {
    if (c.count == count) out.push_back(c.range);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<double> sorted_full_ranges(const std::vector<Cycle>& cycles) { return sorted_ranges(cycles, 1.0); }
std::vector<double> sorted_half_ranges(const std::vector<Cycle>& cycles) { return sorted_ranges(cycles, 0.5); }

}  // namespace

TEST_CASE("the worked example of ASTM E1049-85 (fig. 6) counts as the standard's table") {
  const std::vector<double> history = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
  CHECK(turning_points(history) == history);  // every point of it is a peak or a valley
  const std::vector<Cycle> cycles = count_cycles(history);
  // The standard's table: range 9: 0.5, 8: 1.0, 6: 0.5, 4: 1.5, 3: 0.5 (and 0 for 10, 7, 5, 2, 1).
  const std::map<double, double> table = {{3, 0.5}, {4, 1.5}, {6, 0.5}, {8, 1.0}, {9, 0.5}};
  CHECK(counts_by_range(cycles) == table);
  // Its one whole cycle is -1 to 3 (range 4, mean 1); -3 to 5 went as a half cycle because
  // it held the starting point.
  REQUIRE(sorted_full_ranges(cycles) == std::vector<double>{4});
  for (const Cycle& c : cycles) {
    if (c.count == 1.0) CHECK(c.mean == 1.0);
  }
  CHECK(sorted_half_ranges(cycles) == std::vector<double>{3, 4, 6, 8, 8, 9});
}

TEST_CASE("samples between the turning points and plateaus do not change the count") {
  // The ASTM history with straight-line samples between its points and a held peak.
  const std::vector<double> points = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
  std::vector<double> sampled;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    for (int j = 0; j < 8; ++j) sampled.push_back(points[k] + (points[k + 1] - points[k]) * j / 8.0);
    if (k == 3) sampled.insert(sampled.end(), 3, points[k + 1]);  // a plateau at the peak 5
  }
  sampled.push_back(points.back());
  CHECK(turning_points(sampled) == points);
  CHECK(counts_by_range(count_cycles(sampled)) == counts_by_range(count_cycles(points)));
}

TEST_CASE("a cosine of N whole periods from peak to peak counts N cycles of its range") {
  const double amplitude = 3.5;
  for (const int periods : {1, 2, 7, 40}) {
    INFO(periods << " periods");
    const int per_period = 64;  // even: the valleys land on samples, cos(pi) = -1 exactly
    std::vector<double> signal;
    for (int k = 0; k <= periods * per_period; ++k)
      signal.push_back(amplitude * std::cos(2.0 * M_PI * k / per_period));
    const std::vector<Cycle> cycles = count_cycles(signal);
    double total = 0.0;
    for (const Cycle& c : cycles) {
      CHECK(c.range == Approx(2.0 * amplitude).epsilon(1e-12));
      CHECK(std::abs(c.mean) < 1e-12);
      total += c.count;
    }
    CHECK(total == periods);
    // Its DEL at N_ref = N is its range, for either exponent.
    for (const double m : {3.0, 5.0})
      CHECK(damage_equivalent_load(damage_sum(cycles, m), m, periods) ==
            Approx(2.0 * amplitude).epsilon(1e-12));
  }
}

TEST_CASE("the DEL of a constant-amplitude history at N_ref equal to its cycle count is its range") {
  // 25 whole cycles of range 10 about a mean of 100, reached in straight lines.
  std::vector<double> signal;
  for (int k = 0; k < 25; ++k) {
    for (int j = 0; j < 10; ++j) signal.push_back(95.0 + j);   // rising from 95 to 105
    for (int j = 0; j < 10; ++j) signal.push_back(105.0 - j);  // falling back
  }
  signal.push_back(95.0);
  const std::vector<Cycle> cycles = count_cycles(signal);
  double total = 0.0;
  for (const Cycle& c : cycles) total += c.count;
  REQUIRE(total == 25.0);
  for (const double m : {3.0, 5.0, 4.2}) {
    INFO("m = " << m);
    CHECK(damage_equivalent_load(damage_sum(cycles, m), m, 25.0) == Approx(10.0).epsilon(1e-12));
    // Twice the reference count: the range over 2^(1/m), which a wrong exponent misses.
    CHECK(damage_equivalent_load(damage_sum(cycles, m), m, 50.0) ==
          Approx(10.0 / std::pow(2.0, 1.0 / m)).epsilon(1e-12));
  }
  // Miner: 25 cycles of range 10 on a curve through (20, 1000) at m = 3: 25 / 8 / 1000.
  CHECK(miner_damage(damage_sum(cycles, 3.0), 3.0, 20.0, 1000.0) == Approx(25.0 / 8.0 / 1000.0).epsilon(1e-12));
}

TEST_CASE("a periodic history started at its largest peak counts the same cycles as its time reverse") {
  std::mt19937_64 random(17);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> period(400);
  for (double& x : period) x = normal(random);
  const auto peak = std::max_element(period.begin(), period.end());
  std::rotate(period.begin(), peak, period.end());  // one period from the largest peak...
  period.push_back(period.front());                 // ...back to it
  std::vector<double> reversed(period.rbegin(), period.rend());
  const std::vector<Cycle> forward = count_cycles(period), backward = count_cycles(reversed);
  const std::vector<double> closed = sorted_full_ranges(forward);
  CHECK(closed.size() > 50);  // a real test: many cycles close
  CHECK(closed == sorted_full_ranges(backward));
  CHECK(sorted_half_ranges(forward) == sorted_half_ranges(backward));
  CHECK(damage_sum(forward, 3.0) == Approx(damage_sum(backward, 3.0)).epsilon(1e-12));
}

TEST_CASE("the incremental counter gives the offline count at any point, its residue stays short") {
  std::mt19937_64 random(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  Counter counter({3.0, 5.0}, true);
  std::vector<double> signal;
  double y = 0.0;  // a smooth random signal (first-order filtered noise)
  std::size_t largest_residue = 0;
  for (int k = 0; k < 200000; ++k) {
    y = 0.98 * y + normal(random);
    signal.push_back(y);
    counter.add(y);
    largest_residue = std::max(largest_residue, counter.residue_size());
    if (k == 999 || k == 199999) {
      const std::vector<Cycle> offline = count_cycles(signal);
      CHECK(counter.damage_sum(0) == damage_sum(offline, 3.0));  // the same sums in the same order
      CHECK(counter.damage_sum(1) == damage_sum(offline, 5.0));
      REQUIRE(counter.cycles().size() == offline.size());
    }
  }
  CHECK(largest_residue < 64);  // flat in run length: no stored history
}

TEST_CASE("advance() with its turning points pushed later counts as add() does") {
  // The batched kernel's way: it finds the turns sample by sample and pushes them in
  // batches, the pushes of two signals interleaved.
  std::mt19937_64 random(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  Counter direct_a({3.0}), direct_b({5.0, 3.0}, true), later_a({3.0}), later_b({5.0, 3.0}, true);
  std::vector<std::pair<Counter*, double>> waiting;
  std::vector<double> signal_a;
  double a = 0.0, b = 0.0;
  long turns = 0;
  for (int k = 0; k < 50000; ++k) {
    a = 0.95 * a + normal(random);
    b = 0.99 * b + normal(random);
    signal_a.push_back(a);
    direct_a.add(a);
    direct_b.add(b);
    double point = 0.0;
    if (later_a.advance(a, point)) waiting.emplace_back(&later_a, point);
    if (later_b.advance(b, point)) waiting.emplace_back(&later_b, point);
    if (waiting.size() >= 300 || k == 49999) {
      turns += static_cast<long>(waiting.size());
      for (const auto& [counter, turning_point] : waiting) counter->push(turning_point);
      waiting.clear();
    }
  }
  CHECK(turns > 10000);  // a real test: many batches of many turns
  CHECK(later_a.damage_sum(0) == direct_a.damage_sum(0));  // the same sums in the same order
  // The one-exponent counter (its own code for the closing) against the offline count.
  CHECK(direct_a.damage_sum(0) == damage_sum(count_cycles(signal_a), 3.0));
  CHECK(later_b.damage_sum(0) == direct_b.damage_sum(0));
  CHECK(later_b.damage_sum(1) == direct_b.damage_sum(1));
  const std::vector<Cycle> cycles = later_b.cycles(), expected = direct_b.cycles();
  REQUIRE(cycles.size() == expected.size());
  for (std::size_t k = 0; k < cycles.size(); ++k) {
    CHECK(cycles[k].range == expected[k].range);
    CHECK(cycles[k].count == expected[k].count);
  }
}

TEST_CASE("a range-mean matrix keeps every count") {
  const std::vector<Cycle> cycles = count_cycles({-2, 1, -3, 5, -1, 3, -4, 4, -2});
  const Matrix m = bin_cycles(cycles, 18, 4);  // ranges in bins of 0.5, means of 0.5 over [-1, 1]
  double total = 0.0;
  for (const auto& row : m.counts) {
    for (const double n : row) total += n;
  }
  CHECK(total == 4.0);
  CHECK(m.range_max == 9.0);
  CHECK(m.mean_min == -1.0);
  CHECK(m.mean_max == 1.0);
  CHECK(m.counts[17][3] == 0.5);  // 5 to -4: range 9 (the top edge, last bin), mean 0.5
  CHECK(m.counts[16][3] == 0.5);  // -3 to 5: range 8, mean 1
  CHECK(m.counts[16][2] == 0.5);  // -4 to 4: range 8, mean 0
  CHECK(m.counts[8][3] == 1.0);   // the whole cycle -1 to 3: range 4, mean 1
  CHECK(m.counts[8][0] == 0.5);   // the half cycle 1 to -3: range 4, mean -1
}
