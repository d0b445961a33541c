// The NLopt wiring on closed-form problems: a quadratic bowl with a known minimum, and
// the same bowl cut by a linear constraint (minimum on the constraint, known), found by
// every global algorithm with its polish; exceptions and stops inside callbacks; and
// searches that repeat exactly, alone or running beside each other.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <thread>

#include "hydroride/optimize/common/search.hpp"

namespace {

using namespace hydroride::optimize;

// f(u) = sum (u_i - c_i)^2, optionally with g(u) = u_0 + u_1 - limit <= 0.
class Bowl final : public PointSource {
 public:
  Bowl(std::vector<double> centre, bool constrained, double limit = 0.8)
      : centre_(std::move(centre)), constrained_(constrained), limit_(limit) {}

  Score evaluate(const std::vector<double>& u, const std::string&, const std::string&) override {
    ++calls;
    points.push_back(u);
    if (throw_at > 0 && calls == throw_at) throw std::runtime_error("the simulator broke at call " + std::to_string(calls));
    Score s;
    s.ran = true;
    for (std::size_t i = 0; i < u.size(); ++i) s.objective += (u[i] - centre_[i]) * (u[i] - centre_[i]);
    if (constrained_) s.constraints = {u[0] + u[1] - limit_};
    for (const double g : s.constraints) s.violation += std::max(0.0, g);
    s.feasible = s.violation == 0.0;
    return s;
  }
  bool should_stop() override { return stop_after > 0 && calls >= stop_after; }

  int calls = 0;
  int throw_at = 0;
  int stop_after = 0;
  std::vector<std::vector<double>> points;

 private:
  std::vector<double> centre_;
  bool constrained_;
  double limit_;
};

SearchSettings settings_for(const std::string& algorithm) {
  SearchSettings s;
  s.algorithms = {algorithm};
  s.local = "LN_BOBYQA";
  s.max_evaluations = 400;
  s.local_evaluations = 200;
  s.local_xtol_rel = 1e-8;
  return s;
}

SearchSpec spec_for(const std::string& algorithm, std::uint64_t seed = 7) {
  SearchSpec spec;
  spec.algorithm = algorithm;
  spec.seed = seed;
  spec.start = {0.9, 0.1, 0.2};
  return spec;
}

const char* kGlobals[] = {"GN_DIRECT_L", "GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "GN_MLSL_LDS"};

}  // namespace

TEST_CASE("every global algorithm with its polish finds the bowl's minimum") {
  const std::vector<double> centre = {0.3, 0.7, 0.55};
  for (const char* name : kGlobals) {
    INFO(name);
    Bowl bowl(centre, false);
    const SearchOutcome out = run_search(spec_for(name), settings_for(name), 0, bowl);
    REQUIRE(out.has_best);
    CHECK(out.global_algorithm == name);
    CHECK(out.local_algorithm == "LN_BOBYQA");
    for (int i = 0; i < 3; ++i) CHECK(out.best[i] == Approx(centre[i]).margin(1e-3));
    CHECK(out.best_score.objective < 3e-6);
    CHECK(bowl.calls <= 400 + 200);
  }
}

TEST_CASE("a constrained bowl is solved natively or through AUGLAG") {
  // Minimum of |u - (0.6, 0.6, 0.5)|^2 on u0 + u1 <= 0.8: u = (0.4, 0.4, 0.5), f = 0.08.
  const std::vector<double> centre = {0.6, 0.6, 0.5};
  for (const char* name : kGlobals) {
    INFO(name);
    Bowl bowl(centre, true);
    SearchSettings s = settings_for(name);
    s.local = "LN_COBYLA";  // native constraints in the polish
    const SearchOutcome out = run_search(spec_for(name), s, 1, bowl);
    const bool native = std::string(name) == "GN_ISRES";
    CHECK(out.global_algorithm == (native ? std::string(name) : "AUGLAG(" + std::string(name) + ")"));
    CHECK(out.local_algorithm == "LN_COBYLA");
    REQUIRE(out.has_best);
    CHECK(out.best_score.feasible);
    CHECK(out.best_score.objective == Approx(0.08).margin(2e-4));
    CHECK(out.best[0] == Approx(0.4).margin(1e-2));
    CHECK(out.best[2] == Approx(0.5).margin(1e-2));
  }
  // BOBYQA takes no constraints: AUGLAG rounds of BOBYQA runs, each to its tolerance.
  Bowl bowl(centre, true);
  SearchSettings s = settings_for("GN_CRS2_LM");
  s.local_xtol_rel = 1e-4;
  const SearchOutcome out = run_search(spec_for("GN_CRS2_LM"), s, 1, bowl);
  CHECK(out.local_algorithm == "AUGLAG(LN_BOBYQA)");
  CHECK(out.best_score.feasible);
  CHECK(out.best_score.objective == Approx(0.08).margin(2e-4));
}

TEST_CASE("an exception in a callback is rethrown after NLopt returns, and nothing more is evaluated") {
  for (const char* name : {"GN_CRS2_LM", "GN_ISRES", "GN_DIRECT_L"}) {
    INFO(name);
    Bowl bowl({0.5, 0.5, 0.5}, true);
    bowl.throw_at = 17;
    REQUIRE_THROWS_WITH(run_search(spec_for(name), settings_for(name), 1, bowl),
                        Catch::Contains("the simulator broke at call 17"));
    CHECK(bowl.calls == 17);
  }
}

TEST_CASE("a stop request ends the search with NLopt's forced stop and no polish") {
  Bowl bowl({0.5, 0.5, 0.5}, false);
  bowl.stop_after = 25;
  const SearchOutcome out = run_search(spec_for("GN_ISRES"), settings_for("GN_ISRES"), 0, bowl);
  CHECK(out.global_result == "FORCED_STOP");
  CHECK(out.local_result.empty());
  CHECK(bowl.calls == 25);
  CHECK(out.has_best);
}

TEST_CASE("a search repeats exactly, also while another runs beside it") {
  auto sequence = [](const std::string& name, std::uint64_t seed) {
    Bowl bowl({0.2, 0.8, 0.4}, true);
    run_search(spec_for(name, seed), settings_for(name), 1, bowl);
    return bowl.points;
  };
  const auto alone = sequence("GN_ISRES", 3);
  CHECK(sequence("GN_ISRES", 3) == alone);
  CHECK(sequence("GN_ISRES", 4) != alone);
  // NLopt's random numbers are per thread: concurrent searches do not disturb each other.
  std::vector<std::vector<double>> first, second, third;
  std::thread a([&] { first = sequence("GN_ISRES", 3); });
  std::thread b([&] { second = sequence("GN_CRS2_LM", 5); });
  std::thread c([&] { third = sequence("GN_ESCH", 6); });
  a.join();
  b.join();
  c.join();
  CHECK(first == alone);
  CHECK(second == sequence("GN_CRS2_LM", 5));
  CHECK(third == sequence("GN_ESCH", 6));
}

TEST_CASE("the plan runs seeded algorithms several times and the DIRECT family once") {
  SearchSettings s;
  s.algorithms = {"GN_DIRECT_L", "GN_ISRES", "GN_MLSL_LDS", "GN_CRS2_LM"};
  s.searches = 3;
  s.seed = 10;
  const std::vector<double> start = {0.25, 0.5};
  const auto plan = plan_searches(s, start);
  REQUIRE(plan.size() == 1 + 3 + 1 + 3);
  for (std::size_t k = 0; k < plan.size(); ++k) {
    CHECK(plan[k].id == static_cast<int>(k));
    CHECK(plan[k].seed == 10 + k);
    for (const double u : plan[k].start) CHECK((u >= 0.0 && u < 1.0));
  }
  CHECK(plan[0].algorithm == "GN_DIRECT_L");
  CHECK(plan[1].start == start);  // the first of each algorithm starts at the start design
  CHECK(plan[2].start != start);
  CHECK(plan[2].start != plan[3].start);
  CHECK(plan[4].algorithm == "GN_MLSL_LDS");
  CHECK(plan_searches(s, start)[6].start == plan[6].start);
}
