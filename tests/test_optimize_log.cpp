// evaluations.csv: rows read back bit for bit, awkward reasons quoted, a row cut short
// by a kill dropped on resume, and duplicates, gaps or foreign headers refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/evaluation_log.hpp"
#include "cli_fixtures.hpp"
#include "scratch_dir.hpp"

namespace {

using namespace hydroride::optimize;
namespace fs = std::filesystem;

const fs::path kDir = fixtures::scratch_dir("hydroride_test_optimize_log");

EvaluationLog make_log(const std::string& name) {
  fs::create_directories(kDir);
  fs::remove(kDir / name);
  return EvaluationLog(kDir / name, {"x", "y"}, {"s0", "s1"}, {"m0", "m1"}, {"g0"});
}

LoggedEvaluation row(int search, int eval, double x) {
  LoggedEvaluation r;
  r.search = search;
  r.eval = eval;
  r.phase = "global";
  r.algorithm = "AUGLAG(GN_DIRECT_L)";
  r.values = {x, 1.0 / 3.0};
  r.result.metrics = {{0.1 * x, 1e-300}, {-0.0, 123456789.123456789}};
  r.score.objective = 0.7;
  r.score.constraints = {-0.25};
  r.time_s = 1.5;
  return r;
}

using fixtures::read_text;

}  // namespace

TEST_CASE("a row reads back exactly, failed runs and awkward reasons included") {
  auto log = make_log("roundtrip.csv");
  CHECK(log.header() ==
        "search,eval,phase,algorithm,x,y,objective,feasible,constraint.g0,status,reason,s0.m0,s0.m1,s1.m0,s1.m1,time_s");
  const LoggedEvaluation ok = row(3, 7, 0.1);
  const LoggedEvaluation back = log.parse(log.format(ok), 2);
  CHECK(back.search == 3);
  CHECK(back.eval == 7);
  CHECK(back.phase == "global");
  CHECK(back.algorithm == "AUGLAG(GN_DIRECT_L)");
  CHECK(back.values == ok.values);
  CHECK(back.result.metrics == ok.result.metrics);
  CHECK(std::signbit(back.result.metrics[1][0]));
  CHECK(back.time_s == 1.5);

  LoggedEvaluation failed = row(-1, 0, std::nan(""));
  failed.result.status = hydroride::RunStatus::infeasible;
  failed.result.reason = "strut rear, load case \"empty\": static stroke 0.31 m, beyond s_max = 0.3 m";
  failed.result.metrics = {{NAN, NAN}, {NAN, NAN}};
  const LoggedEvaluation failed_back = log.parse(log.format(failed), 3);
  CHECK(failed_back.result.status == hydroride::RunStatus::infeasible);
  CHECK(failed_back.result.reason == failed.result.reason);
  CHECK(std::isnan(failed_back.values[0]));
  CHECK(std::isnan(failed_back.result.metrics[1][1]));
  CHECK(split_csv_line("a,\"b,\"\"c\"\"\",d") == std::vector<std::string>{"a", "b,\"c\"", "d"});
}

TEST_CASE("resume keeps whole rows, drops a row cut short and appends after them") {
  const fs::path file = kDir / "resume.csv";
  {
    auto log = make_log("resume.csv");
    log.create();
    log.append(row(0, 0, 0.1));
    log.append(row(1, 0, 0.2));
    log.append(row(0, 1, 0.3));
  }
  const std::string whole = read_text(file);
  {
    auto log = make_log("unused.csv");
    const std::string next = log.format(row(1, 1, 0.4));
    std::ofstream(file, std::ios::app) << next.substr(0, next.size() / 2);  // killed mid-write
  }
  EvaluationLog log(file, {"x", "y"}, {"s0", "s1"}, {"m0", "m1"}, {"g0"});
  const auto rows = log.resume();
  REQUIRE(rows.size() == 3);
  CHECK(rows[2].search == 0);
  CHECK(rows[2].eval == 1);
  CHECK(rows[2].values[0] == 0.3);
  CHECK(read_text(file) == whole);
  log.append(row(1, 1, 0.4));
  EvaluationLog again(file, {"x", "y"}, {"s0", "s1"}, {"m0", "m1"}, {"g0"});
  CHECK(again.resume().size() == 4);
  CHECK_THROWS_WITH(EvaluationLog(file, {"x", "y"}, {"s0", "s1"}, {"m0", "m1"}, {"g0"}).create(),
                    Catch::Contains("cannot create"));
}

TEST_CASE("a duplicate, a gap or another study's columns refuse to resume") {
  auto write = [](const std::string& name, const std::vector<LoggedEvaluation>& rows) {
    auto log = make_log(name);
    log.create();
    for (const auto& r : rows) log.append(r);
    return kDir / name;
  };
  const auto duplicate = write("duplicate.csv", {row(0, 0, 0.1), row(0, 1, 0.2), row(0, 1, 0.2)});
  CHECK_THROWS_WITH(EvaluationLog(duplicate, {"x", "y"}, {"s0", "s1"}, {"m0", "m1"}, {"g0"}).resume(),
                    Catch::Contains("line 4: search 0 evaluation 1 where 2 was due (a duplicate or a gap)"));
  const auto gap = write("gap.csv", {row(0, 0, 0.1), row(2, 0, 0.2), row(0, 2, 0.2)});
  CHECK_THROWS_WITH(EvaluationLog(gap, {"x", "y"}, {"s0", "s1"}, {"m0", "m1"}, {"g0"}).resume(),
                    Catch::Contains("search 0 evaluation 2 where 1 was due"));
  const auto other = write("other.csv", {row(0, 0, 0.1)});
  CHECK_THROWS_AS(EvaluationLog(other, {"x", "z"}, {"s0", "s1"}, {"m0", "m1"}, {"g0"}).resume(),
                  hydroride::InputError);
  CHECK_THROWS_WITH(EvaluationLog(other, {"x", "z"}, {"s0", "s1"}, {"m0", "m1"}, {"g0"}).resume(),
                    Catch::Contains("its columns are not this study's"));
}
