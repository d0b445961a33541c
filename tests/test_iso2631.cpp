// ISO 2631-1 Wk weighting against the standard's table, analogue and discretised.
#include <catch2/catch.hpp>

#include <cmath>

#include "hydroride/constants.hpp"
#include "hydroride/iso2631.hpp"

using namespace hydroride;

namespace {
// ISO 2631-1 table values of |Wk| at nominal frequencies.
struct TableEntry { double f_Hz, magnitude; };
constexpr TableEntry kTable[] = {{1.0, 0.482}, {4.0, 0.967}, {8.0, 1.036}, {16.0, 0.769}};

// Steady-state gain of the discrete filter for a sine at f, from the output's RMS.
double discrete_gain(double f_Hz, double dt_s) {
  const WkFilter filter(dt_s);
  WkFilter::State state{};
  const long settle = std::lround(30.0 / dt_s), measure = std::lround(20.0 / dt_s);
  double sum2 = 0;
  for (long n = 0; n < settle + measure; ++n) {
    const double y = filter.step(std::sin(2 * kPi * f_Hz * n * dt_s), state);
    if (n >= settle) sum2 += y * y;
  }
  return std::sqrt(2.0 * sum2 / measure);
}
}  // namespace

TEST_CASE("Wk magnitude matches the ISO 2631-1 table") {
  for (const auto& entry : kTable) {
    INFO("f = " << entry.f_Hz << " Hz");
    CHECK(wk_magnitude(entry.f_Hz) == Approx(entry.magnitude).epsilon(0.01));
  }
  // Outside the band the weighting falls away.
  CHECK(wk_magnitude(0.05) < 0.05);
  CHECK(wk_magnitude(400.0) < 0.05);
}

TEST_CASE("the discretised Wk filter has the table's gains at a 1 ms step") {
  for (const auto& entry : kTable) {
    INFO("f = " << entry.f_Hz << " Hz");
    CHECK(discrete_gain(entry.f_Hz, 1e-3) == Approx(entry.magnitude).epsilon(0.015));
  }
}
