// The parameter tables (core/include/hydroride/parameter_tables.hpp) and every consumer of
// them. Each test walks the tables and gives every field a value of its own (distinct from
// its default and from every other field's), so a consumer that drops a field, or swaps
// two, fails naming the key: the TOML loader reading the fitted-strut writer's output and
// a file written from the tables, the MPI codec, the design keys, --set, the validation
// and `hydroride params`.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <set>
#include <sstream>
#include <string>

#include "hydroride/cluster/codec.hpp"
#include "hydroride/design_space.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/fit/damper_fit_output.hpp"
#include "hydroride/parameter_tables.hpp"
#include "hydroride/studies/study.hpp"
#include "hydroride/studies/study_document.hpp"
#include "hydroride/studies/truck_loader.hpp"

using namespace hydroride;
using Catch::Contains;

namespace {

// A value for field `index` of a table, inside its bounds and away from `base`; `salt`
// gives a second, different set of values. Reals: a distinct relative step (or a distinct
// positive number when the default is 0 or a sentinel).
double distinct_real(double base, int index, int salt) {
  const double step = (index + 1 + 64 * salt) / 2048.0;
  if (base > 0.0) return base * (1.0 + step);
  return step * 1000.0 + 0.125;  // a zero or sentinel default: a positive value of its own
}

// Every field of `s` that applies to `kind` set to its distinct value; choices to a
// non-default name (`type` excepted: the kind decides it). Returns the reals' values.
template <class S>
std::vector<double> make_distinct(std::span<const Param<S>> table, S& s, unsigned kind, int salt) {
  std::vector<double> reals;
  int index = 0;
  for (const Param<S>& p : table) {
    ++index;
    if (!p.applies_to(kind)) continue;
    switch (p.type) {
      case ParamType::real: {
        const double v = distinct_real(p.real_of(s), index, salt);
        INFO(p.key << " = " << v);
        REQUIRE(p.bounds.contains(v));
        p.real_of(s) = v;
        reals.push_back(v);
        break;
      }
      case ParamType::count:
        s.*p.count += 1 + (index + salt) % 3;
        REQUIRE(p.bounds.contains(s.*p.count));
        break;
      case ParamType::choice:
        if (p.key != "type") p.set_choice(s, (p.get_choice(s) + 1 + salt) % static_cast<int>(p.choices.size()));
        break;
      case ParamType::preset:
        break;
    }
  }
  return reals;
}

// Every field of `table` that applies to `kind` equal in `a` and `b`, bit for bit.
template <class S>
void require_same(std::span<const Param<S>> table, const S& a, const S& b, unsigned kind, const std::string& where) {
  for (const Param<S>& p : table) {
    if (!p.applies_to(kind)) continue;
    INFO(where << "." << p.key);
    switch (p.type) {
      case ParamType::real:
        CHECK(std::bit_cast<std::uint64_t>(p.real_of(a)) == std::bit_cast<std::uint64_t>(p.real_of(b)));
        break;
      case ParamType::count: CHECK(a.*p.count == b.*p.count); break;
      case ParamType::choice: CHECK(p.get_choice(a) == p.get_choice(b)); break;
      case ParamType::preset: break;
    }
  }
}

// A table as TOML lines, written from the table itself (the truck, axle, load case and
// controller have no writer of their own; the strut's is the fitted-strut writer's).
template <class S>
std::string toml_lines(std::span<const Param<S>> table, const S& s) {
  std::string out;
  for (const Param<S>& p : table) {
    if (p.type == ParamType::preset) continue;
    const std::string value = value_text(p, s);
    out += std::string(p.key) + " = " + (p.type == ParamType::choice ? "\"" + value + "\"" : value) + "\n";
  }
  return out;
}

// A truck and controller with every parameter away from its default and from each other:
// a gas front strut, a linear rear strut, two load cases.
struct Distinct {
  TruckParams truck;
  ControllerParams controller;
  std::vector<double> reals;
};

Distinct distinct_candidate(int salt) {
  Distinct d;
  d.truck = studies::read_truck(studies::StudyDocument::embedded_reference_truck());
  TruckParams& t = d.truck;
  const auto add = [&d](std::vector<double> values) { d.reals.insert(d.reals.end(), values.begin(), values.end()); };
  add(make_distinct(truck_parameters(), t, kAnyKind, salt));
  add(make_distinct(axle_parameters(), t.front, kAnyKind, salt));
  add(make_distinct(axle_parameters(), t.rear, kAnyKind, salt + 5));
  for (std::size_t k = 0; k < t.load_cases.size(); ++k)
    add(make_distinct(load_case_parameters(), t.load_cases[k], kAnyKind, salt + 10 + static_cast<int>(k)));
  add(make_distinct(strut_parameters(), t.strut_front, kGasStrut, salt));
  t.strut_rear.type = StrutType::linear;
  t.strut_rear.spring_stiffness_Npm = 2.0e6;
  t.strut_rear.damping_Nspm = 1.0e5;
  add(make_distinct(strut_parameters(), t.strut_rear, kLinearStrut, salt + 20));
  d.controller.name = "tuned";
  add(make_distinct(controller_parameters(), d.controller, kAnyKind, salt));
  return d;
}

std::string truck_toml(const Distinct& d) {
  const TruckParams& t = d.truck;
  std::string text = "[truck]\n" + toml_lines(truck_parameters(), t);
  text += "[truck.front]\n" + toml_lines(axle_parameters(), t.front);
  text += "[truck.rear]\n" + toml_lines(axle_parameters(), t.rear);
  for (const LoadCase& l : t.load_cases) text += "[truck.load_case." + l.name + "]\n" + toml_lines(load_case_parameters(), l);
  text += "[strut.front]\n" + optimize::strut_toml(t.strut_front);
  text += "[strut.rear]\n" + optimize::strut_toml(t.strut_rear);
  text += "[controller.tuned]\n" + toml_lines(controller_parameters(), d.controller);
  return text;
}

// Every table of `a` and `b` equal.
void require_same_candidate(const TruckParams& a, const ControllerParams& ca, const TruckParams& b,
                            const ControllerParams& cb, unsigned rear_kind = kLinearStrut) {
  require_same(truck_parameters(), a, b, kAnyKind, "truck");
  require_same(axle_parameters(), a.front, b.front, kAnyKind, "truck.front");
  require_same(axle_parameters(), a.rear, b.rear, kAnyKind, "truck.rear");
  REQUIRE(a.load_cases.size() == b.load_cases.size());
  for (std::size_t k = 0; k < a.load_cases.size(); ++k)
    require_same(load_case_parameters(), a.load_cases[k], b.load_cases[k], kAnyKind, "load_case." + a.load_cases[k].name);
  require_same(strut_parameters(), a.strut_front, b.strut_front, kAnyKind, "strut.front");
  require_same(strut_parameters(), a.strut_rear, b.strut_rear, rear_kind, "strut.rear");
  require_same(controller_parameters(), ca, cb, kAnyKind, "controller");
}

studies::Study load(const std::string& text, const std::vector<std::string>& overrides = {}) {
  auto document = studies::StudyDocument::from_string(text, "distinct.toml");
  for (const auto& o : overrides) document.apply_override(o);
  return studies::load_study(document);
}

// The one-line error of loading `text` with `assignment`, or "(no error)".
std::string error_of(const std::string& text, const std::string& assignment) {
  try {
    load(text, {assignment});
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

const ControllerParams& tuned(const studies::Study& study) {
  for (const auto& c : study.controllers) {
    if (c.name == "tuned") return c;
  }
  FAIL("no controller tuned");
  return study.controllers.front();
}

// Calls f(prefix, table, struct) for every table of a candidate, with the key prefix of
// its design and --set keys.
template <class F>
void for_each_table(TruckParams& t, ControllerParams& c, F&& f) {
  f("truck.", truck_parameters(), t, kAnyKind);
  f("truck.front.", axle_parameters(), t.front, kAnyKind);
  f("truck.rear.", axle_parameters(), t.rear, kAnyKind);
  for (LoadCase& l : t.load_cases) f("truck.load_case." + l.name + ".", load_case_parameters(), l, kAnyKind);
  f("strut.front.", strut_parameters(), t.strut_front, strut_kind(t.strut_front));
  f("strut.rear.", strut_parameters(), t.strut_rear, strut_kind(t.strut_rear));
  f("controller." + c.name + ".", controller_parameters(), c, kAnyKind);
}

}  // namespace

TEST_CASE("the test's values are distinct: a dropped or swapped field cannot go unseen") {
  const Distinct d = distinct_candidate(0);
  const std::set<double> unique(d.reals.begin(), d.reals.end());
  CHECK(unique.size() == d.reals.size());
  const Distinct other = distinct_candidate(1);
  for (std::size_t k = 0; k < d.reals.size(); ++k) CHECK(d.reals[k] != other.reals[k]);
}

TEST_CASE("every real parameter is its own member: no two entries share one") {
  TruckParams t;
  ControllerParams c;
  std::set<const void*> members;
  std::size_t reals = 0;
  for_each_table(t, c, [&](const std::string&, auto table, auto& s, unsigned) {
    for (const auto& p : table) {
      if (p.type != ParamType::real) continue;
      ++reals;
      members.insert(&p.real_of(s));
    }
  });
  CHECK(members.size() == reals);
}

TEST_CASE("the TOML loader reads back every field the writers write, bit for bit") {
  const Distinct d = distinct_candidate(0);
  const studies::Study study = load(truck_toml(d));
  require_same_candidate(d.truck, d.controller, study.truck, tuned(study));
}

TEST_CASE("the MPI codec carries every field of every table, bit for bit") {
  Distinct d = distinct_candidate(0);
  Candidate c{d.truck, d.controller};
  cluster::ByteWriter out;
  cluster::encode(out, c);
  cluster::ByteReader in(out.bytes());
  const Candidate back = cluster::decode_candidate(in);
  // The codec knows no kinds: the rear (linear) strut's gas fields travel too.
  require_same_candidate(c.truck, c.controller, back.truck, back.controller, kAnyKind);
  CHECK(back.controller.name == "tuned");
  CHECK(back.truck.load_cases.back().name == c.truck.load_cases.back().name);
}

TEST_CASE("every real parameter is a design key naming exactly its field; counts and choices are not") {
  Distinct d = distinct_candidate(0);
  Candidate c{d.truck, d.controller};
  int keys = 0;
  for_each_table(c.truck, c.controller, [&](const std::string& prefix, auto table, auto& s, unsigned) {
    for (const auto& p : table) {
      const std::string key = prefix + std::string(p.key);
      INFO(key);
      if (p.type == ParamType::real) {
        CHECK(candidate_value(c, key) == &p.real_of(s));
        ++keys;
      } else {
        CHECK(candidate_value(c, key) == nullptr);
      }
    }
  });
  CHECK(keys > 60);
}

TEST_CASE("a --set of any field reaches that field through the loader, and only it") {
  const Distinct base = distinct_candidate(0);
  const Distinct wanted = distinct_candidate(1);
  const std::string text = truck_toml(base);
  TruckParams want_truck = wanted.truck;
  ControllerParams want_controller = wanted.controller;
  int keys = 0;
  for_each_table(want_truck, want_controller, [&](const std::string& prefix, auto table, auto& s, unsigned kind) {
    for (const auto& p : table) {
      if (!p.applies_to(kind) || p.type == ParamType::preset || p.key == "type") continue;
      const std::string value = value_text(p, s);
      const std::string key = prefix + std::string(p.key);
      INFO("--set " << key << "=" << value);
      const studies::Study study = load(text, {key + "=" + value});
      // The loaded candidate is the base with this one field changed.
      TruckParams expect_truck = base.truck;
      ControllerParams expect_controller = base.controller;
      for_each_table(expect_truck, expect_controller, [&](const std::string& other_prefix, auto other_table, auto& e, unsigned) {
        if (other_prefix != prefix) return;
        for (const auto& q : other_table) {
          if (q.key != p.key) continue;
          if (q.type == ParamType::real) q.real_of(e) = std::stod(value);
          if (q.type == ParamType::count) e.*q.count = std::stoi(value);
          if (q.type == ParamType::choice)
            for (std::size_t k = 0; k < q.choices.size(); ++k)
              if (q.choices[k] == value) q.set_choice(e, static_cast<int>(k));
        }
      });
      require_same_candidate(expect_truck, expect_controller, study.truck, tuned(study));
      ++keys;
    }
  });
  CHECK(keys > 60);
}

TEST_CASE("validation walks every bound: a value just outside names its key, in the core and in a file") {
  const Distinct d = distinct_candidate(0);
  const std::string text = truck_toml(d);
  int checked = 0;
  for (const StrutParams& strut : {d.truck.strut_front, d.truck.strut_rear}) {
    const unsigned kind = strut_kind(strut);
    const std::string prefix = kind == kGasStrut ? "strut.front." : "strut.rear.";
    REQUIRE_FALSE(strut_parameter_problem(strut));
    for (const auto& p : strut_parameters()) {
      if (!p.applies_to(kind) || (p.type != ParamType::real && p.type != ParamType::count)) continue;
      const double bad = std::isfinite(p.bounds.lo) ? p.bounds.lo - 1.0 : p.bounds.hi + 1.0;
      StrutParams broken = strut;
      if (p.type == ParamType::real) p.real_of(broken) = bad;
      else broken.*p.count = static_cast<int>(bad);
      INFO(prefix << p.key << " = " << bad);
      const ParamProblem problem = strut_parameter_problem(broken);
      CHECK(problem.key == p.key);
      CHECK(problem.expectation == p.expectation());
      const StrutModel model(broken, 1.0e6, 293.15);
      CHECK_FALSE(model.feasible());
      CHECK_THAT(model.reason(), Contains(std::string(p.key)));
      std::ostringstream value;
      value << bad;
      const std::string key = prefix + std::string(p.key);
      CHECK_THAT(error_of(text, key + "=" + value.str()),
                 Contains("--set: " + key + " = " + value.str() + ": ") &&
                     Contains(p.type == ParamType::count ? "must be an integer within [0, 64]" : p.expectation()));
      ++checked;
    }
  }
  CHECK(checked > 30);
  // The other tables' bounds, through the file.
  for (const auto& p : load_case_parameters()) {
    const std::string key = "truck.load_case.loaded." + std::string(p.key);
    INFO(key);
    CHECK(error_of(text, key + "=-1") == "--set: " + key + " = -1: " + p.expectation());
  }
  for (const auto& p : controller_parameters()) {
    if (p.type != ParamType::real) continue;
    const std::string key = "controller.tuned." + std::string(p.key);
    INFO(key);
    CHECK(error_of(text, key + "=-1") == "--set: " + key + " = -1: " + p.expectation());
    ControllerParams c;
    p.real_of(c) = -2.0;  // a sentinel default passes only as itself
    CHECK(table_problem(controller_parameters(), c).key == p.key);
  }
}

TEST_CASE("a key of the other strut kind is named, whichever kind the strut is") {
  const Distinct d = distinct_candidate(0);
  const std::string text = truck_toml(d);
  CHECK_THROWS_WITH(load(text, {"strut.rear.precharge_Pa=3e6"}),
                    Contains("strut.rear.precharge_Pa = 3000000: applies only to type = \"hydropneumatic\""));
  CHECK_THROWS_WITH(load(text, {"strut.front.damping_Nspm=3e4"}),
                    Contains("strut.front.damping_Nspm = 30000: unknown key for a hydropneumatic strut"));
}

TEST_CASE("hydroride params lists every key of every table with its unit") {
  const std::string reference = parameter_reference();
  TruckParams t;
  ControllerParams c;
  for_each_table(t, c, [&](const std::string&, auto table, auto&, unsigned) {
    for (const auto& p : table) {
      INFO(p.key);
      CHECK_THAT(reference, Contains("  " + std::string(p.key) + " ") && Contains("[" + std::string(p.unit) + "]"));
      CHECK_FALSE(p.meaning.empty());
    }
  });
}

TEST_CASE("hydroride params prints the reference and exits 0") {
  const std::string command = std::string("\"") + HYDRORIDE_BINARY + "\" params";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  REQUIRE(pipe);
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0;) output.append(buffer, n);
  const int status = pclose(pipe.release());
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(output == parameter_reference());
}
