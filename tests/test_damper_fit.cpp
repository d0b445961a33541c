// The damper fit (docs/model.md 8): the templated force against StrutModel, recovery of known
// coefficients from synthetic bench data (noise-free, noisy, with gross outliers), the
// standard errors against the spread over many seeds, rank-deficiency warnings, the fitted
// strut file read back, and bench CSV errors that name the row and column.
#include <catch2/catch.hpp>

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/fit/bench_data.hpp"
#include "hydroride/optimize/fit/damper_fit.hpp"
#include "hydroride/optimize/fit/damper_fit_force.hpp"
#include "hydroride/optimize/fit/damper_fit_output.hpp"
#include "hydroride/optimize/fit/damper_fit_stats.hpp"
#include "hydroride/strut.hpp"
#include "hydroride/studies/study_document.hpp"
#include "hydroride/studies/truck_loader.hpp"
#include "scratch_dir.hpp"

using namespace hydroride;
using namespace hydroride::optimize;
using Catch::Contains;

namespace {

constexpr double kStaticLoad_N = 5.3e5;  // the front strut's loaded share; the damper ignores it
constexpr double kT0_K = 293.15;

StrutModel model_of(const StrutParams& p) { return StrutModel(p, kStaticLoad_N, kT0_K); }

// The bench's "true" damper: the reference front strut with other discharge coefficients,
// so a fit started from the reference file has somewhere to go.
StrutParams orifice_truth() {
  StrutParams p;
  p.orifice_discharge_coeff = 0.68;
  p.check_discharge_coeff = 0.55;
  p.valve_discharge_coeff = 0.82;
  return p;
}

// Every coefficient of the full model away from the reference file's value.
StrutParams full_truth() {
  StrutParams p = orifice_truth();
  p.flow_exponent = 1.85;
  p.laminar_damping_Nspm = 3.0e4;
  p.friction_force_N = 2500.0;
  p.relief_pressure_Pa = 22.0e6;
  return p;
}

double relative_error(double estimate, double truth) { return std::abs(estimate / truth - 1.0); }

// The largest relative error over the free coefficients.
double worst_error(const DamperFit& fit, const StrutParams& truth) {
  const auto c = coefficients_of(truth);
  double worst = 0.0;
  for (std::size_t k = 0; k < kCoefficients; ++k) {
    if (fit.coefficients[k].free) worst = std::max(worst, relative_error(fit.coefficients[k].value, c[k]));
  }
  return worst;
}

FitOptions options_for(const FitModel& model, const std::string& loss = "none") {
  FitOptions options;
  options.model = model;
  options.loss = LossSpec::parse(loss);
  return options;
}

const std::filesystem::path kDir = fixtures::scratch_dir("hydroride_test_damper_fit");

}  // namespace

TEST_CASE("templated damper force equals StrutModel::damper_force_N") {
  StrutParams variants[5];
  variants[1] = full_truth();
  variants[2] = full_truth();
  variants[2].flow_exponent = 2.6;
  variants[2].valve_min_opening = 0.2;
  variants[3].check_valve_count = 0;
  variants[3].friction_force_N = 900.0;
  variants[4].bore_m = 0.32;  // the rear strut's geometry
  variants[4].rod_m = 0.25;
  variants[4].orifice_diameter_m = 0.005;
  variants[4].valve_diameter_m = 0.012;
  for (const StrutParams& p : variants) {
    const StrutModel strut = model_of(p);
    const DamperGeometry geometry = DamperGeometry::of(p);
    const DamperCoefficients<double> c = coefficients_of(p);
    for (int i = -200; i <= 200; ++i) {
      const double v = 0.01 * i;  // +-2 m/s: far into the relief at small openings
      for (const double x : {0.0, 0.03, 0.05, 0.1, 0.35, 0.5, 0.8, 1.0, 1.3}) {
        const double core = strut.damper_force_N(v, x);
        const double templated = damper_force_N(geometry, c, v, x);
        INFO("v = " << v << ", x = " << x);
        REQUIRE(std::abs(templated - core) <= 1e-12 * std::abs(core) + 1e-300);
      }
    }
  }
}

TEST_CASE("the automatic derivatives match finite differences of StrutModel") {
  const StrutParams p = full_truth();
  const DamperGeometry geometry = DamperGeometry::of(p);
  using Jet = ceres::Jet<double, kCoefficients>;
  DamperCoefficients<Jet> c;
  const auto values = coefficients_of(p);
  for (std::size_t k = 0; k < kCoefficients; ++k) c[k] = Jet(values[k], static_cast<int>(k));
  // One velocity below the relief in each direction, and one on the relief plateau.
  for (const auto& [v, x] : {std::pair{0.3, 0.5}, std::pair{-0.15, 1.0}, std::pair{-1.5, 0.05}}) {
    const Jet force = damper_force_N(geometry, c, v, x);
    CHECK(force.a == Approx(model_of(p).damper_force_N(v, x)).epsilon(1e-12));
    for (std::size_t k = 0; k < kCoefficients; ++k) {
      auto up = values, down = values;
      const double h = 1e-6 * std::max(std::abs(values[k]), 1.0);
      up[k] += h;
      down[k] -= h;
      const double numeric = (model_of(with_coefficients(p, up)).damper_force_N(v, x) -
                              model_of(with_coefficients(p, down)).damper_force_N(v, x)) / (2.0 * h);
      INFO("v = " << v << ", coefficient " << coefficient_info(k).key);
      CHECK(force.v[static_cast<Eigen::Index>(k)] == Approx(numeric).epsilon(1e-5).margin(1e-6 * std::abs(force.a)));
    }
  }
}

TEST_CASE("noise-free bench data: every free coefficient recovered within 0.1%") {
  SECTION("orifice model: K_d, K_c, K_e") {
    const BenchData data = synthesize_bench_data(model_of(orifice_truth()), BenchSweep{});
    const DamperFit fit = fit_damper(StrutParams{}, data, options_for(FitModel::orifice()));
    CHECK(fit.converged);
    CHECK(fit.warnings.empty());
    CHECK(worst_error(fit, orifice_truth()) < 1e-3);
    CHECK(fit.rmse_N < 1.0);
  }
  SECTION("full model: all seven, with a flow exponent away from 2") {
    const BenchData data = synthesize_bench_data(model_of(full_truth()), BenchSweep{});
    const DamperFit fit = fit_damper(StrutParams{}, data, options_for(FitModel::full()));
    INFO(fit.solver_report);
    CHECK(fit.converged);
    CHECK(fit.warnings.empty());
    CHECK(worst_error(fit, full_truth()) < 1e-3);
    CHECK(fit.starts.size() > 1);
  }
}

TEST_CASE("Gaussian noise: estimates within 3 standard errors") {
  BenchSweep sweep;
  sweep.noise_N = 2000.0;
  sweep.seed = 1;
  const BenchData data = synthesize_bench_data(model_of(full_truth()), sweep);
  const DamperFit fit = fit_damper(StrutParams{}, data, options_for(FitModel::full()));
  const auto truth = coefficients_of(full_truth());
  for (std::size_t k = 0; k < kCoefficients; ++k) {
    const auto& c = fit.coefficients[k];
    INFO(c.key << " = " << c.value << " +- " << c.std_error << ", truth " << truth[k]);
    REQUIRE(std::isfinite(c.std_error));
    CHECK(std::abs(c.value - truth[k]) < 3.0 * c.std_error);
    CHECK(c.ci95_low < c.value);
    CHECK(c.ci95_high > c.value);
  }
  CHECK(fit.residual_sigma_N == Approx(2000.0).epsilon(0.15));
}

// Mean reported standard error over the spread of the estimates, per discharge
// coefficient, over `seeds` noisy bench runs of a small problem (three openings, 21
// velocities each, so many fits stay fast).
std::vector<double> error_over_spread(int seeds) {
  BenchSweep sweep;
  sweep.openings = {0.25, 0.5, 1.0};
  sweep.points_per_opening = 21;
  sweep.velocity_max_mps = 0.5;
  sweep.noise_N = 3000.0;
  const StrutModel truth = model_of(orifice_truth());
  std::vector<std::vector<double>> estimates(kCoefficients);
  std::vector<double> mean_se(kCoefficients, 0.0);
  for (int seed = 1; seed <= seeds; ++seed) {
    sweep.seed = static_cast<std::uint64_t>(seed);
    FitOptions options = options_for(FitModel::orifice());
    options.multi_start = false;
    const DamperFit fit = fit_damper(StrutParams{}, synthesize_bench_data(truth, sweep), options);
    for (std::size_t k = 0; k < kCoefficients; ++k) {
      if (!fit.coefficients[k].free) continue;
      estimates[k].push_back(fit.coefficients[k].value);
      mean_se[k] += fit.coefficients[k].std_error / seeds;
    }
  }
  std::vector<double> ratios;
  for (const std::size_t k : {kOrificeDischarge, kCheckDischarge, kValveDischarge}) {
    const auto& e = estimates[k];
    double mean = 0.0, square = 0.0;
    for (const double value : e) mean += value / seeds;
    for (const double value : e) square += (value - mean) * (value - mean);
    const double spread = std::sqrt(square / (seeds - 1));
    UNSCOPED_INFO(coefficient_info(k).key << ": mean standard error " << mean_se[k] << ", spread " << spread);
    ratios.push_back(mean_se[k] / spread);
  }
  return ratios;
}

TEST_CASE("the reported standard errors agree with the spread over 50 seeds within 30%") {
  for (const double ratio : error_over_spread(50)) CHECK(ratio == Approx(1.0).margin(0.3));
}

TEST_CASE("over 400 seeds the standard errors agree within 12%, which a factor sqrt(2) fails") {
  // 50 seeds know the spread to about 10 %, 400 to 3.5 %: enough to catch the residual
  // variance taken as cost / (N - p), forgetting that Ceres' cost is 1/2 sum r^2.
  for (const double ratio : error_over_spread(400)) CHECK(ratio == Approx(1.0).margin(0.12));
}

TEST_CASE("5% gross outliers: a robust loss recovers the coefficients within 2%, least squares does not") {
  // The full model, whose friction and laminar terms ride on small forces that outliers
  // of 10-30 % of the largest force swamp. Quiet bench noise keeps the robust fits'
  // statistical error (standard errors below 0.4 %) well inside the 2 % asked.
  StrutParams truth = full_truth();
  truth.friction_force_N = 5000.0;
  BenchSweep sweep;
  sweep.noise_N = 100.0;
  sweep.outlier_fraction = 0.05;
  sweep.seed = 3;
  const BenchData data = synthesize_bench_data(model_of(truth), sweep);
  const DamperFit plain = fit_damper(StrutParams{}, data, options_for(FitModel::full()));
  INFO("plain least squares: worst error " << worst_error(plain, truth));
  CHECK(worst_error(plain, truth) > 0.10);
  for (const std::string loss : {"huber:500", "cauchy:500", "soft_l1:500"}) {
    const DamperFit robust = fit_damper(StrutParams{}, data, options_for(FitModel::full(), loss));
    INFO(loss << ": worst error " << worst_error(robust, truth));
    CHECK(worst_error(robust, truth) < 0.02);
    CHECK(robust.outliers >= 10);  // 5% of 205 samples is 10
    CHECK(robust.residual_sigma_N == Approx(100.0).epsilon(0.25));
  }
}

TEST_CASE("coefficients the data cannot separate are named in a warning") {
  SECTION("one valve opening: K_d and K_e enter only as K_d N_d S_d + K_e S_e x_e") {
    BenchSweep sweep;
    sweep.openings = {0.5};
    sweep.noise_N = 500.0;
    const BenchData data = synthesize_bench_data(model_of(orifice_truth()), sweep);
    const DamperFit fit = fit_damper(StrutParams{}, data, options_for(FitModel::orifice()));
    REQUIRE(fit.warnings.size() == 1);
    CHECK_THAT(fit.warnings[0], Contains("cannot tell apart") && Contains("orifice_discharge_coeff") &&
                                    Contains("valve_discharge_coeff"));
    CHECK_THAT(fit.warnings[0], !Contains("check_discharge_coeff"));
    CHECK(std::isnan(fit.coefficient("orifice_discharge_coeff").std_error));
    CHECK(std::isnan(fit.coefficient("valve_discharge_coeff").std_error));
    CHECK(std::isfinite(fit.coefficient("check_discharge_coeff").std_error));
  }
  SECTION("a relief no sample reaches") {
    BenchSweep sweep;
    sweep.openings = {0.5, 1.0};
    sweep.velocity_max_mps = 0.3;  // far below the relief at these openings
    const BenchData data = synthesize_bench_data(model_of(orifice_truth()), sweep);
    FitModel model = FitModel::orifice();
    model.set_free("relief_pressure_Pa", true, "--free");
    const DamperFit fit = fit_damper(StrutParams{}, data, options_for(model));
    REQUIRE(fit.warnings.size() == 1);
    CHECK_THAT(fit.warnings[0], Contains("relief_pressure_Pa") && Contains("not determined"));
  }
  SECTION("no compression samples: K_c is held, with a note") {
    BenchData data = synthesize_bench_data(model_of(orifice_truth()), BenchSweep{});
    BenchData rebound;
    for (std::size_t i = 0; i < data.size(); ++i) {
      if (data.velocity_mps[i] > 0.0) continue;
      rebound.velocity_mps.push_back(data.velocity_mps[i]);
      rebound.force_N.push_back(data.force_N[i]);
      rebound.opening.push_back(data.opening[i]);
    }
    const DamperFit fit = fit_damper(StrutParams{}, rebound, options_for(FitModel::orifice()));
    CHECK_FALSE(fit.coefficient("check_discharge_coeff").free);
    CHECK(fit.warnings.empty());
    REQUIRE_FALSE(fit.notes.empty());
    CHECK_THAT(fit.notes[0], Contains("check_discharge_coeff") && Contains("compression"));
  }
}

TEST_CASE("the fitted strut file reads back and reproduces the bench curve") {
  BenchSweep sweep;
  sweep.noise_N = 500.0;
  const StrutModel truth = model_of(full_truth());
  const BenchData data = synthesize_bench_data(truth, sweep);
  const DamperFit fit = fit_damper(StrutParams{}, data, options_for(FitModel::full()));

  studies::StudyDocument reference = studies::StudyDocument::embedded_reference_truck();
  TruckParams truck = studies::read_truck(reference);
  truck.strut_front = fit.fitted;
  const auto file = kDir / "fitted_truck.toml";
  write_fitted_truck_toml(file, reference, truck, {"test"});

  // As `simulate` and `strut` read it: the file over the embedded truck.
  studies::StudyDocument document = studies::StudyDocument::from_file(file);
  document.merge_under(studies::StudyDocument::embedded_reference_truck());
  const TruckParams back = studies::read_truck(document);
  const auto fitted = coefficients_of(fit.fitted);
  const auto read = coefficients_of(back.strut_front);
  for (std::size_t k = 0; k < kCoefficients; ++k) CHECK(read[k] == fitted[k]);
  CHECK(back.strut_rear.relief_pressure_Pa == truck.strut_rear.relief_pressure_Pa);
  CHECK(back.wheelbase_m == truck.wheelbase_m);
  // And without the embedded truck beneath (`strut --truck` reads the file alone).
  CHECK_NOTHROW(studies::read_truck(studies::StudyDocument::from_file(file)));

  const StrutModel simulated = model_of(back.strut_front);
  double worst_N = 0.0, largest_N = 0.0, sum_sq = 0.0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double v = data.velocity_mps[i], x = data.opening[i];
    worst_N = std::max(worst_N, std::abs(simulated.damper_force_N(v, x) - truth.damper_force_N(v, x)));
    largest_N = std::max(largest_N, std::abs(truth.damper_force_N(v, x)));
    const double r = simulated.damper_force_N(v, x) - data.force_N[i];
    sum_sq += r * r;
  }
  INFO("worst deviation from the true curve " << worst_N << " N of " << largest_N << " N");
  CHECK(worst_N < 0.005 * largest_N);
  CHECK(std::sqrt(sum_sq / data.size()) == Approx(500.0).epsilon(0.15));
}

TEST_CASE("strut_toml writes every strut parameter so it reads back exactly") {
  StrutParams p = full_truth();
  p.gas_constants = VanDerWaalsConstants::handbook();
  p.gas_process = GasProcess::polytropic;
  p.polytropic_exponent = 1.33;
  p.precharge_Pa = 3.3e6 + 0.1;
  const std::string text = std::string("[strut.front]\n") + strut_toml(p);
  studies::StudyDocument document = studies::StudyDocument::from_string(text, "strut.toml");
  document.merge_under(studies::StudyDocument::embedded_reference_truck());
  const StrutParams q = studies::read_truck(document).strut_front;
  CHECK(q.precharge_Pa == p.precharge_Pa);
  CHECK(q.gas_constants.a_Pa_m6_per_mol2 == p.gas_constants.a_Pa_m6_per_mol2);
  CHECK(q.gas_constants.b_m3_per_mol == p.gas_constants.b_m3_per_mol);
  CHECK(q.gas_process == GasProcess::polytropic);
  CHECK(q.polytropic_exponent == p.polytropic_exponent);
  CHECK(q.check_lift_m == p.check_lift_m);
  CHECK(q.friction_velocity_mps == p.friction_velocity_mps);
  CHECK(q.bumpstop_damping_Nspm == p.bumpstop_damping_Nspm);
  const auto a = coefficients_of(p), b = coefficients_of(q);
  for (std::size_t k = 0; k < kCoefficients; ++k) CHECK(a[k] == b[k]);
}

TEST_CASE("bench CSV: units by name, optional columns, skipped rows") {
  const BenchData data = parse_bench_csv(
      "# bench run 7\nvelocity_mm_per_s,force_kN,valve_opening,stroke_m,temperature_K\n"
      "-500, -310.5, 0.25, 0.1, 320\n250, 90, 1.0, 0.12, 321\n",
      "bench.csv");
  REQUIRE(data.size() == 2);
  CHECK(data.velocity_mps[0] == Approx(-0.5));
  CHECK(data.force_N[0] == Approx(-310500.0));
  CHECK(data.opening[1] == 1.0);
  CHECK(data.line_numbers[1] == 4);
  CHECK(data.temperature_K[0] == 320.0);
  CHECK(data.opening_measured);

  BenchReadOptions skip;
  skip.skip_bad_rows = true;
  skip.opening_when_absent = 0.4;
  const BenchData kept = parse_bench_csv(
      "velocity_m_per_s,force_N\n0.1,100\n0.2,abc\n0.3,nan\n0.4\n-0.1,-50\n", "bench.csv", skip);
  CHECK(kept.size() == 2);
  CHECK(kept.rejected_rows == 3);
  CHECK_THAT(kept.first_rejection, Contains("row 3") && Contains("force_N"));
  CHECK(kept.opening[0] == 0.4);
  CHECK_FALSE(kept.opening_measured);
}

TEST_CASE("bench CSV errors: one line naming the row or column") {
  const auto error_of = [](const std::string& text) {
    try {
      parse_bench_csv(text, "bench.csv");
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    FAIL("no error for: " << text);
    return std::string();
  };
  const auto one_line = [](const std::string& message) { return message.find('\n') == std::string::npos; };

  const std::string empty = error_of("");
  CHECK_THAT(empty, Contains("bench.csv") && Contains("empty"));
  const std::string comments_only = error_of("# nothing here\n\n");
  CHECK_THAT(comments_only, Contains("empty"));
  const std::string missing = error_of("velocity_m_per_s,valve_opening\n0.1,0.5\n");
  CHECK_THAT(missing, Contains("row 1") && Contains("missing column force_N or force_kN"));
  const std::string text = error_of("velocity_m_per_s,force_N\n0.1,100\n0.2,12x\n");
  CHECK_THAT(text, Contains("row 3") && Contains("column force_N") && Contains("\"12x\" is not a number"));
  const std::string nan = error_of("velocity_m_per_s,force_N\n0.1,100\nNaN,5\n");
  CHECK_THAT(nan, Contains("row 3") && Contains("column velocity_m_per_s") && Contains("not a finite number"));
  const std::string still = error_of("velocity_m_per_s,force_N\n0,100\n0.0,-3\n");
  CHECK_THAT(still, Contains("column velocity_m_per_s") && Contains("every velocity is zero"));
  const std::string opening = error_of("velocity_m_per_s,force_N,valve_opening\n0.1,100,0.5\n0.1,100,1.5\n");
  CHECK_THAT(opening, Contains("row 3") && Contains("column valve_opening") && Contains("[0, 1]"));
  const std::string both = error_of("velocity_m_per_s,velocity_mm_per_s,force_N\n0.1,100,5\n");
  CHECK_THAT(both, Contains("velocity_m_per_s and velocity_mm_per_s"));
  const std::string short_row = error_of("velocity_m_per_s,force_N\n0.1\n");
  CHECK_THAT(short_row, Contains("row 2") && Contains("missing cell"));
  for (const auto& message : {empty, missing, text, nan, still, opening, both, short_row}) CHECK(one_line(message));
}

TEST_CASE("too few samples for the model: the error says how many it needs") {
  const BenchData data =
      parse_bench_csv("velocity_m_per_s,force_N,valve_opening\n0.1,100,0.5\n-0.2,-300,1\n0,0,1\n", "bench.csv");
  REQUIRE_THROWS_WITH(fit_damper(StrutParams{}, data, options_for(FitModel::orifice())),
                      Contains("bench.csv") && Contains("2 samples") && Contains("need at least 4"));
  REQUIRE_THROWS_WITH(fit_damper(StrutParams{}, data, options_for(FitModel::full())), Contains("need at least 8"));
}

TEST_CASE("model and loss specs: choices and one-line errors") {
  CHECK(FitModel::orifice().free_count() == 3);
  CHECK(FitModel::full().free_count() == kCoefficients);
  FitModel model = FitModel::orifice();
  model.set_free("flow_exponent", true, "--free");
  CHECK(model.free[kFlowExponent]);
  CHECK(model.name == "orifice+flow_exponent");
  REQUIRE_THROWS_WITH(model.set_free("orifice_coeff", true, "--free"),
                      Contains("--free orifice_coeff") && Contains("orifice_discharge_coeff"));
  REQUIRE_THROWS_WITH(FitModel::named("quadratic"), Contains("--model quadratic"));
  CHECK(LossSpec::parse("huber:2000").kind == LossKind::huber);
  CHECK(LossSpec::parse("soft_l1:1500").scale_N == 1500.0);
  CHECK(LossSpec::parse("cauchy:2e3").text() == "cauchy:2000");
  REQUIRE_THROWS_WITH(LossSpec::parse("huber"), Contains("needs a scale"));
  REQUIRE_THROWS_WITH(LossSpec::parse("huber:-5"), Contains("> 0"));
  REQUIRE_THROWS_WITH(LossSpec::parse("tukey:5"), Contains("unknown loss"));
}

TEST_CASE("Student t quantiles and residual standard deviations") {
  CHECK(student_t_two_sided(0.95, 1) == Approx(12.7062).epsilon(1e-5));
  CHECK(student_t_two_sided(0.95, 2) == Approx(4.30265).epsilon(1e-5));
  CHECK(student_t_two_sided(0.95, 5) == Approx(2.57058).epsilon(1e-5));
  CHECK(student_t_two_sided(0.95, 10) == Approx(2.22814).epsilon(1e-5));
  CHECK(student_t_two_sided(0.95, 1000000) == Approx(1.95996).epsilon(1e-4));

  // A deterministic normal sample: the quantiles of N(0, 1) at (i + 1/2) / n.
  std::vector<double> residuals;
  for (int i = 0; i < 2001; ++i) {
    const double p = (i + 0.5) / 2001.0;
    double lo = -10.0, hi = 10.0;  // invert the normal CDF by bisection
    for (int k = 0; k < 100; ++k) {
      const double mid = 0.5 * (lo + hi);
      (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
    }
    residuals.push_back(0.5 * (lo + hi));
  }
  CHECK(residual_sigma(residuals, 3, false) == Approx(1.0).epsilon(0.01));
  CHECK(residual_sigma(residuals, 3, true) == Approx(1.0).epsilon(0.01));
  for (int i = 0; i < 100; ++i) residuals[static_cast<std::size_t>(20 * i)] += (i % 2 ? 50.0 : -50.0);
  CHECK(residual_sigma(residuals, 3, false) > 5.0);
  CHECK(residual_sigma(residuals, 3, true) == Approx(1.0).epsilon(0.08));
}
