// The seam's spectral evaluator against the linear model it wraps: the same numbers as
// spectral.hpp's direct computation, bit for bit, at 1 and 2 threads and in any batch;
// a candidate that cannot stand is infeasible in the simulator's words; spectral terms
// beside simulated ones fill their own columns, and a study of spectral terms alone
// simulates nothing; and a spectral design study of a
// linear-damper quarter car finds the damping the closed form of docs/model.md 10 and a dense
// scan of the spectral function put at its optimum.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "hydroride/linear_model.hpp"
#include "hydroride/optimize/common/confirmation.hpp"
#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/common/spectral_evaluator.hpp"
#include "hydroride/optimize/study/optimize_run.hpp"
#include "hydroride/spectral.hpp"
#include "scratch_dir.hpp"
#include "study_parts.hpp"

namespace {

using namespace hydroride;
using namespace hydroride::optimize;
namespace fs = std::filesystem;

const fs::path kDir = fixtures::scratch_dir("hydroride_test_spectral_evaluator");

cluster::LocalExecutor local_executor;

struct Loaded {
  studies::StudyDocument document;
  studies::Study study;
  OptimizeSpec spec;
};

// Over the embedded reference truck, or (`own_truck`) a truck the study gives whole.
Loaded load(const std::string& text, bool own_truck = false) {
  auto document = studies::StudyDocument::from_string(text, "study.toml");
  if (!own_truck) document.merge_under(studies::StudyDocument::embedded_reference_truck());
  auto study = studies::load_study(document);
  study.name = "test";
  auto spec = read_optimize_spec(document, study);
  return {std::move(document), std::move(study), std::move(spec)};
}

// The reference truck, passive and skyhook (its ideal linear counterpart), loaded and
// empty on class C: every kind of damper linearisation and both load cases.
const std::string kTruckStudy =
    std::string(R"(
[study]
controllers = ["passive", "skyhook"]
[truck.point.cab]
x_behind_front_axle_m = 0.5
height_m = 5.0
[controller.passive]
[controller.skyhook]
)") +
    fixtures::class_c_road("c_loaded", 50, 2.0, 0.5) +
    fixtures::class_c_road("c_empty", 40, 2.0, 0.5, "load_case = \"empty\"\n") +
    fixtures::design("precharge_front", {"strut.front.precharge_Pa"}, "1.0e6", "6.0e6") +
    fixtures::design("c_sky", {"controller.skyhook.c_sky_front_Nspm"}, "1.0e5", "3.0e6") +
    fixtures::objective({"rms_heave_acc_mps2", "cab_iso2631_wk_rms_mps2"}) +
    fixtures::optimize_head("skyhook") +
    R"(fidelity = "spectral"
algorithms = ["GN_DIRECT_L"]
max_evaluations = 10
local = "none"
)";

// spectral.hpp's own answer for one candidate on one scenario of the problem.
std::vector<std::pair<std::string, double>> direct(const Loaded& l, const DesignProblem& problem,
                                                   const Candidate& candidate, int s) {
  const Scenario& scenario = problem.scenarios()[s];
  const LinearTruck truck = linear_truck(candidate, scenario.load_case, scenario.gas_temperature_K);
  REQUIRE(truck.feasible);
  const auto linear = equivalent_linear_system(truck, *l.study.road_spectra[l.spec.scenarios[s]], scenario.speed_mps);
  REQUIRE(linear.converged);
  return spectral_metrics(truck, linear.rms);
}

std::vector<Candidate> some_candidates(const DesignProblem& problem) {
  // Values in the variables' order, by name: c_sky, precharge_front.
  return {problem.candidate({2.0e5, 3.0e6}), problem.candidate({1.0e6, 4.0e6}), problem.candidate({2.5e6, 3.3e6}),
          problem.study_candidate("passive")};
}

bool same_bits(const std::vector<PointResult>& a, const std::vector<PointResult>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].status != b[k].status || a[k].reason != b[k].reason) return false;
    for (std::size_t s = 0; s < a[k].metrics.size(); ++s) {
      for (std::size_t m = 0; m < a[k].metrics[s].size(); ++m) {
        const double x = a[k].metrics[s][m], y = b[k].metrics[s][m];
        if (!(x == y || (std::isnan(x) && std::isnan(y)))) return false;
      }
    }
  }
  return true;
}

}  // namespace

TEST_CASE("the spectral evaluator gives spectral.hpp's numbers bit for bit, feasible or not") {
  const Loaded l = load(kTruckStudy);
  const DesignProblem problem(l.study, l.spec);
  REQUIRE(problem.fidelity() == Fidelity::spectral);
  REQUIRE(problem.metric_names() == spectral_metric_names(problem.base()));
  auto candidates = some_candidates(problem);
  // On 0.2 MPa of gas the front struts sit beyond their stroke: no static state.
  Candidate sunk = problem.candidate({2.0e5, 3.0e6});
  sunk.truck.strut_front.precharge_Pa = 2.0e5;
  candidates.push_back(sunk);
  const auto results = SpectralEvaluator(problem, 2).run(candidates);
  REQUIRE(results.size() == candidates.size());
  for (std::size_t c = 0; c + 1 < candidates.size(); ++c) {
    INFO("candidate " << c << ": " << results[c].reason);
    REQUIRE(results[c].status == RunStatus::ok);
    for (std::size_t s = 0; s < problem.scenarios().size(); ++s) {
      const auto expected = direct(l, problem, candidates[c], static_cast<int>(s));
      REQUIRE(expected.size() == problem.metric_names().size());
      for (std::size_t m = 0; m < expected.size(); ++m) {
        INFO(problem.scenario_names()[s] << " " << expected[m].first);
        CHECK(problem.metric_names()[m] == expected[m].first);
        CHECK(results[c].metrics[s][m] == expected[m].second);  // bit for bit
      }
    }
  }
  const PointResult& failed = results.back();
  CHECK(failed.status == RunStatus::infeasible);
  CHECK(failed.reason == static_infeasibility(sunk));
  CHECK_THAT(failed.reason, Catch::StartsWith("strut front, load case ") && Catch::Contains("static stroke"));
  for (const auto& row : failed.metrics) {
    for (const double v : row) CHECK(std::isnan(v));
  }
}

TEST_CASE("spectral results depend on neither the thread count nor the batch") {
  const Loaded l = load(kTruckStudy);
  const DesignProblem problem(l.study, l.spec);
  const auto candidates = some_candidates(problem);
  const auto one = SpectralEvaluator(problem, 1).run(candidates);
  const auto two = SpectralEvaluator(problem, 2).run(candidates);
  CHECK(same_bits(one, two));
  std::vector<PointResult> alone;
  for (const auto& c : candidates) alone.push_back(SpectralEvaluator(problem, 2).run({c}).front());
  CHECK(same_bits(one, alone));
  // And the study's evaluator of a spectral study is this one: no simulation.
  StudyEvaluator evaluator(problem, local_executor, 2);
  CHECK(same_bits(evaluator.run(candidates), one));
  CHECK(evaluator.time_tally().candidates == 0);
  CHECK(evaluator.spectral_tally().candidates == static_cast<long>(candidates.size()));
}

TEST_CASE("a spectral term of a simulated study reads its own spectral_ column") {
  std::string text = kTruckStudy;
  text.replace(text.find("fidelity = \"spectral\""), 21, "fidelity = \"time\"");
  const std::string term = "{ metric = \"cab_iso2631_wk_rms_mps2\" }";
  text.replace(text.find(term), term.size(), "{ metric = \"cab_iso2631_wk_rms_mps2\", fidelity = \"spectral\" }");
  const Loaded l = load(text);
  REQUIRE(l.spec.fidelity == Fidelity::time);
  REQUIRE(l.spec.spectral_columns == std::vector<std::string>{"spectral_cab_iso2631_wk_rms_mps2"});
  CHECK(l.spec.objective.terms[1].metric == "spectral_cab_iso2631_wk_rms_mps2");
  const DesignProblem problem(l.study, l.spec);
  const auto& names = problem.metric_names();
  REQUIRE(names.back() == "spectral_cab_iso2631_wk_rms_mps2");
  const int column = static_cast<int>(names.size()) - 1;
  int simulated_column = -1;
  for (std::size_t m = 0; m < names.size(); ++m) {
    if (names[m] == "cab_iso2631_wk_rms_mps2") simulated_column = static_cast<int>(m);
  }
  const std::vector<Candidate> candidates{problem.candidate({2.0e5, 3.0e6})};
  StudyEvaluator evaluator(problem, local_executor, 2);
  const auto mixed = evaluator.run(candidates);
  const auto simulated = SimulatorEvaluator(problem, local_executor, 2).run(candidates);
  REQUIRE(mixed[0].status == RunStatus::ok);
  for (std::size_t s = 0; s < problem.scenarios().size(); ++s) {
    const auto expected = direct(l, problem, candidates[0], static_cast<int>(s));
    double wk = std::numeric_limits<double>::quiet_NaN();
    for (const auto& [key, value] : expected) {
      if (key == "cab_iso2631_wk_rms_mps2") wk = value;
    }
    CHECK(mixed[0].metrics[s][column] == wk);
    CHECK(mixed[0].metrics[s][simulated_column] == simulated[0].metrics[s][simulated_column]);
    // Two estimates of one figure, not one figure twice.
    CHECK(mixed[0].metrics[s][column] != mixed[0].metrics[s][simulated_column]);
  }
  CHECK(evaluator.time_tally().candidates == 1);
  CHECK(evaluator.spectral_tally().candidates == 1);
}

TEST_CASE("a simulated study whose every term is spectral is a spectral study: nothing is simulated") {
  std::string text = kTruckStudy;
  text.replace(text.find("fidelity = \"spectral\""), 21, "fidelity = \"time\"");
  const std::string terms = "[{ metric = \"rms_heave_acc_mps2\" }, { metric = \"cab_iso2631_wk_rms_mps2\" }]";
  text.replace(text.find(terms), terms.size(),
               "[{ metric = \"rms_heave_acc_mps2\", fidelity = \"spectral\" }, "
               "{ metric = \"cab_iso2631_wk_rms_mps2\", fidelity = \"spectral\" }]");
  const Loaded l = load(text);
  CHECK(l.spec.fidelity == Fidelity::spectral);
  CHECK(l.spec.spectral_columns.empty());
  CHECK(l.spec.objective.terms[0].metric == "rms_heave_acc_mps2");
  const DesignProblem problem(l.study, l.spec);
  StudyEvaluator evaluator(problem, local_executor, 2);
  const auto candidates = some_candidates(problem);
  CHECK(same_bits(evaluator.run(candidates), SpectralEvaluator(problem, 1).run(candidates)));
  CHECK(evaluator.time_tally().candidates == 0);
}

namespace {

// docs/model.md 10's quarter car on each corner (the fixture of linear_fixtures.hpp as a
// study): a = b, I_yy = m a b and pitch and roll centres at the CG, so the corners move
// independently, and the body point above the front left strut rides that corner's
// quarter car. One variable: the damping of all four struts.
const std::string kQuarterCarStudy =
    std::string(R"(
[study]
controllers = ["passive", "tuned"]
[truck]
wheelbase_m = 2.0
pitch_centre_height_m = 1.0
roll_centre_height_m = 1.0
road_track_m = 1.6
[truck.front]
unsprung_mass_kg = 35.0
tyre_stiffness_Npm = 160.0e3
tyre_damping_Nspm = 0.0
strut_spacing_m = 1.6
[truck.rear]
unsprung_mass_kg = 35.0
tyre_stiffness_Npm = 160.0e3
tyre_damping_Nspm = 0.0
strut_spacing_m = 1.6
[truck.load_case.loaded]
sprung_mass_kg = 1000.0
front_axle_share = 0.5
pitch_inertia_kgm2 = 1000.0
roll_inertia_kgm2 = 400.0
cg_height_m = 1.0
[truck.load_case.empty]
sprung_mass_kg = 1000.0
front_axle_share = 0.5
pitch_inertia_kgm2 = 1000.0
roll_inertia_kgm2 = 400.0
cg_height_m = 1.0
[truck.point.corner]
x_behind_front_axle_m = 0.0
y_left_m = 0.8
height_m = 1.0
[strut.front]
type = "linear"
spring_stiffness_Npm = 16.0e3
damping_Nspm = 1000.0
stroke_m = 1.0
[strut.rear]
type = "linear"
spring_stiffness_Npm = 16.0e3
damping_Nspm = 1000.0
stroke_m = 1.0
[controller.passive]
[controller.tuned]
law = "passive"
)") +
    fixtures::class_c_road("road", 72, 2.0, 0.5) +
    fixtures::design("damping", {"strut.front.damping_Nspm", "strut.rear.damping_Nspm"}, "150.0", "4000.0", "log") +
    fixtures::objective({"corner_rms_vertical_acc_mps2"}) +
    fixtures::optimize_head("tuned") +
    R"(fidelity = "spectral"
algorithms = ["GN_DIRECT_L"]
max_evaluations = 40
local = "LN_BOBYQA"
local_evaluations = 80
local_xtol_rel = 1e-9
)";

// The spectral RMS of the corner's vertical acceleration at damping c, from spectral.hpp.
double corner_acceleration(const Loaded& l, double c) {
  Candidate candidate{l.study.truck, l.study.controllers[1]};
  candidate.truck.strut_front.damping_Nspm = c;
  candidate.truck.strut_rear.damping_Nspm = c;
  const LinearTruck truck = linear_truck(candidate, "loaded");
  const auto linear = equivalent_linear_system(truck, *l.study.road_spectra[0], l.study.scenarios[0].speed_mps);
  for (const auto& [key, value] : spectral_metrics(truck, linear.rms)) {
    if (key == "corner_rms_vertical_acc_mps2") return value;
  }
  FAIL("no corner metric");
  return 0.0;
}

}  // namespace

TEST_CASE("a spectral study of a linear quarter car finds the damping that minimises its body acceleration") {
  const Loaded l = load(kQuarterCarStudy, true);
  RunOptions options;
  options.out = kDir / "quarter_car";
  options.threads = 2;
  fs::remove_all(options.out);
  const OptimizeRun run = run_optimization(l.document, l.study, l.spec, options, local_executor);
  REQUIRE(run.best >= 0);
  const double found = run.evaluations[run.best].values[0];

  // docs/model.md 10 under white road velocity: E[zs''^2] ~ k_t c + k_s^2 (m_s + m_u) / c,
  // least at c* = k_s sqrt((m_s + m_u) / k_t); the ISO road's band limits move it a little.
  const double closed_form = 16.0e3 * std::sqrt((250.0 + 35.0) / 160.0e3);
  CHECK(found == Approx(closed_form).epsilon(0.02));  // 667.6 against 675.3

  // A dense scan of the spectral function itself, refined by golden sections.
  double best_c = 0.0, best_value = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 200; ++k) {
    const double c = 150.0 * std::pow(4000.0 / 150.0, k / 200.0);
    const double value = corner_acceleration(l, c);
    if (value < best_value) best_value = value, best_c = c;
  }
  double lo = best_c / std::pow(4000.0 / 150.0, 1.0 / 200.0), hi = best_c * std::pow(4000.0 / 150.0, 1.0 / 200.0);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int k = 0; k < 60; ++k) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (corner_acceleration(l, a) < corner_acceleration(l, b)) hi = b;
    else lo = a;
  }
  const double scanned = 0.5 * (lo + hi);
  CHECK(found == Approx(scanned).epsilon(1e-4));
  // The objective is the ratio to the passive truck (c = 1000 N s/m) at the optimum.
  CHECK(run.evaluations[run.best].score.objective ==
        Approx(corner_acceleration(l, scanned) / corner_acceleration(l, 1000.0)).epsilon(1e-6));

  // The confirmation simulated the best design and others over the ranking.
  REQUIRE(run.confirmation.ran);
  CHECK(run.confirmation.rows.front() == run.best);
  CHECK(run.confirmation.rows.size() >= 3);
  CHECK(run.speed.spectral_candidates == static_cast<long>(run.evaluations.size()));
  CHECK(run.speed.time_candidates == static_cast<long>(run.confirmation.rows.size()) + 1);
}

TEST_CASE("Spearman's rank correlation") {
  CHECK(spearman_rank_correlation({1, 2, 3, 4}, {10, 20, 30, 40}) == Approx(1.0));
  CHECK(spearman_rank_correlation({1, 2, 3, 4}, {4, 3, 2, 1}) == Approx(-1.0));
  // One swap of neighbours among 4: 1 - 6 * 2 / (4 * 15) = 0.8.
  CHECK(spearman_rank_correlation({1, 2, 3, 4}, {1, 3, 2, 4}) == Approx(0.8));
  CHECK(std::isnan(spearman_rank_correlation({1, 1, 1}, {1, 2, 3})));
}
