// Whole design studies through the library, on short scenarios: a one-parameter study
// solved to the optimum a dense sweep finds; the same best.json at 1 and 2 threads;
// a finished run resumed re-evaluates nothing; infeasible designs are rows with their
// reason, never an abort.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "hydroride/optimize/common/batch_evaluator.hpp"
#include "hydroride/optimize/common/design_problem.hpp"
#include "hydroride/optimize/study/optimize_report.hpp"
#include "hydroride/optimize/study/optimize_run.hpp"
#include "hydroride/optimize/common/score.hpp"
#include "cli_fixtures.hpp"
#include "study_parts.hpp"
#include "scratch_dir.hpp"

namespace {

using namespace hydroride::optimize;
namespace studies = hydroride::studies;
namespace fs = std::filesystem;

const fs::path kDir = fixtures::scratch_dir("hydroride_test_optimize_run");

const std::string kScenario = fixtures::class_c_road("short_c", 50, 3.0, 1.0, "seed = 3\n");

// One variable: the fixed opening of a passive valve, against the default passive truck.
const std::string kOpeningStudy =
    fixtures::study_of_controllers({"passive", "tuned"}) + "law = \"passive\"\n" +
    fixtures::design("opening", {"controller.tuned.passive_opening"}, "0.05", "1.0") +
    fixtures::objective({"rms_heave_acc_mps2", "rms_pitch_acc_radps2"}) +
    fixtures::optimize_head("tuned") +
    R"(algorithms = ["GN_DIRECT_L"]
local = "LN_BOBYQA"
max_evaluations = 30
local_evaluations = 30
local_xtol_rel = 1e-6
)";

// Gains, orifices and a precharge low enough for some designs to sit on their bump stops.
const std::string kGainsStudy =
    fixtures::study_of_controllers({"passive", "compensated_skyhook"}) +
    fixtures::design(
        "c_sky", {"controller.compensated_skyhook.c_sky_front_Nspm", "controller.compensated_skyhook.c_sky_rear_Nspm"},
        "1.0e5", "3.0e6", "log") +
    fixtures::design("k_roll", {"controller.compensated_skyhook.k_roll"}, "0.0", "3.0") +
    fixtures::design("precharge_rear", {"strut.rear.precharge_Pa"}, "1.5e6", "4.0e6") +
    fixtures::objective({"rms_heave_acc_mps2", "rms_roll_acc_radps2"}) +
    fixtures::constraint("bumpstop_hits", "==", "0") +
    fixtures::constraint("max_stroke_use", "<=", "0.95") +
    fixtures::optimize_head("compensated_skyhook") +
    R"(algorithms = ["GN_DIRECT_L", "GN_ISRES", "GN_CRS2_LM"]
searches = 2
max_evaluations = 40
local_evaluations = 15
)";

struct Loaded {
  studies::StudyDocument document;
  studies::Study study;
  OptimizeSpec spec;
};

hydroride::cluster::LocalExecutor local_executor;

Loaded load(const std::string& text) {
  auto document = studies::StudyDocument::from_string(text + kScenario, "study.toml");
  document.merge_under(studies::StudyDocument::embedded_reference_truck());
  auto study = studies::load_study(document);
  study.name = "test";
  auto spec = read_optimize_spec(document, study);
  return {std::move(document), std::move(study), std::move(spec)};
}

OptimizeRun run(const Loaded& l, const std::string& name, int threads, bool resume = false) {
  const fs::path out = kDir / name;
  if (!resume) fs::remove_all(out);
  RunOptions options;
  options.out = out;
  options.threads = threads;
  options.resume = resume;
  OptimizeRun result = run_optimization(l.document, l.study, l.spec, options, local_executor);
  write_optimize_outputs(out, l.study, l.spec, result);
  return result;
}

using fixtures::read_text;

// The rows without their time column, sorted: what a run computed, not when.
std::vector<std::string> rows_without_time(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) rows.push_back(line.substr(0, line.rfind(',')));
  std::sort(rows.begin(), rows.end());
  return rows;
}

}  // namespace

TEST_CASE("a one-parameter study reaches the optimum of a dense sweep") {
  const Loaded l = load(kOpeningStudy);
  const DesignProblem problem(l.study, l.spec);
  std::vector<hydroride::Candidate> sweep;
  const int points = 191;
  for (int k = 0; k < points; ++k) sweep.push_back(problem.candidate({0.05 + 0.95 * k / (points - 1)}));
  const SimulatorEvaluator simulator(problem, local_executor, 0);
  const auto results = simulator.run(sweep);
  const auto reference = simulator.run({problem.study_candidate("passive")});
  const Scorer scorer(l.spec, problem.metric_names(), problem.scenario_names(), reference[0]);
  int best_k = 0;
  std::vector<double> f(points);
  for (int k = 0; k < points; ++k) {
    f[k] = scorer.score(results[k]).objective;
    if (f[k] < f[best_k]) best_k = k;
  }
  const double best_opening = 0.05 + 0.95 * best_k / (points - 1);
  // The sweep's optimum is inside the range: a real test of the search, not of a bound.
  REQUIRE(best_k > 0);
  REQUIRE(best_k < points - 1);

  const OptimizeRun r = run(l, "sweep", 0);
  const auto& best = r.evaluations[r.best];
  CHECK(best.score.feasible);
  CHECK(best.values[0] == Approx(best_opening).margin(2 * 0.95 / (points - 1)));
  CHECK(best.score.objective <= f[best_k] + 1e-9);
  CHECK(r.evaluations.size() < 2u + 30u + 30u);
}

TEST_CASE("the same study gives the same best.json and rows at 1 and 2 threads") {
  const Loaded l = load(kGainsStudy);
  const OptimizeRun one = run(l, "threads1", 1);
  const OptimizeRun two = run(l, "threads2", 2);
  REQUIRE(one.best >= 0);
  CHECK(one.evaluations[one.best].score.feasible);
  const std::string best_one = read_text(kDir / "threads1" / "best.json");
  CHECK(best_one.find("\"design\"") != std::string::npos);
  CHECK(best_one == read_text(kDir / "threads2" / "best.json"));
  CHECK(rows_without_time(kDir / "threads1" / "evaluations.csv") ==
        rows_without_time(kDir / "threads2" / "evaluations.csv"));
  // Some rear precharges leave the loaded truck beyond its stroke: recorded, not fatal.
  int infeasible = 0;
  for (const auto& row : one.evaluations) {
    if (row.result.status != hydroride::RunStatus::infeasible) continue;
    ++infeasible;
    CHECK_THAT(row.result.reason, Catch::StartsWith("strut rear, load case"));
    CHECK_FALSE(row.score.feasible);
  }
  CHECK(infeasible > 0);
}

TEST_CASE("resuming a finished run replays it and evaluates nothing again") {
  const Loaded l = load(kGainsStudy);
  const OptimizeRun first = run(l, "finished", 0);
  const std::string best = read_text(kDir / "finished" / "best.json");
  const auto rows = rows_without_time(kDir / "finished" / "evaluations.csv");
  const OptimizeRun again = run(l, "finished", 0, true);
  CHECK(again.session_evaluations == 0);
  CHECK(again.replayed_evaluations == static_cast<int>(first.evaluations.size()));
  CHECK(read_text(kDir / "finished" / "best.json") == best);
  CHECK(rows_without_time(kDir / "finished" / "evaluations.csv") == rows);
  // Without --resume the recorded run is not overwritten.
  CHECK_THROWS_WITH(run_optimization(l.document, l.study, l.spec, {kDir / "finished", false, 0, false}, local_executor),
                    Catch::Contains("pass --resume"));
  // Another study (here one more evaluation) may not resume it.
  Loaded changed = load(std::string(kGainsStudy) + "\n");
  changed.document.apply_override("optimize.max_evaluations=41");
  CHECK_THROWS_WITH(run_optimization(changed.document, changed.study, changed.spec,
                                     {kDir / "finished", true, 0, false}, local_executor),
                    Catch::Contains("made from another study"));
}
