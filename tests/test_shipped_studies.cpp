// Every study file shipped under studies/ reads and validates, so a change to a loader
// cannot leave a shipped study broken until someone runs it.
#include <catch2/catch.hpp>

#include <filesystem>

#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/optimize/pareto/pareto_spec.hpp"
#include "hydroride/studies/study.hpp"

using namespace hydroride;

TEST_CASE("the shipped studies read and validate") {
  const auto dir = std::filesystem::path(HYDRORIDE_SOURCE_DIR) / "studies";
  for (const char* name : {"paper", "tune_gains", "size_orifices", "precharge", "full_design", "modes"}) {
    INFO(name);
    const auto document = studies::study_document(dir / (std::string(name) + ".toml"), {});
    const studies::Study study = studies::load_study(document);
    CHECK(!study.scenarios.empty());
    CHECK(!study.controllers.empty());
    if (std::string(name) != "paper" && std::string(name) != "modes") {
      const auto spec = optimize::read_optimize_spec(document, study);
      CHECK(spec.variables.size() >= 2);
      CHECK(spec.controller == "compensated_skyhook");
      CHECK(spec.start.size() == spec.variables.size());
    }
  }
}

TEST_CASE("the shipped studies of the ADD, SH-ADD and clipped LQ laws read and validate") {
  const auto dir = std::filesystem::path(HYDRORIDE_SOURCE_DIR) / "studies";
  const std::pair<const char*, ControlLaw> laws[] = {
      {"add", ControlLaw::add}, {"sh_add", ControlLaw::sh_add}, {"clipped_lq", ControlLaw::clipped_lq}};
  for (const auto& [name, law] : laws) {
    INFO(name);
    const studies::Study study = studies::load_study(studies::study_document(dir / ("law_" + std::string(name) + ".toml"), {}));
    REQUIRE(study.controllers.size() == 3);
    CHECK(study.controllers[2].law == law);
    CHECK(study.scenarios.size() == 2);
  }
}

TEST_CASE("the shipped Pareto study reads and validates") {
  const auto file = std::filesystem::path(HYDRORIDE_SOURCE_DIR) / "studies" / "pareto_ride_attitude.toml";
  const auto document = studies::study_document(file, {});
  const studies::Study study = studies::load_study(document);
  const auto spec = optimize::read_pareto_spec(document, study);
  CHECK(spec.objectives.size() == 2);
  CHECK(spec.design.variables.size() == 10);
  CHECK(spec.markers == std::vector<std::string>{"passive", "skyhook", "compensated_skyhook"});
  CHECK(spec.peer.enabled);
}
