#include "hydroride/studies/study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <stdexcept>

#include "hydroride/input_error.hpp"
#include "hydroride/metrics.hpp"
#include "hydroride/parameter_tables.hpp"
#include "hydroride/studies/input_limits.hpp"
#include "hydroride/studies/integer_range.hpp"
#include "hydroride/studies/parameter_reader.hpp"
#include "hydroride/studies/opencrg_file.hpp"
#include "hydroride/studies/opencrg_road.hpp"
#include "hydroride/studies/road_csv.hpp"
#include "hydroride/studies/scenario_set.hpp"
#include "hydroride/studies/run_budget.hpp"
#include "hydroride/studies/scenario_limits.hpp"
#include "hydroride/studies/table_reader.hpp"
#include "hydroride/studies/truck_loader.hpp"

namespace hydroride::studies {

namespace {

// Every profile starts this far behind the rear axle and is blended in over it, so a
// run starts at equilibrium (docs/model.md 6).
constexpr double kLeadIn_m = 10.0;

// What the study's scenarios have taken so far (training and validation together),
// checked against the budget before each road is sampled.
struct LoadTally {
  const RunBudget& budget;
  double road_bytes = 0.0;
};

ControllerParams read_controller(TableReader table, const std::string& name) {
  ControllerParams p;
  p.name = name;
  const std::string law = table.string_or("law", name);
  if (!parse_control_law(law, p.law)) {
    const std::string expected = "unknown control law '" + law +
                                 "' (expected passive, skyhook, skyhook_onoff, groundhook, hybrid, "
                                 "modal_skyhook, compensated_skyhook, add, sh_add or clipped_lq)";
    if (table.has("law")) table.fail("law", expected);
    table.fail_table(expected + "; name the law with law = \"...\"");
  }
  read_parameters(table, controller_parameters(), p);  // the law again, and the gains
  table.finish();
  return p;
}

Manoeuvre read_manoeuvre(TableReader& table, const std::string& prefix) {
  Manoeuvre m;
  m.value_mps2 = table.in_range_or(prefix + "_acc_mps2", -15.0, 15.0, 0.0);
  m.start_s = table.non_negative_or(prefix + "_start_s", 0.0);
  m.hold_s = table.non_negative_or(prefix + "_hold_s", 0.0);
  m.ramp_s = table.non_negative_or(prefix + "_ramp_s", 0.0);
  return m;
}

RoadLevel read_level(TableReader& table) {
  return *road_level_named(table.choice_or("road_level", {"mean", "lower", "upper"}, "mean"));
}

std::string format(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// A road_file, relative to the file that names it.
std::filesystem::path road_file_path(TableReader& table, const StudyDocument& document) {
  std::filesystem::path path(table.string("road_file"));
  if (path.is_relative())
    path = std::filesystem::path(document.origin(table.key_path("road_file"))).parent_path() / path;
  return path;
}

// road = "opencrg": the truck's two wheel tracks on the surface (docs/model.md 4.4), on
// the scenario's grid; the surface must reach the run's end, as a CSV profile must.
RoadProfile read_opencrg_road(TableReader& table, const StudyDocument& document, const TruckParams& truck,
                              double x_start, double length, double dx, std::string& description) {
  const CrgSurface surface = read_opencrg(road_file_path(table, document));
  CrgDrive drive;
  drive.track_m = truck.road_track_m;
  drive.lateral_offset_m = table.in_range_or("road_lateral_offset_m", -1e6, 1e6, 0.0);
  drive.start_u_m = table.in_range_or("road_start_m", -1e9, 1e9, surface.u_start_m);
  const auto offset_fault = [&](const std::string& message) {
    table.fail(table.has("road_lateral_offset_m") ? "road_lateral_offset_m" : "road_file", message);
  };
  if (!(drive.start_u_m >= surface.u_start_m && drive.start_u_m <= surface.u_end_m()))
    table.fail("road_start_m", "must lie on the surface, u = " + format(surface.u_start_m) + " .. " +
                                   format(surface.u_end_m()) + " m");
  for (const double v : {drive.lateral_offset_m - 0.5 * drive.track_m, drive.lateral_offset_m + 0.5 * drive.track_m})
    if (!(v >= surface.v_m.front() && v <= surface.v_m.back()))
      offset_fault("a wheel track at v = " + format(v) + " m (track " + format(drive.track_m) +
                   " m) is off the surface, v = " + format(surface.v_m.front()) + " .. " +
                   format(surface.v_m.back()) + " m");
  CrgRoad road;
  try {
    road = crg_drive_road(surface, drive, x_start, length, dx);
  } catch (const InputError& error) {
    offset_fault(error.what());
  }
  const double needed_end = x_start + length - 20.0;
  if (road.surface_end_x_m < needed_end)
    table.fail("road_file", "the surface ends at x = " + format(road.surface_end_x_m) +
                                " m; the run needs it to x = " + format(needed_end) + " m");
  description = "OpenCRG surface " + table.string("road_file") + " (" + crg_format_name(surface.format) +
                ", v = " + format(drive.lateral_offset_m) + " m)";
  return std::move(road.profile);
}

// Reads a scenario and samples its road, from x = -L - lead-in to beyond the run's end.
Scenario read_scenario(TableReader table, const std::string& name, const TruckParams& truck,
                       const StudyDocument& document, std::string& description,
                       std::optional<RoadSpectrum>& spectrum, LoadTally& tally) {
  Scenario s;
  s.name = name;
  const bool has_kmh = table.has("speed_kmh");
  if (has_kmh && table.has("speed_mps")) table.fail("speed_mps", "give speed_kmh or speed_mps, not both");
  s.speed_mps = has_kmh ? table.in_range("speed_kmh", 0.0, 200.0) / 3.6
                        : table.in_range_or("speed_mps", 0.0, 60.0, s.speed_mps);
  s.duration_s = table.positive("duration_s");
  s.dt_s = table.positive_or("dt_s", s.dt_s);
  // The wheel modes (4-7 Hz) and the 100 Hz band limit of the Wk weighting need a fine step.
  if (s.dt_s > 0.002) table.fail("dt_s", "must be <= 0.002 s");
  if (s.dt_s > s.duration_s) table.fail("dt_s", "must be shorter than duration_s");
  check_run_steps(table, s.duration_s, s.dt_s);  // scenario_limits.hpp
  s.warmup_s = table.non_negative_or("warmup_s", 0.0);
  if (s.warmup_s >= s.duration_s)
    table.fail("warmup_s", "must be shorter than duration_s = " + format(s.duration_s) + " s");
  s.load_case = table.string_or("load_case", "loaded");
  bool known_load = false;
  for (const auto& load : truck.load_cases) known_load = known_load || load.name == s.load_case;
  if (!known_load) table.fail("load_case", "the truck defines no such load case");
  // The payload as a variable replaces the load case (docs/model.md 11).
  if (table.has("payload_fraction")) {
    s.payload_fraction = table.in_range("payload_fraction", 0.0, 2.0);
    try {
      (void)payload_body(truck, s.payload_fraction, 0.0);
    } catch (const std::invalid_argument& error) {
      table.fail("payload_fraction", error.what());
    }
    s.load_case = "payload=" + format(s.payload_fraction);
  }
  s.payload_offset_m = table.in_range_or("payload_offset_m", -2.0, 2.0, 0.0);
  if (s.payload_offset_m != 0.0 && s.payload_fraction < 0.0)
    table.fail("payload_offset_m", "an offset of the payload needs payload_fraction");
  s.longitudinal = read_manoeuvre(table, "longitudinal");
  s.lateral = read_manoeuvre(table, "lateral");
  s.gas_temperature_K = table.positive_or("gas_temperature_K", 0.0);

  const double dx = table.positive_or("road_dx_m", 0.02);
  const double x_start = -truck.wheelbase_m - kLeadIn_m;
  const double length = scenario_road_length_m(s.speed_mps, s.duration_s, s.longitudinal) - x_start;
  const std::string road = table.choice_or("road", {"iso8608", "long_slope", "csv", "opencrg", "flat"}, "iso8608");
  check_road_samples(table, road, length, dx);
  // Every road is held for the whole run: the sum is the memory, before it is taken.
  tally.road_bytes += 16.0 * (road == "flat" ? 2.0 : length / dx + 1.0);
  check_within_budget(document.origin(table.key_path("road")) + ": the roads of the study's scenarios (at " +
                          echoed(name) + ")",
                      tally.road_bytes, tally.budget.max_road_bytes(), "bytes", tally.budget);
  RoadProfile profile;
  description = road;
  if (road == "iso8608") {
    Iso8608Params p;
    const std::string road_class = table.string_or("road_class", "C");
    if (road_class.size() != 1 || road_class[0] < 'A' || road_class[0] > 'H')
      table.fail("road_class", "expected an ISO 8608 class, A to H");
    p.road_class = road_class[0];
    p.level = read_level(table);
    p.coherence_k = table.non_negative_or("coherence_k", p.coherence_k);
    p.track_width_m = truck.road_track_m;
    p.n_min_cycles_per_m = table.positive_or("n_min_cycles_per_m", p.n_min_cycles_per_m);
    p.n_max_cycles_per_m = table.positive_or("n_max_cycles_per_m", p.n_max_cycles_per_m);
    if (p.n_max_cycles_per_m <= p.n_min_cycles_per_m)
      table.fail("n_max_cycles_per_m", "must exceed n_min_cycles_per_m");
    if (p.n_max_cycles_per_m * dx >= 0.5)
      table.fail("road_dx_m", "too coarse for n_max_cycles_per_m (needs dx < 1 / (2 n_max))");
    const auto seed = static_cast<std::uint64_t>(table.integer_or("seed", 1, 0, INT64_MAX));
    const std::string method = table.choice_or("road_method", {"harmonic", "filtered_noise"}, "harmonic");
    profile = method == "harmonic" ? iso8608_harmonic(p, x_start, length, dx, seed)
                                   : iso8608_filtered_noise(p, x_start, length, dx, seed);
    description = "ISO 8608 class " + road_class + " (" + method + ", seed " + std::to_string(seed) + ")";
    spectrum = RoadSpectrum{p, method == "filtered_noise", dx, 0.0};
  } else if (road == "long_slope") {
    const double height = table.positive_or("bump_height_m", 0.12);
    const double wavelength = table.positive_or("bump_length_m", 4.0);
    const double start = table.number_or("bump_start_m", 20.0);
    profile = long_slope(height, wavelength, start, x_start, length, dx);
    description = "long slope " + format(height) + " m x " + format(wavelength) + " m";
  } else if (road == "csv") {
    const std::string file = table.string("road_file");
    const std::filesystem::path path = road_file_path(table, document);
    // The measured profile on the scenario's grid: held at its first height before it
    // starts (then blended in from zero like every profile), and it must reach the end.
    const RoadProfile measured = read_road_csv(path, dx);
    const double needed_end = x_start + length - 20.0;
    if (measured.x_end_m() < needed_end)
      table.fail("road_file", "the profile ends at x = " + format(measured.x_end_m()) +
                                  " m; the run needs it to x = " + format(needed_end) + " m");
    profile.x_start_m = x_start;
    profile.dx_m = dx;
    const auto samples = static_cast<std::size_t>(std::ceil(length / dx)) + 1;
    for (std::size_t k = 0; k < samples; ++k) {
      const auto at = measured.at(x_start + k * dx);
      profile.z_left_m.push_back(at.z_left_m);
      profile.z_right_m.push_back(at.z_right_m);
    }
    description = "measured profile " + file;
  } else if (road == "opencrg") {
    profile = read_opencrg_road(table, document, truck, x_start, length, dx, description);
  } else {
    profile.x_start_m = x_start;
    profile.dx_m = length;
    profile.z_left_m.assign(2, 0.0);
    profile.z_right_m.assign(2, 0.0);
  }
  if (road != "flat") {
    const double envelope = table.non_negative_or("tyre_envelope_m", 0.0);
    if (envelope > 0.0) apply_tyre_envelope(profile, envelope);
    if (spectrum) spectrum->tyre_envelope_m = envelope;
    blend_in(profile, kLeadIn_m);
  }
  s.road = std::make_shared<const RoadProfile>(std::move(profile));
  description += ", " + format(s.speed_mps * 3.6) + " km/h, " + format(s.duration_s) + " s, " +
                 s.load_case;
  if (s.payload_offset_m != 0.0) description += " (offset " + format(s.payload_offset_m) + " m)";
  table.finish();
  return s;
}

PaperResult read_paper_result(TableReader table) {
  PaperResult r;
  r.scenario = table.string("scenario");
  r.controller = table.string("controller");
  r.baseline = table.string_or("baseline", "passive");
  r.metric = table.string("metric");
  r.improvement_pct = table.number("improvement_pct");
  bool known = false;
  for (const char* key : kMetricKeys) known = known || r.metric == key;
  if (!known) table.fail("metric", "not a metric key");
  table.finish();
  return r;
}

std::vector<std::string> string_list(TableReader& table, const std::string& key) {
  table.skip(key);
  std::vector<std::string> names;
  const auto* array = table.has(key) ? table.node(key)->as_array() : nullptr;
  if (!array) table.fail(key, "expected a list of names");
  for (const auto& item : *array) {
    if (!item.is_string()) table.fail(key, "expected a list of names (strings)");
    names.push_back(*item.value<std::string>());
  }
  return names;
}

// The tables to read, in the order the study lists them (all of them, in key order with
// "passive" first, when it lists none): the baseline leads every report.
std::vector<std::string> ordered(TableReader& tables, const std::vector<std::string>& order,
                                 const std::string& order_key, const std::string& origin) {
  if (!order.empty()) {
    for (const auto& name : order) {
      if (!tables.has(name))
        throw InputError(origin + ": " + order_key + ": '" + echoed(name) + "' has no [" +
                         echoed(tables.key_path(name)) + "] table");
    }
    for (const auto& name : tables.keys()) tables.skip(name);  // defined but not run
    return order;
  }
  std::vector<std::string> names = tables.keys();
  std::stable_partition(names.begin(), names.end(), [](const std::string& n) { return n == "passive"; });
  return names;
}

// A paper figure must name a scenario and controllers the study defines; one whose
// scenario or controllers are not run this time (a --set selection) is left out.
bool paper_result_runs(const PaperResult& p, const Study& study, const std::vector<std::string>& scenarios,
                       const std::vector<std::string>& controllers) {
  auto defined = [](const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  if (!defined(scenarios, p.scenario))
    throw InputError("paper_result: scenario '" + p.scenario + "' is not defined by the study");
  for (const auto* name : {&p.controller, &p.baseline}) {
    if (!defined(controllers, *name))
      throw InputError("paper_result: controller '" + *name + "' is not defined by the study");
  }
  bool runs = false;
  for (std::size_t s = 0; s < study.scenarios.size(); ++s)
    runs = runs || study.scenarios[s].name == p.scenario || study.scenario_info[s].group == p.scenario;
  for (const auto* name : {&p.controller, &p.baseline}) {
    bool found = false;
    for (const auto& c : study.controllers) found = found || c.name == *name;
    runs = runs && found;
  }
  return runs;
}

// A member read into a scenario, with its info; errors name the member.
void read_member(const StudyDocument& document, const ScenarioMember& member, const TruckParams& truck,
                 ScenarioList& out, LoadTally& tally) {
  std::string description;
  std::optional<RoadSpectrum> spectrum;
  try {
    out.scenarios.push_back(read_scenario(TableReader(document, member.table, member.path), member.name, truck,
                                          document, description, spectrum, tally));
  } catch (const InputError& error) {
    if (member.group == member.name) throw;  // a hand-written scenario
    throw InputError(std::string(error.what()) + " (in member " + member.name + " of [scenario_set." + member.group +
                     "])");
  }
  ScenarioInfo info;
  info.group = member.group;
  info.weight = member.weight;
  info.identity = scenario_table_text(member.table, true);
  info.road = scenario_table_text(member.table, false);
  const auto* road = member.table.get_as<std::string>("road");
  info.random_road = !road || road->get() == "iso8608";
  out.descriptions.push_back(description);
  out.info.push_back(std::move(info));
  out.road_spectra.push_back(spectrum);
}

void check_unique_names(const StudyDocument& document, const ScenarioList& list, const std::string& key) {
  std::set<std::string> names;
  for (const auto& s : list.scenarios) {
    if (!names.insert(s.name).second)
      throw InputError(document.origin(key) + ": " + key + ": the scenario '" + echoed(s.name) +
                       "' comes twice (from two sets or entries)");
  }
}

// The members of `entry`, refused before any is read when they would take the study past
// its budget of scenarios.
std::vector<ScenarioMember> budgeted_members(const StudyDocument& document, const std::string& entry,
                                             std::size_t so_far, const std::string& key, const RunBudget& budget) {
  std::vector<ScenarioMember> members = expand_scenario_entry(document, entry);
  check_within_budget(document.origin(key) + ": " + key + " (at '" + echoed(entry) + "')",
                      static_cast<double>(so_far + members.size()), budget.max_scenarios(), "scenarios", budget);
  return members;
}

// Reads the members of one entry. The first member's road, times the members, is the
// estimate of the entry's roads: checked before the second is sampled, so a set of
// 20 000 members is refused after one road, not after 2 GB of them.
void read_members(const StudyDocument& document, const std::vector<ScenarioMember>& members, const TruckParams& truck,
                  ScenarioList& out, LoadTally& tally, const std::string& key) {
  for (std::size_t k = 0; k < members.size(); ++k) {
    const double before = tally.road_bytes;
    read_member(document, members[k], truck, out, tally);
    if (k == 0 && members.size() > 1)
      check_within_budget(document.origin(key) + ": " + key + " (at '" + echoed(members[0].group) + "', " +
                              std::to_string(members.size()) + " members like its first)",
                          before + (tally.road_bytes - before) * static_cast<double>(members.size()),
                          tally.budget.max_road_bytes(), "bytes of roads", tally.budget);
  }
}

// The scenarios the study runs: its [study] scenarios list (or every scenario and set),
// each set expanded into its members.

ScenarioList read_scenario_entries(const StudyDocument& document, TableReader& root,
                                   const std::vector<std::string>& order, const TruckParams& truck,
                                   LoadTally& tally) {
  std::vector<std::string> names = order;
  if (names.empty()) {
    for (const char* section : {"scenario", "scenario_set"}) {
      if (!root.has(section)) continue;
      const auto section_names = root.table(section).keys();
      names.insert(names.end(), section_names.begin(), section_names.end());
    }
    std::stable_partition(names.begin(), names.end(), [&](const std::string& n) {
      return root.table("scenario").has(n);
    });
  }
  // Every set is checked, run or not: a bad one is an error where it is written.
  if (root.has("scenario_set")) {
    for (const auto& name : root.table("scenario_set").keys()) (void)expand_scenario_entry(document, name);
  }
  // A name listed twice, or past the budget, is refused before anything is expanded:
  // a list of one name 2 000 000 times must not become 2 000 000 roads.
  const std::string origin = document.origin("study.scenarios");
  check_within_budget(origin + ": study.scenarios", static_cast<double>(names.size()), tally.budget.max_scenarios(),
                      "scenarios", tally.budget);
  std::set<std::string> listed;
  for (const auto& name : names) {
    if (!listed.insert(name).second)
      throw InputError(origin + ": study.scenarios: '" + echoed(name) + "' is listed twice");
    const bool defined = (root.has("scenario") && root.table("scenario").has(name)) ||
                         (root.has("scenario_set") && root.table("scenario_set").has(name));
    if (!defined)
      throw InputError(origin + ": study.scenarios: '" + echoed(name) + "' has no [scenario." + echoed(name) +
                       "] or [scenario_set." + echoed(name) + "] table");
    // A scenario's or set's name names its folder (simulate --timeseries).
    if (!is_plain_name(name))
      throw InputError(document.origin(root.has("scenario") && root.table("scenario").has(name) ? "scenario." + name
                                                                                               : "scenario_set." + name) +
                       ": '" + echoed(name) + "': the name of a scenario or set must be " + kPlainNameRule);
  }
  ScenarioList list;
  for (const auto& name : names)
    read_members(document, budgeted_members(document, name, list.scenarios.size(), "study.scenarios", tally.budget),
                 truck, list, tally, "study.scenarios");
  check_unique_names(document, list, "study.scenarios");
  return list;
}

// [validation] seeds: "a..b" or a list of road seeds (integers >= 0), at most 10 000.
std::vector<std::int64_t> validation_seeds(TableReader& table) {
  table.skip("seeds");
  std::vector<std::int64_t> seeds;
  const toml::node* node = table.node("seeds");
  if (const auto* text = node->as_string()) {
    const std::optional<IntegerRange> range = integer_range(text->get());
    if (!range || range->first < 0) table.fail("seeds", "expected a range of road seeds \"a..b\" or a list of them");
    if (range->last < range->first) table.fail("seeds", "a range with no members (a..b needs a <= b)");
    if (range->count() > 10000) table.fail("seeds", "more than 10000 validation seeds");
    for (long long v = range->first; v <= range->last; ++v) seeds.push_back(v);
  } else if (const auto* array = node->as_array(); array && !array->empty()) {
    for (const auto& item : *array) {
      const auto* i = item.as_integer();
      if (!i || i->get() < 0) table.fail("seeds", "expected a list of road seeds (integers >= 0)");
      seeds.push_back(i->get());
    }
  } else {
    table.fail("seeds", "expected a range of road seeds \"a..b\" or a non-empty list of them");
  }
  return seeds;
}

// The held-out validation scenarios: given, or the training scenarios on random roads
// again on other seeds. Scenarios on deterministic roads (the long slope) have no other
// realization: they join as they are, so every objective term has its scenarios.
ScenarioList read_validation(const StudyDocument& document, TableReader table, Study& study, LoadTally& tally) {
  ScenarioList list;
  const bool has_seeds = table.has("seeds"), has_scenarios = table.has("scenarios");
  if (has_seeds == has_scenarios)
    table.fail_table("give either seeds = \"a..b\" (the training scenarios on other roads) or scenarios = [...]");
  std::vector<ScenarioMember> training;
  // The training members again, as tables (the expansion is deterministic).
  std::vector<std::string> entries;
  for (const auto& info : study.scenario_info) {
    if (entries.empty() || entries.back() != info.group) entries.push_back(info.group);
  }
  for (const auto& entry : entries) {
    for (auto& member : expand_scenario_entry(document, entry)) training.push_back(std::move(member));
  }
  if (has_seeds) {
    const std::vector<std::int64_t> seeds = validation_seeds(table);
    // One group of validation roads per distinct training scenario (up to its seed).
    std::vector<std::string> done;
    for (std::size_t k = 0; k < training.size(); ++k) {
      const ScenarioInfo& info = study.scenario_info[k];
      if (std::find(done.begin(), done.end(), info.identity) != done.end()) continue;
      done.push_back(info.identity);
      if (!info.random_road) {
        read_member(document, training[k], study.truck, list, tally);
        continue;
      }
      check_within_budget(document.origin("validation.seeds") + ": validation.seeds",
                          static_cast<double>(list.scenarios.size() + seeds.size()), tally.budget.max_scenarios(),
                          "scenarios", tally.budget);
      double group_weight = 0.0;
      for (const auto& other : study.scenario_info) {
        if (other.identity == info.identity) group_weight += other.weight;
      }
      const double before = tally.road_bytes;
      for (std::size_t i = 0; i < seeds.size(); ++i) {
        const auto seed = seeds[i];
        if (i == 1)  // the first road sampled: the estimate of all of them
          check_within_budget(document.origin("validation.seeds") + ": validation.seeds (" +
                                  std::to_string(seeds.size()) + " roads like the first)",
                              before + (tally.road_bytes - before) * static_cast<double>(seeds.size()),
                              tally.budget.max_road_bytes(), "bytes of roads", tally.budget);
        ScenarioMember m = training[k];
        m.table.insert_or_assign("seed", seed);
        m.weight = group_weight / static_cast<double>(seeds.size());
        const auto at = m.name.find("/seed=");
        const std::string tag = "/seed=" + std::to_string(seed);
        if (at == std::string::npos) {
          m.name += tag;
        } else {
          const auto end = m.name.find('/', at + 1);
          m.name = m.name.substr(0, at) + tag + (end == std::string::npos ? "" : m.name.substr(end));
        }
        m.name = "validation:" + m.name;
        read_member(document, m, study.truck, list, tally);
      }
    }
  } else {
    std::vector<std::string> names;
    table.skip("scenarios");
    const auto* array = table.node("scenarios")->as_array();
    if (!array || array->empty()) table.fail("scenarios", "expected a non-empty list of scenario or set names");
    for (const auto& item : *array) {
      if (!item.is_string()) table.fail("scenarios", "expected a list of scenario or set names (strings)");
      names.push_back(*item.value<std::string>());
    }
    TableReader root = TableReader::root(document);
    for (const auto& name : names) {
      const bool defined = (root.has("scenario") && root.table("scenario").has(name)) ||
                           (root.has("scenario_set") && root.table("scenario_set").has(name));
      if (!defined)
        table.fail("scenarios", "'" + echoed(name) + "' has no [scenario." + echoed(name) + "] or [scenario_set." +
                                    echoed(name) + "] table");
      read_members(document, budgeted_members(document, name, list.scenarios.size(), "validation.scenarios",
                                              tally.budget),
                   study.truck, list, tally, "validation.scenarios");
    }
    // Deterministic training roads join as they are (see above).
    for (std::size_t k = 0; k < training.size(); ++k) {
      const ScenarioInfo& info = study.scenario_info[k];
      if (info.random_road) continue;
      bool present = false;
      for (const auto& v : list.info) present = present || v.identity == info.identity;
      if (!present) read_member(document, training[k], study.truck, list, tally);
    }
  }
  table.finish();
  check_unique_names(document, list, "validation");
  // A name shared with training must be the same scenario (a deterministic road).
  for (std::size_t v = 0; v < list.scenarios.size(); ++v) {
    for (std::size_t k = 0; k < study.scenarios.size(); ++k) {
      if (list.scenarios[v].name == study.scenarios[k].name && list.info[v].road != study.scenario_info[k].road)
        throw InputError("validation: the scenario '" + list.scenarios[v].name +
                         "' is also a training scenario, with other values; name it apart");
    }
  }
  // Warnings: validation roads that the training already drives, and training scenarios
  // on random roads with no validation road of their kind.
  for (std::size_t v = 0; v < list.info.size(); ++v) {
    if (!list.info[v].random_road) continue;
    for (std::size_t k = 0; k < study.scenario_info.size(); ++k) {
      if (list.info[v].road == study.scenario_info[k].road)
        study.warnings.push_back("validation scenario " + list.scenarios[v].name + " drives the same road as training "
                                 "scenario " + study.scenarios[k].name + ": it is not held out");
    }
  }
  for (std::size_t k = 0; k < study.scenario_info.size(); ++k) {
    if (!study.scenario_info[k].random_road) continue;
    bool matched = false;
    for (const auto& v : list.info) matched = matched || v.identity == study.scenario_info[k].identity;
    if (!matched)
      study.warnings.push_back("training scenario " + study.scenarios[k].name +
                               " has no validation scenario of its kind (the same table up to its seed)");
  }
  return list;
}

}  // namespace

const ControllerParams* passive_controller(const Study& study) {
  for (const auto& c : study.controllers) {
    if (c.name == "passive") return &c;
  }
  for (const auto& c : study.controllers) {
    if (c.law == ControlLaw::passive) return &c;
  }
  return nullptr;
}

std::vector<int> select_scenarios(const std::vector<std::string>& names, const std::vector<Scenario>& scenarios,
                                  const std::vector<ScenarioInfo>& info, const std::string& key) {
  std::vector<int> indices;
  for (const auto& name : names) {
    bool found = false;
    for (std::size_t s = 0; s < scenarios.size(); ++s) {
      if (scenarios[s].name == name || info[s].group == name) {
        found = true;
        if (std::find(indices.begin(), indices.end(), static_cast<int>(s)) != indices.end())
          throw InputError(key + ": '" + name + "' is listed twice (or is a member of a set listed too)");
        indices.push_back(static_cast<int>(s));
      }
    }
    if (!found) throw InputError(key + ": '" + name + "' is not a scenario or set of the study");
  }
  return indices;
}

Study load_study(const StudyDocument& document, const RunBudget& budget) {
  Study study;
  LoadTally tally{budget};
  study.truck = read_truck(document);
  TableReader root = TableReader::root(document);
  for (const char* section : {"truck", "strut", "design", "objective", "constraint", "optimize", "pareto", "scenario",
                              "scenario_set", "validation", "uncertain", "sensitivity", "uncertainty"})
    root.skip(section);
  std::vector<std::string> controller_order, scenario_order;
  if (auto info = root.optional_table("study")) {
    study.name = info->string_or("name", "");
    // The name becomes the default output folder: it must not lead out of it.
    if (info->has("name") && !is_plain_name(study.name)) info->fail("name", std::string("must be ") + kPlainNameRule);
    (void)info->string_or("description", "");  // for people; a string all the same
    if (info->has("controllers")) controller_order = string_list(*info, "controllers");
    if (info->has("scenarios")) scenario_order = string_list(*info, "scenarios");
    if (info->has("controllers") && controller_order.empty())
      info->fail("controllers", "an empty list: name at least one controller, or leave the key out to run them all");
    if (info->has("scenarios") && scenario_order.empty())
      info->fail("scenarios", "an empty list: name at least one scenario or set, or leave the key out to run them all");
    info->finish();
  }
  if (auto controllers = root.optional_table("controller")) {
    for (const auto& name :
         ordered(*controllers, controller_order, "study.controllers", document.origin("study.controllers"))) {
      // A controller's name names its files (simulate --timeseries).
      if (!is_plain_name(name)) controllers->table(name).fail_table(std::string("the name must be ") + kPlainNameRule);
      study.controllers.push_back(read_controller(controllers->table(name), name));
    }
    controllers->finish();
  }
  {
    ScenarioList list = read_scenario_entries(document, root, scenario_order, study.truck, tally);
    study.scenarios = std::move(list.scenarios);
    study.scenario_descriptions = std::move(list.descriptions);
    study.scenario_info = std::move(list.info);
    study.road_spectra = std::move(list.road_spectra);
  }
  if (auto validation = root.optional_table("validation"))
    study.validation = read_validation(document, *validation, study, tally);
  root.skip("paper_result");
  if (const auto* results = document.root().get("paper_result")) {
    const auto* array = results->as_array();
    if (!array) root.fail("paper_result", "expected an array of tables ([[paper_result]])");
    for (std::size_t k = 0; k < array->size(); ++k) {
      const auto* table = array->get(k)->as_table();
      if (!table) root.fail("paper_result", "expected an array of tables ([[paper_result]])");
      study.paper_results.push_back(read_paper_result(
          TableReader(document, *table, "paper_result[" + std::to_string(k) + "]")));
    }
  }
  std::vector<PaperResult> running;
  auto defined_scenarios = root.has("scenario") ? root.table("scenario").keys() : std::vector<std::string>{};
  if (root.has("scenario_set")) {
    for (const auto& name : root.table("scenario_set").keys()) defined_scenarios.push_back(name);
  }
  const auto defined_controllers = root.has("controller") ? root.table("controller").keys() : std::vector<std::string>{};
  for (const auto& p : study.paper_results) {
    if (paper_result_runs(p, study, defined_scenarios, defined_controllers)) running.push_back(p);
  }
  study.paper_results = std::move(running);
  root.finish();
  return study;
}

StudyDocument study_document(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  StudyDocument document = StudyDocument::embedded_reference_truck();
  if (!path.empty()) {
    StudyDocument file = StudyDocument::from_file(path);
    file.merge_under(document);
    document = std::move(file);
  }
  for (const auto& assignment : overrides) document.apply_override(assignment);
  return document;
}

Study load_study(const std::filesystem::path& path, const std::vector<std::string>& overrides,
                 const RunBudget& budget) {
  Study study = load_study(study_document(path, overrides), budget);
  if (study.name.empty()) study.name = path.empty() ? "reference_truck" : plain_name(path.stem().string());
  return study;
}

}  // namespace hydroride::studies
