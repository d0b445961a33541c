// Scenario sets: grids expand to their product with stable names, samples are the same
// for a seed and differ for another, the payload as a variable reproduces the truck's
// two load cases and balances an off-centre load, validation roads are generated apart
// from the training roads, and bad sets are one-line errors naming the key.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <set>

#include "hydroride/constants.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/simulate.hpp"
#include "hydroride/studies/study.hpp"
#include "hydroride/vehicle.hpp"
#include "sim_fixtures.hpp"

namespace {

using hydroride::InputError;
using namespace hydroride;

const char* kBase = R"(
[scenario.base]
road = "iso8608"
road_class = "C"
seed = 1
speed_kmh = 40.0
duration_s = 2.0
warmup_s = 0.5
load_case = "loaded"

[scenario.slope]
road = "long_slope"
speed_kmh = 30.0
duration_s = 2.0
)";

// A study file layered over the embedded reference truck, as `hydroride` reads one.
studies::Study load(const std::string& text) {
  auto document = studies::StudyDocument::from_string(std::string(kBase) + text, "sets.toml");
  document.merge_under(studies::StudyDocument::embedded_reference_truck());
  return studies::load_study(document);
}

std::vector<std::string> names_of(const studies::Study& study) {
  std::vector<std::string> names;
  for (const auto& s : study.scenarios) names.push_back(s.name);
  return names;
}

// Every double of a load case equal bit for bit.
bool same_load(const LoadCase& a, const LoadCase& b) {
  return std::memcmp(&a.sprung_mass_kg, &b.sprung_mass_kg, sizeof(double)) == 0 &&
         std::memcmp(&a.front_axle_share, &b.front_axle_share, sizeof(double)) == 0 &&
         std::memcmp(&a.pitch_inertia_kgm2, &b.pitch_inertia_kgm2, sizeof(double)) == 0 &&
         std::memcmp(&a.roll_inertia_kgm2, &b.roll_inertia_kgm2, sizeof(double)) == 0 &&
         std::memcmp(&a.cg_height_m, &b.cg_height_m, sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("a grid expands to the product of its lists, with names saying what varies") {
  const auto study = load(R"(
[scenario_set.roads]
template = "base"
grid = { seed = "3..5", load_case = ["loaded", "empty"] }
weights = { load_case = [3.0, 1.0] }
[study]
scenarios = ["roads", "slope"]
)");
  const std::vector<std::string> expected = {
      "base/load_case=loaded/seed=3", "base/load_case=loaded/seed=4", "base/load_case=loaded/seed=5",
      "base/load_case=empty/seed=3",  "base/load_case=empty/seed=4",  "base/load_case=empty/seed=5",
      "slope"};
  CHECK(names_of(study) == expected);
  REQUIRE(study.scenario_info.size() == 7);
  for (int k = 0; k < 6; ++k) {
    CHECK(study.scenario_info[k].group == "roads");
    CHECK(study.scenario_info[k].weight == (k < 3 ? 3.0 : 1.0));
    CHECK(study.scenario_info[k].random_road);
  }
  CHECK(study.scenario_info[6].group == "slope");
  CHECK_FALSE(study.scenario_info[6].random_road);
  CHECK(study.scenarios[3].load_case == "empty");
  // The seed makes the road: the same seed under both loads drives the same road, and
  // other seeds other roads.
  const auto& loaded3 = study.scenarios[0].road->z_left_m;
  CHECK(loaded3 == study.scenarios[3].road->z_left_m);
  CHECK(loaded3 != study.scenarios[1].road->z_left_m);
  CHECK(study.scenario_info[0].identity == study.scenario_info[1].identity);
  CHECK(study.scenario_info[0].road != study.scenario_info[1].road);
  // A set's name selects all its members.
  const auto roads = studies::select_scenarios({"roads"}, study.scenarios, study.scenario_info, "k");
  CHECK(roads == std::vector<int>{0, 1, 2, 3, 4, 5});
}

TEST_CASE("a numeric range of a grid gives its members from, from + step, ... up to to") {
  const auto study = load(R"(
[scenario_set.speeds]
template = "base"
grid = { speed_kmh = { from = 20.0, to = 40.0, step = 10.0 } }
)");
  // Without a [study] list the study runs every scenario, then every set.
  REQUIRE(study.scenarios.size() == 5);
  CHECK(study.scenarios[2].name == "base/speed_kmh=20");
  CHECK(study.scenarios[4].name == "base/speed_kmh=40");
  CHECK(study.scenario_info[4].group == "speeds");
  CHECK(study.scenarios[3].speed_mps == Approx(30.0 / 3.6));
}

TEST_CASE("a sampled set is the same for the same seed and another for another seed") {
  auto sampled = [](int seed) {
    return load(R"(
[scenario_set.spread]
template = "base"
[scenario_set.spread.sample]
count = 6
sample_seed = )" + std::to_string(seed) + R"(
payload_fraction = { distribution = "truncated_normal", mean = 1.0, std = 0.07, lower = 0.8, upper = 1.2 }
gas_temperature_K = { distribution = "uniform", lower = 263.0, upper = 313.0 }
seed = { distribution = "sequence", values = "101..106" }
[study]
scenarios = ["spread"]
)");
  };
  const auto a = sampled(7), b = sampled(7), c = sampled(8);
  REQUIRE(a.scenarios.size() == 6);
  CHECK(names_of(a) == names_of(b));
  CHECK(names_of(a) != names_of(c));
  CHECK(a.scenarios[0].name.rfind("base/sample=1/gas_temperature_K=", 0) == 0);
  for (std::size_t k = 0; k < 6; ++k) {
    CHECK(a.scenarios[k].payload_fraction == b.scenarios[k].payload_fraction);
    CHECK(a.scenarios[k].payload_fraction >= 0.8);
    CHECK(a.scenarios[k].payload_fraction <= 1.2);
    CHECK(a.scenarios[k].gas_temperature_K >= 263.0);
    CHECK(a.scenarios[k].gas_temperature_K <= 313.0);
  }
  // The sequence gives member k the k-th road seed, whatever the sample's seed.
  CHECK(a.scenarios[2].road->z_left_m == c.scenarios[2].road->z_left_m);
  CHECK(a.scenarios[2].road->z_left_m != a.scenarios[3].road->z_left_m);
}

TEST_CASE("sampled distributions have their stated shares") {
  // The haulage policy of the example study: at most 10% of loads above 110%, none
  // above 120%. For the truncated normal (1, 0.07) on [0.8, 1.2] the share above 1.1 is
  // (Phi(2.857) - Phi(1.429)) / (Phi(2.857) - Phi(-2.857)) = 0.0747; a doubled std would
  // give 0.24, a halved one 0.0023.
  const auto study = load(R"(
[scenario_set.spread]
template = "base"
[scenario_set.spread.sample]
count = 2000
sample_seed = 3
payload_fraction = { distribution = "truncated_normal", mean = 1.0, std = 0.07, lower = 0.8, upper = 1.2 }
load_case = { distribution = "discrete", values = ["loaded", "empty"], weights = [3.0, 1.0] }
[study]
scenarios = ["spread"]
)");
  int above = 0, beyond = 0;
  double mean = 0.0;
  for (const auto& s : study.scenarios) {
    above += s.payload_fraction > 1.1;
    beyond += s.payload_fraction > 1.2;
    mean += s.payload_fraction / 2000.0;
  }
  // 4 standard errors of a binomial share at n = 2000: 4 sqrt(0.0747 0.925 / 2000) = 0.024.
  CHECK(std::abs(above / 2000.0 - 0.0747) < 0.024);
  CHECK(beyond == 0);
  CHECK(std::abs(mean - 1.0) < 4.0 * 0.07 / std::sqrt(2000.0));
  // The payload fraction replaces the load case; the discrete draw still lands in the
  // member's table, and its weights show in the names: about 3 in 4 say loaded.
  int loaded = 0;
  for (const auto& s : study.scenarios) loaded += s.name.find("load_case=loaded") != std::string::npos;
  CHECK(std::abs(loaded / 2000.0 - 0.75) < 4.0 * std::sqrt(0.75 * 0.25 / 2000.0));
}

TEST_CASE("payload fractions 0 and 1 are the truck's empty and loaded cases exactly") {
  const TruckParams truck = fixtures::reference_truck();
  CHECK(same_load(payload_body(truck, 0.0, 0.0).load, truck.load_case("empty")));
  CHECK(same_load(payload_body(truck, 1.0, 0.0).load, truck.load_case("loaded")));
  // The formula itself (not the exact cases) reaches both ends: docs/model.md 11.
  for (const double p : {1e-12, 1.0 - 1e-12}) {
    const LoadCase near = payload_body(truck, p, 0.0).load;
    const LoadCase& end = truck.load_case(p < 0.5 ? "empty" : "loaded");
    CHECK(near.sprung_mass_kg == Approx(end.sprung_mass_kg).epsilon(1e-9));
    CHECK(near.front_axle_share == Approx(end.front_axle_share).epsilon(1e-9));
    CHECK(near.pitch_inertia_kgm2 == Approx(end.pitch_inertia_kgm2).epsilon(1e-9));
    CHECK(near.roll_inertia_kgm2 == Approx(end.roll_inertia_kgm2).epsilon(1e-9));
    CHECK(near.cg_height_m == Approx(end.cg_height_m).epsilon(1e-9));
  }
  // Half the payload: the mass halfway, the CG where the two bodies' moments put it.
  const LoadCase half = payload_body(truck, 0.5, 0.0).load;
  CHECK(half.sprung_mass_kg == Approx(0.5 * (111000.0 + 329000.0)));
  const double L = truck.wheelbase_m;
  const double c_e = (1 - 0.47) * L, c_l = (1 - 0.33) * L;
  const double c_p = (329000.0 * c_l - 111000.0 * c_e) / 218000.0;
  const double c_half = (111000.0 * c_e + 0.5 * 218000.0 * c_p) / 220000.0;
  CHECK((1.0 - half.front_axle_share) * L == Approx(c_half).epsilon(1e-12));

  // A run at payload 1 is the loaded run, bit for bit.
  Scenario loaded = fixtures::iso_scenario('C', 12.0, 3.0, 0.5, 4);
  Scenario by_payload = loaded;
  by_payload.payload_fraction = 1.0;
  const Candidate candidate{truck, fixtures::controller(ControlLaw::compensated_skyhook)};
  const RunResult a = simulate(loaded, candidate), b = simulate(by_payload, candidate);
  REQUIRE(a.status == RunStatus::ok);
  REQUIRE(a.metrics.size() == b.metrics.size());
  for (std::size_t m = 0; m < a.metrics.size(); ++m) {
    INFO(a.metrics[m].first);
    CHECK(std::memcmp(&a.metrics[m].second, &b.metrics[m].second, sizeof(double)) == 0);
  }
}

TEST_CASE("an off-centre payload loads the left struts more and keeps the body balanced") {
  const TruckParams truck = fixtures::reference_truck();
  const double offset = 0.6, p = 1.1;
  const PayloadBody body = payload_body(truck, p, offset);
  const double m_p = 329000.0 - 111000.0, m = 111000.0 + p * m_p;
  const double y = p * m_p * offset / m;
  CHECK(body.cg_lateral_m == Approx(y).epsilon(1e-12));
  // The offset adds its parallel-axis terms to the roll inertia (docs/model.md 11).
  const PayloadBody centred = payload_body(truck, p, 0.0);
  CHECK(body.load.roll_inertia_kgm2 - centred.load.roll_inertia_kgm2 ==
        Approx(111000.0 * y * y + p * m_p * (offset - y) * (offset - y)).epsilon(1e-9));
  // Static strut loads: they carry the weight, and their moments about the CG vanish.
  double total = 0.0, roll = 0.0, pitch = 0.0;
  const double a = (1.0 - body.load.front_axle_share) * truck.wheelbase_m;
  const double b = body.load.front_axle_share * truck.wheelbase_m;
  for (int i = 0; i < kCorners; ++i) {
    const double f = static_corner_load_N(truck, body.load, i, body.cg_lateral_m);
    const double spacing = truck.axle(corner_axle(i)).strut_spacing_m;
    total += f;
    roll += f * ((corner_is_left(i) ? 0.5 : -0.5) * spacing - body.cg_lateral_m);
    pitch += f * (corner_axle(i) == Axle::front ? a : -b);
  }
  CHECK(total == Approx(m * kGravity_mps2).epsilon(1e-12));
  CHECK(std::abs(roll) < 1e-9 * total);
  CHECK(std::abs(pitch) < 1e-9 * total);
  CHECK(static_corner_load_N(truck, body.load, front_left, y) > static_corner_load_N(truck, body.load, front_right, y));
  // On a flat road the off-centre truck stays at rest.
  Scenario flat = fixtures::iso_scenario('C', 12.0, 2.0, 0.5, 1);
  flat.road = std::make_shared<RoadProfile>(RoadProfile{-20.0, 100.0, {0.0, 0.0}, {0.0, 0.0}});
  flat.payload_fraction = p;
  flat.payload_offset_m = offset;
  const RunResult still = simulate(flat, {truck, fixtures::controller(ControlLaw::passive)});
  REQUIRE(still.status == RunStatus::ok);
  CHECK(still.metric("rms_roll_acc_radps2") < 1e-9);
  CHECK(still.metric("rms_heave_acc_mps2") < 1e-9);
}

TEST_CASE("validation seeds re-run each kind of training road, and join deterministic roads as they are") {
  const auto study = load(R"(
[scenario_set.roads]
template = "base"
grid = { seed = "1..3", load_case = ["loaded", "empty"] }
[validation]
seeds = "101..104"
[study]
scenarios = ["roads", "slope"]
)");
  // Two kinds of random road (loaded, empty) x 4 seeds, and the slope.
  REQUIRE(study.validation.scenarios.size() == 9);
  CHECK(study.validation.scenarios[0].name == "validation:base/load_case=loaded/seed=101");
  CHECK(study.validation.scenarios[4].name == "validation:base/load_case=empty/seed=101");
  CHECK(study.validation.scenarios[8].name == "slope");
  // Each kind keeps its share of weight: 3 training roads become 4 validation roads.
  CHECK(study.validation.info[0].weight == Approx(0.75));
  CHECK(study.validation.info[0].identity == study.scenario_info[0].identity);
  CHECK(study.warnings.empty());
  for (std::size_t v = 0; v < 8; ++v) {
    for (const auto& t : study.scenarios) CHECK(study.validation.scenarios[v].road->z_left_m != t.road->z_left_m);
  }
}

TEST_CASE("validation roads that the training drives are a warning") {
  const auto study = load(R"(
[scenario_set.roads]
template = "base"
grid = { seed = "1..3" }
[validation]
seeds = [3, 4]
[study]
scenarios = ["roads"]
)");
  REQUIRE(study.warnings.size() == 1);
  CHECK(study.warnings[0].find("validation:base/seed=3") != std::string::npos);
  CHECK(study.warnings[0].find("not held out") != std::string::npos);
}

TEST_CASE("bad sets are one-line errors naming the key") {
  auto fails = [](const std::string& text, const std::string& key, const std::string& why) {
    INFO(text);
    REQUIRE_THROWS_AS(load(text), InputError);
    try {
      load(text);
    } catch (const InputError& error) {
      const std::string message = error.what();
      CHECK(message.find(key) != std::string::npos);
      CHECK(message.find(why) != std::string::npos);
      CHECK(message.find('\n') == std::string::npos);
    }
  };
  fails("[scenario_set.s]\ntemplate = \"base\"\n[study]\nscenarios = [\"s\"]\n", "scenario_set.s", "an empty set");
  fails("[scenario_set.s]\ntemplate = \"base\"\ngrid = { seed = \"5..2\" }\n", "scenario_set.s.grid.seed",
        "a range with no members");
  fails("[scenario_set.s]\ntemplate = \"base\"\ngrid = { speed_kmh = [] }\n", "scenario_set.s.grid.speed_kmh",
        "a list with no members");
  fails("[scenario_set.s]\ntemplate = \"nope\"\ngrid = { seed = [1] }\n", "scenario_set.s.template", "nope");
  fails("[scenario_set.s]\ntemplate = \"base\"\n[scenario_set.s.sample]\ncount = 4\n"
        "payload_fraction = { distribution = \"normal\", mean = 1.0, std = -0.1 }\n",
        "scenario_set.s.sample.payload_fraction.std", "must be > 0");
  fails("[scenario_set.s]\ntemplate = \"base\"\n[scenario_set.s.sample]\ncount = 4\n"
        "payload_fraction = { distribution = \"uniform\", lower = 1.0, upper = 0.5 }\n",
        "scenario_set.s.sample.payload_fraction.upper", "must exceed lower");
  fails("[scenario_set.s]\ntemplate = \"base\"\n[scenario_set.s.sample]\ncount = 4\n"
        "payload_fraction = { distribution = \"truncated_normal\", mean = 1.0, std = 0.01, lower = 2.0, upper = 3.0 }\n",
        "payload_fraction.lower", "no probability");
  fails("[scenario_set.s]\ntemplate = \"base\"\n[scenario_set.s.sample]\ncount = 4\n"
        "seed = { distribution = \"sequence\", values = \"1..3\" }\n",
        "scenario_set.s.sample.seed.values", "one value per sample");
  fails("[scenario_set.s]\ntemplate = \"base\"\ngrid = { seed = [1, 2] }\nweights = { seed = [1.0] }\n",
        "scenario_set.s.weights.seed", "one weight per value");
  // A member whose values the scenario reader rejects names the key and the member.
  fails("[scenario_set.s]\ntemplate = \"base\"\ngrid = { speed_kmh = [40, 500] }\n", "speed_kmh",
        "member base/speed_kmh=500");
  fails("[scenario_set.s]\ntemplate = \"base\"\ngrid = { payload_fraction = [1.0, -0.5] }\n", "payload_fraction",
        "must be within");
  fails("[validation]\nseeds = \"9..3\"\n", "validation.seeds", "a range with no members");
}
