// Rainflow cycle counting (ASTM E1049-85, section 5.4.4: the rainflow method, the residue
// counted as half cycles) and the fatigue sums built on it (docs/model.md 12). Pure: no files,
// no truck; a signal in, cycles or damage sums out.
//
// Turning points are the signal's sample-level extrema (no hysteresis filter); the first
// and the last sample count as turning points, as the standard's example has it. A run of
// equal samples is one point. Counts are exact (each cycle's range as it is, no bins);
// bin_cycles() makes a range-mean matrix only when one is asked for.
//
// Counter works incrementally, one sample at a time, so a simulation can count as it runs.
// It keeps (a) the last sample and the slope's sign, (b) the residue: the turning points
// that have not closed a cycle yet, and (c) one running sum of n S^m per Wöhler exponent.
// Memory is the residue alone: ranges along it decrease (a larger one closes the smaller
// ones), so for a stationary random signal it stays at a few dozen points whatever the run
// length; only a signal whose swings keep shrinking (a free decay) grows it, by one point a
// swing. Cycles are recorded one by one only when asked (the offline count_cycles()).
#pragma once

#include <cstddef>
#include <vector>

namespace hydroride::rainflow {

struct Cycle {
  double range;  // |peak - valley|, in the signal's unit
  double mean;   // (peak + valley) / 2
  double count;  // 1 (a closed cycle) or 0.5 (a half cycle)
};

// S^m; integer exponents up to 8 by repeated products (faster than pow, and the same
// bits on every path that counts).
double range_power(double range, double exponent);

// Turning-point detection, one sample at a time, on the state (last sample, slope: the
// last nonzero step). turns(): the previous sample (`last`) was an extremum, i.e. the
// signal turned at it. advance_turn(): the state moves on to `sample`. passes_turn():
// both. Inline and branch-free, so the batched kernel runs them over a block's lanes in
// vectors.
inline bool turns(double sample, double last, double slope) { return (sample - last) * slope < 0.0; }
inline void advance_turn(double sample, double& last, double& slope) {
  const double step = sample - last;
  slope = step != 0.0 ? step : slope;  // a plateau keeps the slope it had
  last = sample;
}
inline bool passes_turn(double sample, double& last, double& slope) {
  const bool turned = turns(sample, last, slope);
  advance_turn(sample, last, slope);
  return turned;
}

// Cache-line aligned, with what push() touches first: the batched kernel keeps a block's
// counters (5 a lane) in flight together, and a push that reads one line of its counter
// and one of its residue leaves more of the cache to the integration.
class alignas(64) Counter {
 public:
  // `exponents`: the Wöhler exponents whose sums n S^m are kept (each > 0). With
  // `record`, every cycle is also kept (for the offline count and the matrix).
  explicit Counter(std::vector<double> exponents = {}, bool record = false);

  // The next sample.
  void add(double sample) {
    if (!started_) {
      start(sample);
      return;
    }
    const double previous = last_;
    if (passes_turn(sample, last_, slope_)) push(previous);
  }

  // add() without its push: true when the sample before `sample` was a turning point, which
  // `turning_point` receives, for the caller to push later (in the order they came).
  bool advance(double sample, double& turning_point) {
    if (!started_) {
      start(sample);
      return false;
    }
    turning_point = last_;
    return passes_turn(sample, last_, slope_);
  }

  // The pieces of add() for a caller that detects the turns itself (the batched kernel):
  // the first sample, each turning point, and the detection's state at the end.
  void start(double first_sample);
  // 5.4.4 steps 2-5: closes what the new point closes. Inline, on a plain array with one
  // running sum: a push that closes nothing (most) is a store and one comparison, one that
  // closes a cycle a few products more (the batched kernel pushes every turn of five
  // channels of each lane; the vector and exponent loops made it cost 3 times as much).
  void push(double turning_point) {
    if (size_ == stack_.size()) grow();
    double* s = stack_.data();
    s[size_++] = turning_point;
    if (!general_ && size_ > 3) close_without_branch(s);
    // Step 2-3: X the newest range, Y the one before it; stop while X < Y.
    while (size_ >= 3) {
      const std::size_t n = size_;
      const double x = distance(s[n - 1], s[n - 2]), y = distance(s[n - 2], s[n - 3]);
      if (x < y) return;
      if (n == 3) {
        // Step 5: Y holds the starting point: half a cycle, and S moves to Y's second point.
        close(s[0], s[1], y, 0.5);
        s[0] = s[1];
        s[1] = s[2];
        size_ = 2;
      } else {
        // Step 4: Y is a whole cycle; its two points go, the newest point stays.
        close(s[n - 3], s[n - 2], y, 1.0);
        s[n - 3] = s[n - 1];
        size_ = n - 2;
      }
    }
  }
  void set_tail(double last_sample, double slope) {
    last_ = last_sample;
    slope_ = slope;
  }

  // sum n S^m over the cycles closed so far, then (as if the signal ended at the last
  // sample) what the end point closes and the residue's half cycles. Counting can go on.
  double damage_sum(std::size_t exponent_index) const;
  // The same cycles one by one (needs `record`): closed ones, then the residue's halves.
  std::vector<Cycle> cycles() const;
  // Turning points not closed yet (the standard's starting point first).
  std::size_t residue_size() const { return size_; }

 private:
  static double distance(double a, double b) {  // |a - b|
    const double d = a - b;
    return d < 0.0 ? -d : d;
  }
  // A cycle from a to b of the given range (|a - b|) and count into the sums: the first
  // exponent's inline when it is a small integer (repeated products, as range_power()).
  void close(double a, double b, double range, double count) {
    if (!general_) {
      double power = range;
      for (int k = 1; k < first_power_; ++k) power *= range;
      fast_sum_ += count * power;
      return;
    }
    close_general(a, b, range, count);
  }
  void close_general(double a, double b, double range, double count);
  // Step 4 once, as selects rather than a branch (for the one exponent, off the starting
  // point): whether a turn closes a cycle is a coin no predictor learns, and the loop in
  // push() then branches only on whether a second one closes. The same operations as
  // close() and step 4.
  void close_without_branch(double* s) {
    const std::size_t n = size_;
    const double x = distance(s[n - 1], s[n - 2]), y = distance(s[n - 2], s[n - 3]);
    const bool closes = !(x < y);
    double power = y;
    for (int k = 1; k < first_power_; ++k) power *= y;
    fast_sum_ = closes ? fast_sum_ + 1.0 * power : fast_sum_;
    s[n - 3] = closes ? s[n - 1] : s[n - 3];
    size_ = closes ? n - 2 : n;
  }
  void grow();  // doubles the stack's room
  Counter ended() const;  // a copy with the last sample pushed as the end point

  // The residue: stack_[0 .. size_) with stack_[0] the standard's starting point S; the
  // vector is the room, kept at its size so a push is a store.
  std::vector<double> stack_;
  std::size_t size_ = 0;
  double fast_sum_ = 0.0;  // the one exponent's sum n S^m when !general_ (else in sums_)
  int first_power_ = 0;    // exponents_[0] when an integer in [1, 8], else 0 (std::pow)
  bool general_ = true;    // not the one integer exponent unrecorded: close_general()
  bool started_ = false;
  double last_ = 0.0, slope_ = 0.0;
  std::vector<double> exponents_;
  std::vector<double> sums_;
  bool record_;
  std::vector<Cycle> closed_;
};

// The offline count of a whole signal: its closed cycles, then its residue's half cycles.
std::vector<Cycle> count_cycles(const std::vector<double>& signal);
// The signal's turning points (first and last sample included, plateaus merged).
std::vector<double> turning_points(const std::vector<double>& signal);

// sum_j n_j S_j^m over the cycles.
double damage_sum(const std::vector<Cycle>& cycles, double exponent);
// Damage-equivalent load: the constant range that, repeated reference_cycles times, does
// the damage of the cycles: (sum_j n_j S_j^m / N_ref)^(1/m).
double damage_equivalent_load(double damage_sum, double exponent, double reference_cycles);
// Miner damage against an S-N curve through (reference_range, reference_cycles) with
// slope m: sum_j n_j (S_j / S_ref)^m / N_S.
double miner_damage(double damage_sum, double exponent, double reference_range, double reference_cycles);

// A range-mean matrix: counts[r][k] sums the counts of the cycles whose range falls in the
// r-th of range_bins equal bins of [0, max range] and whose mean falls in the k-th of
// mean_bins equal bins of [min mean, max mean] (a top edge belongs to the last bin).
struct Matrix {
  double range_max = 0.0, mean_min = 0.0, mean_max = 0.0;
  std::vector<std::vector<double>> counts;  // [range bin][mean bin]
};
Matrix bin_cycles(const std::vector<Cycle>& cycles, int range_bins, int mean_bins);

}  // namespace hydroride::rainflow
