// Synthetic bench data from a strut model, and the bench CSV writer (bench_data.hpp).
// The forces come from StrutModel::damper_force_N, the one definition of the damper.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <random>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/fit/bench_data.hpp"
#include "hydroride/studies/atomic_file.hpp"

namespace hydroride::optimize {

BenchData synthesize_bench_data(const StrutModel& strut, const BenchSweep& sweep) {
  assert(sweep.points_per_opening >= 2 && sweep.velocity_max_mps > 0.0);
  assert(sweep.noise_N >= 0.0 && sweep.outlier_fraction >= 0.0 && sweep.outlier_fraction <= 1.0);
  BenchData data;
  data.source = "synthetic bench data";
  data.opening_measured = true;
  const int n = sweep.points_per_opening;
  for (const double x : sweep.openings) {
    for (int i = 0; i < n; ++i) {
      const double v = sweep.velocity_max_mps * (2.0 * i / (n - 1) - 1.0);
      data.velocity_mps.push_back(v);
      data.opening.push_back(x);
      data.force_N.push_back(strut.damper_force_N(v, x));
      data.line_numbers.push_back(0);
    }
  }

  double largest_N = 0.0;
  for (const double f : data.force_N) largest_N = std::max(largest_N, std::abs(f));
  std::mt19937_64 random(sweep.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (double& f : data.force_N) f += sweep.noise_N * noise(random);

  // Outliers: distinct samples, chosen by a partial Fisher-Yates shuffle.
  const auto samples = data.size();
  const auto outliers = static_cast<std::size_t>(std::lround(sweep.outlier_fraction * samples));
  std::vector<std::size_t> order(samples);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::uniform_real_distribution<double> size(0.1, 0.3);
  for (std::size_t k = 0; k < outliers; ++k) {
    std::uniform_int_distribution<std::size_t> pick(k, samples - 1);
    std::swap(order[k], order[pick(random)]);
    const double sign = random() % 2 == 0 ? 1.0 : -1.0;
    data.force_N[order[k]] += sign * size(random) * largest_N;
  }
  return data;
}

void write_bench_csv(const std::filesystem::path& path, const BenchData& data,
                     const std::vector<std::string>& comment, SignConvention convention) {
  studies::AtomicFile file(path);
  std::ostream& out = file.stream();
  for (const auto& line : comment) out << "# " << line << "\n";
  const double sign = convention == SignConvention::rebound_positive ? -1.0 : 1.0;
  if (sign < 0.0) out << "# convention = rebound-positive\n";
  out << "velocity_m_per_s,valve_opening,force_N\n";
  char row[128];
  for (std::size_t i = 0; i < data.size(); ++i) {
    std::snprintf(row, sizeof row, "%.12g,%.12g,%.12g\n", sign * data.velocity_mps[i], data.opening[i],
                  sign * data.force_N[i]);
    out << row;
  }
  file.commit();
}

}  // namespace hydroride::optimize
