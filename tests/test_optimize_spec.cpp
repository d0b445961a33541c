// The optimiser's study sections: a good study reads into the spec it says, and each
// kind of bad input is an InputError whose one line names the key and what is wrong.
#include <catch2/catch.hpp>

#include <string>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/studies/study.hpp"
#include "cli_fixtures.hpp"
#include "study_parts.hpp"

namespace {

using hydroride::InputError;
using namespace hydroride::optimize;
namespace studies = hydroride::studies;

const std::string kStudy =
    fixtures::study_of_controllers({"passive", "compensated_skyhook"}) +
    fixtures::class_c_road("short_c", 50, 2.0, 0.5) +
    fixtures::class_c_road("short_c_empty", 50, 2.0, 0.5, "load_case = \"empty\"\n") +
    fixtures::design(
        "c_sky", {"controller.compensated_skyhook.c_sky_front_Nspm", "controller.compensated_skyhook.c_sky_rear_Nspm"},
        "1.0e5", "3.0e6", "log") +
    fixtures::design("orifice_front", {"strut.front.orifice_diameter_m"}, "0.002", "0.006") +
    R"([objective]
terms = [{ metric = "rms_heave_acc_mps2", weight = 2.0 },
         { metric = "rms_roll_acc_radps2", scenarios = ["short_c"], aggregate = "worst" }]
aggregate = "mean"
)" +
    fixtures::constraint("bumpstop_hits", "==", "0") +
    fixtures::constraint("rms_dyn_tyre_load_ratio", "<=", "1.1") +
    R"(relative = true
scenarios = ["short_c_empty"]
)" +
    fixtures::optimize_head("compensated_skyhook") +
    R"(algorithms = ["GN_DIRECT_L", "GN_ISRES"]
searches = 3
max_evaluations = 40
)";

std::string with(const std::string& replace, const std::string& by) { return fixtures::replaced(kStudy, replace, by); }

OptimizeSpec read(const std::string& text) {
  const auto document = studies::StudyDocument::from_string(text, "study.toml");
  studies::StudyDocument layered = document;
  layered.merge_under(studies::StudyDocument::embedded_reference_truck());
  const auto study = studies::load_study(layered);
  return read_optimize_spec(layered, study);
}

}  // namespace

TEST_CASE("a design study reads into its spec") {
  const OptimizeSpec spec = read(kStudy);
  CHECK(spec.controller == "compensated_skyhook");
  REQUIRE(spec.variables.size() == 2);
  // Sorted by name: c_sky, orifice_front.
  CHECK(spec.variables[0].name == "c_sky");
  CHECK(spec.variables[0].keys.size() == 2);
  CHECK(spec.variables[0].scale == hydroride::Scale::log);
  CHECK(spec.variables[1].keys == std::vector<std::string>{"strut.front.orifice_diameter_m"});
  // Start values: the study's, the first key's for a tie.
  CHECK(spec.start[0] == 3.0e5);
  CHECK(spec.start[1] == 0.004);
  REQUIRE(spec.objective.terms.size() == 2);
  CHECK(spec.objective.terms[0].weight == 2.0);
  CHECK(spec.objective.terms[0].scenarios == std::vector<int>{0, 1});
  CHECK(spec.objective.terms[1].scenarios == std::vector<int>{0});
  CHECK(spec.objective.terms[1].aggregate.kind == Aggregate::worst);
  REQUIRE(spec.constraints.size() == 2);
  CHECK(spec.constraints[0].name == "bumpstop_hits_eq");
  CHECK(spec.constraints[0].op == ConstraintOp::equal);
  CHECK(spec.constraints[1].relative);
  CHECK(spec.constraints[1].scenarios == std::vector<int>{1});
  CHECK(spec.settings.algorithms.size() == 2);
  CHECK(spec.settings.searches == 3);
  CHECK(spec.settings.local == "LN_BOBYQA");
}

TEST_CASE("bad design studies are errors naming the key") {
  struct Case { std::string text, expected; };
  const Case cases[] = {
      {with("key = \"strut.front.orifice_diameter_m\"", "key = \"strut.front.orifice_diametr_m\""),
       "design.orifice_front.key = \"strut.front.orifice_diametr_m\": 'strut.front.orifice_diametr_m' is not a "
       "numeric key"},
      {with("controller.compensated_skyhook.c_sky_rear_Nspm", "controller.skyhook.c_sky_rear_Nspm"),
       "design.c_sky.keys"},
      {with("lower = 0.002\nupper = 0.006", "lower = 0.006\nupper = 0.002"),
       "design.orifice_front.upper = 0.002: must exceed lower = 0.0060000000000000001"},
      {with("lower = 1.0e5", "lower = 0.0"), "design.c_sky.lower = 0: must be > 0 on a log scale"},
      {with("lower = 0.002\nupper = 0.006", "lower = -0.002\nupper = 0.006"),
       "design.orifice_front.lower = -0.002: not a valid value (strut.front.orifice_diameter_m = -0.002: must be > 0)"},
      {with("\"GN_ISRES\"]", "\"GN_ISRESS\"]"), "optimize.algorithms = (an array): 'GN_ISRESS': NLopt has no algorithm"},
      {with("\"GN_ISRES\"]", "\"LD_MMA\"]"), "'LD_MMA': needs gradients"},
      {with("max_evaluations = 40", "max_evaluations = 40\nlocal = \"GN_CRS2_LM\""),
       "optimize.local = \"GN_CRS2_LM\": must be a local algorithm"},
      {with("metric = \"bumpstop_hits\"", "metric = \"bumpstop_hitz\""),
       "constraint[0].metric = \"bumpstop_hitz\": not a metric"},
      {with("op = \"==\"", "op = \"=<\""), "constraint[0].op = \"=<\": expected one of: <=, >=, =="},
      {with("{ metric = \"rms_heave_acc_mps2\", weight = 2.0 }", "{ metric = \"rms_heave\", weight = 2.0 }"),
       "objective.terms[0].metric = \"rms_heave\": not a metric"},
      {with("scenarios = [\"short_c\"]", "scenarios = [\"long_c\"]"), "'long_c' is not among the evaluated scenarios"},
      {with("searches = 3", "searches = 3\nmax_evals = 3"), "optimize.max_evals = 3: unknown key"},
      {with("controller = \"compensated_skyhook\"\nalgorithms", "controller = \"skyhook\"\nalgorithms"),
       "optimize.controller = \"skyhook\": the study runs no controller of that name"},
      {with("aggregate = \"mean\"", "aggregate = \"mean\"\nreference = \"groundhook\""),
       "objective.reference = \"groundhook\": the study runs no controller of that name"},
      {with("scale = \"log\"", "scale = \"logarithmic\""), "design.c_sky.scale = \"logarithmic\": expected one of"},
      {with("[design.orifice_front]\nkey", "[design.orifice_front]\nkeys = [\"strut.rear.rod_m\"]\nkey"),
       "design.orifice_front.keys = (an array): give key or keys, not both"},
      {with("[design.orifice_front]\nkey = \"strut.front.orifice_diameter_m\"",
            "[design.orifice_front]\nkey = \"controller.compensated_skyhook.c_sky_rear_Nspm\""),
       "sets 'controller.compensated_skyhook.c_sky_rear_Nspm', which another design variable sets too"},
  };
  for (const auto& c : cases) {
    INFO(c.expected);
    REQUIRE_THROWS_AS(read(c.text), InputError);
    REQUIRE_THROWS_WITH(read(c.text), Catch::Contains(c.expected));
    try {
      read(c.text);
    } catch (const InputError& error) {
      CHECK(std::string(error.what()).find('\n') == std::string::npos);
      CHECK_THAT(error.what(), Catch::StartsWith("study.toml"));
    }
  }
}

TEST_CASE("a study without the optimiser's sections says which is missing") {
  // A misspelt section is an unknown key to the study loader.
  CHECK_THROWS_WITH(read(with("[optimize]", "[optimise]")), Catch::Contains("optimise"));
  const std::string base = "[controller.passive]\n[controller.compensated_skyhook]\n"
                           "[scenario.a]\nduration_s = 1.0\n";
  CHECK_THROWS_WITH(read(base), Catch::Contains("no [optimize] table"));
  const std::string no_design =
      base + "[optimize]\ncontroller = \"compensated_skyhook\"\nalgorithms = [\"GN_DIRECT_L\"]\n";
  CHECK_THROWS_WITH(read(no_design), Catch::Contains("no [design.<name>] table"));
  const std::string no_objective =
      no_design + "[design.k]\nkey = \"controller.compensated_skyhook.k_roll\"\nlower = 0\nupper = 2\n";
  CHECK_THROWS_WITH(read(no_objective), Catch::Contains("no [objective] table"));
}
