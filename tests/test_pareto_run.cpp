// `hydroride pareto` on a small study with short scenarios: every front point is feasible
// and no evaluated point dominates it (the whole archive is checked); the same front at
// 1 and 2 threads; a run cut short (its log truncated mid-row, as a kill leaves it) and
// resumed ends with the uninterrupted run's front; bad studies are one-line errors with a
// non-zero exit.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/pareto/pareto_archive.hpp"
#include "hydroride/optimize/pareto/pareto_report.hpp"
#include "hydroride/optimize/pareto/pareto_run.hpp"
#include "hydroride/optimize/pareto/pareto_spec.hpp"
#include "hydroride/studies/version.hpp"
#include "cli_fixtures.hpp"
#include "study_parts.hpp"
#include "scratch_dir.hpp"

namespace {

using namespace hydroride::optimize;
namespace studies = hydroride::studies;
namespace fs = std::filesystem;

const fs::path kDir = fixtures::scratch_dir("hydroride_test_pareto_run");

const std::string kStudy =
    fixtures::study_of_controllers({"passive", "skyhook", "compensated_skyhook"}, "name = \"small_front\"\n") +
    fixtures::class_c_road("short_c", 50, 3.0, 1.0) +
    R"([design.c_sky_front_Nspm]
key = "controller.compensated_skyhook.c_sky_front_Nspm"
lower = 3.0e4
upper = 1.0e7
scale = "log"
[design.k_pitch]
key = "controller.compensated_skyhook.k_pitch"
lower = 0.0
upper = 3.0
[design.precharge_rear_Pa]
key = "strut.rear.precharge_Pa"
lower = 1.5e6
upper = 4.5e6
[[constraint]]
metric = "max_stroke_use"
op = "<="
value = 0.9
[pareto]
controller = "compensated_skyhook"
reference_point = [1.5, 1.5]
[pareto.screen]
points = 24
[pareto.weighted]
divisions = 2
[pareto.epsilon]
bounds = 3
[pareto.local]
evaluations = 12
[pareto.peer]
population = 8
)";

using fixtures::read_text;

struct Loaded {
  studies::StudyDocument document;
  studies::Study study;
  ParetoSpec spec;
};

Loaded load(const fs::path& file, const std::vector<std::string>& overrides = {}) {
  auto document = studies::study_document(file.string(), overrides);
  auto study = studies::load_study(document);
  auto spec = read_pareto_spec(document, study);
  return {std::move(document), std::move(study), std::move(spec)};
}

hydroride::cluster::LocalExecutor local_executor;

ParetoRun run_into(const Loaded& l, const fs::path& out, int threads, bool resume = false) {
  if (!resume) fs::remove_all(out);
  RunOptions options;
  options.out = out;
  options.threads = threads;
  options.resume = resume;
  ParetoRun run = run_pareto(l.document, l.study, l.spec, options, local_executor);
  write_pareto_outputs(out, l.study, l.spec, run);
  return run;
}

}  // namespace

TEST_CASE("Every front point is feasible and no evaluated point dominates it") {
  const Loaded l = load(fixtures::write_text(kDir, "archive.toml", kStudy));
  const ParetoRun run = run_into(l, kDir / "archive", 2);
  REQUIRE(run.front.points.size() >= 2);
  // Some evaluated designs break the stroke constraint: the check has something to reject.
  int infeasible = 0;
  for (const auto& row : run.evaluations) infeasible += row.score.feasible ? 0 : 1;
  CHECK(infeasible > 0);
  for (const int k : run.front.points) {
    const auto& p = run.evaluations[k];
    CHECK(p.score.feasible);
    CHECK(p.search >= 0);
    for (const auto& q : run.evaluations) {
      if (q.search < 0 || q.phase == "peer" || !q.score.feasible) continue;
      CHECK_FALSE(dominates(q.objectives, p.objectives));
    }
  }
  // front.csv holds the same points: variables, then obj_ride and obj_attitude.
  std::ifstream csv(kDir / "archive" / "front.csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header == "c_sky_front_Nspm,k_pitch,precharge_rear_Pa,obj_ride,obj_attitude,search,eval,phase");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  CHECK(lines == static_cast<int>(run.front.points.size()));
  // passive is the reference: (1, 1) exactly, and the peer ran on at least the budget.
  CHECK(run.evaluations[run.markers.front().row].objectives == std::vector<double>{1.0, 1.0});
  REQUIRE(run.peer.ran);
  CHECK(run.peer.evaluations >= run.method_evaluations);
  CHECK(run.front.hypervolume > 0.0);
  // The comparison judges the same two fronts the summary's first table reports.
  REQUIRE(run.comparison.ran);
  CHECK(run.comparison.ours.hypervolume == run.front.hypervolume);
  CHECK(run.comparison.peer.hypervolume == run.peer.front.hypervolume);
  CHECK(run.comparison.peer.points == static_cast<int>(run.peer.front.points.size()));
  CHECK_THAT(read_text(kDir / "archive" / "summary.md"), Catch::Contains("## The method against the peer") &&
                                                            Catch::Contains("## Cost"));
}

TEST_CASE("The peer's budget is a multiple of the method's") {
  const Loaded l = load(fixtures::write_text(kDir, "budget.toml", kStudy), {"pareto.peer.budget=2"});
  const ParetoRun run = run_into(l, kDir / "budget", 2);
  CHECK(run.peer.evaluations >= 2 * run.method_evaluations);
  // population x (generations + 1): the least whole number of generations past 2x.
  CHECK(run.peer.evaluations < 2 * run.method_evaluations + 2 * run.peer.population);
}

TEST_CASE("The same front at 1 and 2 threads") {
  const Loaded l = load(fixtures::write_text(kDir, "threads.toml", kStudy));
  run_into(l, kDir / "one", 1);
  run_into(l, kDir / "two", 2);
  CHECK(read_text(kDir / "one" / "front.csv") == read_text(kDir / "two" / "front.csv"));
  CHECK(read_text(kDir / "one" / "front.json") == read_text(kDir / "two" / "front.json"));
  const auto front = fixtures::read_json(kDir / "one" / "front.json");
  CHECK(front.at("version").get<std::string>() == hydroride::studies::project_version());
  CHECK(front.at("commit").get<std::string>() == hydroride::studies::build_commit());
}

TEST_CASE("A run cut short and resumed ends with the uninterrupted run's front") {
  const Loaded l = load(fixtures::write_text(kDir, "resume.toml", kStudy));
  const ParetoRun whole = run_into(l, kDir / "whole", 2);
  // As a kill leaves it: the header, some rows, and half of the next row.
  const std::string log = read_text(kDir / "whole" / "evaluations.csv");
  std::size_t cut = 0;
  for (int line = 0; line < 40; ++line) cut = log.find('\n', cut) + 1;
  fs::remove_all(kDir / "cut");
  fs::create_directories(kDir / "cut");
  fs::copy_file(kDir / "whole" / "run.json", kDir / "cut" / "run.json");
  std::ofstream(kDir / "cut" / "evaluations.csv") << log.substr(0, cut + 25);
  const ParetoRun resumed = run_into(l, kDir / "cut", 1, true);
  CHECK(resumed.session_evaluations == static_cast<int>(whole.evaluations.size()) - 39);
  CHECK(read_text(kDir / "cut" / "front.csv") == read_text(kDir / "whole" / "front.csv"));
  CHECK(read_text(kDir / "cut" / "front.json") == read_text(kDir / "whole" / "front.json"));
}

TEST_CASE("Bad Pareto studies are refused with one line naming the key") {
  const fs::path file = fixtures::write_text(kDir, "bad.toml", kStudy);
  using Catch::Contains;
  auto refused = [&](const std::vector<std::string>& overrides) {
    try {
      load(file, overrides);
    } catch (const hydroride::InputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  const std::string one = refused({"pareto.objective=[{name=\"ride\",terms=[{metric=\"iso2631_wk_rms_mps2\"}]}]"});
  CHECK_THAT(one, Contains("pareto.objective") && Contains("1 objective given") && Contains("2 or 3"));
  const std::string unknown =
      refused({"pareto.objective=[{name=\"a\",terms=[{metric=\"rms_heave_acc\"}]},{name=\"b\",terms=[{metric="
               "\"rms_pitch_acc_radps2\"}]}]"});
  CHECK_THAT(unknown, Contains("metric") && Contains("rms_heave_acc") && Contains("not a metric"));
  const std::string beaten = refused({"pareto.reference_point=[0.9, 1.5]"});
  CHECK_THAT(beaten, Contains("reference_point") && Contains("passive scores 1"));
  CHECK_THAT(refused({"pareto.reference_point=[1.5]"}), Contains("expected 2 numbers"));
  CHECK_THAT(refused({"pareto.peer.population=10"}), Contains("multiple of 4"));
  CHECK_THAT(refused({"pareto.peer.budget=0.5"}), Contains("pareto.peer.budget") && Contains("[1, 100]"));
  CHECK_THAT(refused({"pareto.epsilon.algorithm=\"GN_MLSL_LDS\""}), Contains("needs a local optimiser"));
  CHECK_THAT(refused({"pareto.methods=[\"screen\", \"pascoletti\"]"}), Contains("methods") && Contains("chebyshev"));
  CHECK_THAT(refused({"pareto.chebyshev.divisions=0"}), Contains("pareto.chebyshev") && Contains("divisions"));
  CHECK_THAT(refused({"pareto.chebyshev.reach=-0.1"}), Contains("reach"));
  CHECK_THAT(refused({"pareto.ends.evaluations=0"}), Contains("pareto.ends") && Contains("evaluations"));
  CHECK_THAT(refused({"pareto.local.penalty=0"}), Contains("penalty"));
  CHECK_THAT(refused({"pareto.local.margin=0.5"}), Contains("margin"));
  for (const std::string& message : {one, unknown, beaten}) CHECK(message.find('\n') == std::string::npos);

  // Through the command: one line on stderr, exit code 2, nothing written.
  int code = 0;
  const std::string output = fixtures::run_command(
      "pareto " + file.string() + " --out " + (kDir / "refused").string() + " --set 'pareto.reference_point=[0.9, 1.5]'",
      code);
  CHECK(code == 2);
  CHECK_THAT(output, Contains("hydroride: error:") && Contains("reference_point"));
  CHECK_FALSE(fs::exists(kDir / "refused" / "evaluations.csv"));
}
