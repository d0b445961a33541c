// Small-amplitude free response of the reference truck against the eigenvalues of the
// linearised mass and stiffness matrices (strut rates at static, tyres, and the
// destabilising gravity moments of the tilted body).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>

#include "hydroride/constants.hpp"
#include "hydroride/simulate.hpp"
#include "sim_fixtures.hpp"

using namespace hydroride;

namespace {

struct Linearised {
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(7, 7), stiffness = Eigen::MatrixXd::Zero(7, 7);
};

// q = (z, theta, phi, zu_fl, zu_fr, zu_rl, zu_rr); M q'' + K q = 0 about equilibrium.
Linearised linearise(const TruckParams& truck, const LoadCase& load) {
  Linearised lin;
  const double a = cg_to_front_axle_m(truck, load), b = cg_to_rear_axle_m(truck, load);
  lin.mass.diagonal() << load.sprung_mass_kg, load.pitch_inertia_kgm2, load.roll_inertia_kgm2,
      truck.front.unsprung_mass_kg, truck.front.unsprung_mass_kg, truck.rear.unsprung_mass_kg,
      truck.rear.unsprung_mass_kg;
  for (int i = 0; i < kCorners; ++i) {
    const Axle axle = corner_axle(i);
    const StrutModel strut(truck.strut(axle), static_strut_load_N(load, axle),
                           truck.strut(axle).precharge_temperature_K);
    REQUIRE(strut.feasible());
    const double k = strut.spring_rate_Npm(strut.static_stroke_m());
    const double x = axle == Axle::front ? a : -b;
    const double y = (corner_is_left(i) ? 0.5 : -0.5) * truck.axle(axle).strut_spacing_m;
    // Strut deflection d = zu - z + x theta - y phi: its gradient over q.
    Eigen::VectorXd g = Eigen::VectorXd::Zero(7);
    g << -1, x, -y, 0, 0, 0, 0;
    g[3 + i] = 1;
    lin.stiffness += k * g * g.transpose();
    lin.stiffness(3 + i, 3 + i) += truck.axle(axle).tyre_stiffness_Npm;
  }
  const double weight = load.sprung_mass_kg * kGravity_mps2;
  lin.stiffness(1, 1) -= weight * (load.cg_height_m - truck.pitch_centre_height_m);
  lin.stiffness(2, 2) -= weight * (load.cg_height_m - truck.roll_centre_height_m);
  return lin;
}

// Frequency of a signal from its zero crossings (linearly interpolated).
double crossing_frequency(const TimeSeries& series, std::size_t column) {
  double first = -1, last = -1;
  int crossings = 0;
  for (std::size_t r = 1; r < series.rows.size(); ++r) {
    const double y0 = series.rows[r - 1][column], y1 = series.rows[r][column];
    if ((y0 < 0) != (y1 < 0)) {
      const double t0 = series.rows[r - 1][0], t1 = series.rows[r][0];
      const double t = t0 + (t1 - t0) * y0 / (y0 - y1);
      if (first < 0) first = t;
      last = t;
      ++crossings;
    }
  }
  REQUIRE(crossings > 8);
  return (crossings - 1) / (2.0 * (last - first));
}

}  // namespace

TEST_CASE("free-response frequencies match the linearised eigenvalues within 2%") {
  const TruckParams truck = fixtures::reference_truck();
  for (const char* load_name : {"loaded", "empty"}) {
    const LoadCase& load = truck.load_case(load_name);
    const Linearised lin = linearise(truck, load);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(lin.stiffness, lin.mass);
    REQUIRE(solver.info() == Eigen::Success);
    const char* columns[7] = {"heave_m", "pitch_rad", "roll_rad", "front_left_wheel_m",
                              "front_right_wheel_m", "rear_left_wheel_m", "rear_right_wheel_m"};
    const double lever[7] = {1, 3, 2, 1, 1, 1, 1};  // m per unit, to compare coordinates
    for (int mode = 0; mode < 7; ++mode) {
      const double expected_Hz = std::sqrt(solver.eigenvalues()[mode]) / (2 * kPi);
      Eigen::VectorXd shape = solver.eigenvectors().col(mode);
      int dominant = 0;
      for (int k = 0; k < 7; ++k) {
        if (std::abs(shape[k]) * lever[k] > std::abs(shape[dominant]) * lever[dominant]) dominant = k;
      }
      shape *= 1e-4 / (shape[dominant] * lever[dominant]);  // 0.1 mm: the linear range
      Scenario scenario = fixtures::flat_scenario(12.0);
      scenario.load_case = load_name;
      for (int k = 0; k < 7; ++k) scenario.initial_displacement[k] = shape[k];
      TimeSeries series;
      const RunResult result =
          simulate(scenario, {truck, fixtures::controller(ControlLaw::passive)}, &series);
      REQUIRE(result.status == RunStatus::ok);
      std::size_t column = 0;
      while (series.columns[column] != columns[dominant]) ++column;
      INFO(load_name << " mode " << mode << " (" << columns[dominant] << ")");
      CHECK(crossing_frequency(series, column) == Approx(expected_Hz).epsilon(0.02));
      if (mode < 3) CHECK((expected_Hz > 0.5 && expected_Hz < 2.0));  // body modes ~1 Hz
    }
  }
}
