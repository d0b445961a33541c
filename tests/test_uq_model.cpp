// The UQ model carries scenario keys on the candidate: a sample's payload as a load case
// of its truck, its gas temperature as the precharge re-stated at that temperature. Both
// must give the runs the scenario keys themselves give; and a batch's results must not
// depend on the thread count.
#include <catch2/catch.hpp>
#include <cmath>

#include "hydroride/optimize/uq/uq_model.hpp"
#include "hydroride/studies/study.hpp"
#include "study_parts.hpp"

using namespace hydroride;

namespace {

const std::string kStudy =
    fixtures::study_of_controllers({"passive", "compensated_skyhook"}) +
    fixtures::class_c_road("short_c", 40, 3.0, 1.0) +
    fixtures::design("c_sky_front", {"controller.compensated_skyhook.c_sky_front_Nspm"}, "1.0e5", "3.0e6") +
    fixtures::objective({"rms_heave_acc_mps2"}) +
    fixtures::optimize_head("compensated_skyhook") +
    R"(algorithms = ["GN_DIRECT_L"]
[uncertain.payload]
key = "scenario.payload_fraction"
distribution = "uniform"
lower = 0.5
upper = 1.1
[uncertain.temperature]
key = "scenario.gas_temperature_K"
distribution = "uniform"
lower = 263.0
upper = 333.0
)";

studies::StudyDocument layered_study() {
  studies::StudyDocument document = studies::StudyDocument::from_string(kStudy, "study.toml");
  document.merge_under(studies::StudyDocument::embedded_reference_truck());
  return document;
}

struct Loaded {
  studies::StudyDocument document = layered_study();
  studies::Study study = studies::load_study(document);
  optimize::OptimizeSpec spec = optimize::read_optimize_spec(document, study);
};

}  // namespace

TEST_CASE("A sample's payload and gas temperature on the candidate run as the scenario keys do", "[uq]") {
  const Loaded l;
  const optimize::uq::UqModel model(
      l.study, l.spec,
      optimize::uq::read_uncertain(l.document, optimize::base_candidate(l.study, l.spec), l.spec), false);
  REQUIRE(model.input_names() == std::vector<std::string>{"payload", "temperature"});
  const double payload = 0.7, temperature = 303.0;  // hotter tops the empty truck out
  OT::Sample rows(1, 2);
  rows(0, 0) = payload;
  rows(0, 1) = temperature;
  cluster::LocalExecutor local;
  const auto results = model.evaluate(rows, local, 1);
  REQUIRE(results[0].status == RunStatus::ok);

  // The same run with the keys on the scenario itself.
  Scenario scenario = l.study.scenarios[0];
  scenario.payload_fraction = payload;
  scenario.gas_temperature_K = temperature;
  const RunResult direct = simulate(scenario, optimize::base_candidate(l.study, l.spec));
  REQUIRE(direct.status == RunStatus::ok);
  const auto& names = model.problem().metric_names();
  int compared = 0;
  for (std::size_t m = 0; m < names.size(); ++m) {
    const double expected = direct.metric(names[m]);
    INFO(names[m]);
    // The re-stated precharge gives the same charge to the root finder's 1e-12.
    CHECK(results[0].metrics[0][m] == Approx(expected).epsilon(1e-8).margin(1e-12));
    ++compared;
  }
  CHECK(compared > 10);
  // The temperature matters here: at 303 K the truck sits visibly higher than at 293 K.
  Scenario cold = scenario;
  cold.gas_temperature_K = 293.15;
  CHECK(simulate(cold, optimize::base_candidate(l.study, l.spec)).metric("rms_heave_acc_mps2") !=
        Approx(direct.metric("rms_heave_acc_mps2")).epsilon(1e-4));
}

TEST_CASE("A UQ batch gives the same bits at 1 and 2 threads", "[uq]") {
  const Loaded l;
  const optimize::uq::UqModel model(
      l.study, l.spec,
      optimize::uq::read_uncertain(l.document, optimize::base_candidate(l.study, l.spec), l.spec), false);
  OT::Sample rows(5, 2);
  for (int i = 0; i < 5; ++i) {
    rows(i, 0) = 0.5 + 0.1 * i;
    rows(i, 1) = 280.0 + 5.0 * i;
  }
  cluster::LocalExecutor local;
  const auto one = model.evaluate(rows, local, 1), two = model.evaluate(rows, local, 2);
  for (int i = 0; i < 5; ++i) {
    REQUIRE(one[i].status == RunStatus::ok);
    CHECK(one[i].metrics == two[i].metrics);
  }
}
