// The evaluation seam's log decorator on a counting stand-in for the simulator: new rows
// are run once, scored and logged in batch order; a second session over the same log
// answers them from it without running anything; a changed point, and recorded rows
// nobody asked for, are refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/batch_evaluator.hpp"
#include "scratch_dir.hpp"

namespace {

using namespace hydroride::optimize;
namespace fs = std::filesystem;

const fs::path kDir = fixtures::scratch_dir("hydroride_test_batch_evaluator");

// m0 = 3 x + 1 on one scenario; counts the candidates it was asked to run.
class CountingEvaluator final : public BatchEvaluator {
 public:
  void evaluate(std::vector<LoggedEvaluation>& rows, const std::vector<hydroride::Candidate>& candidates) override {
    REQUIRE(rows.size() == candidates.size());
    for (auto& row : rows) {
      row.result.status = hydroride::RunStatus::ok;
      row.result.metrics = {{3.0 * row.values[0] + 1.0}};
    }
    runs += static_cast<int>(rows.size());
    ++batches;
  }
  int runs = 0, batches = 0;
};

void score(LoggedEvaluation& row) {
  row.score.ran = true;
  row.score.feasible = true;
  row.score.objective = row.result.metrics[0][0];
}

std::vector<LoggedEvaluation> rows_of(int search, const std::vector<double>& xs) {
  std::vector<LoggedEvaluation> rows;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    LoggedEvaluation row;
    row.search = search;
    row.eval = static_cast<int>(k);
    row.phase = "global";
    row.algorithm = "GN_DIRECT_L";
    row.values = {xs[k]};
    rows.push_back(row);
  }
  return rows;
}

EvaluationLog make_log(const fs::path& file) { return EvaluationLog(file, {"x"}, {"s0"}, {"m0"}, {}); }

}  // namespace

TEST_CASE("the logged evaluator runs new rows once and replays them in a later session") {
  fs::create_directories(kDir);
  const fs::path file = kDir / "replay.csv";
  fs::remove(file);
  const std::vector<double> xs = {0.25, 0.5, 2.0};
  const std::vector<hydroride::Candidate> candidates(xs.size());
  {
    EvaluationLog log = make_log(file);
    log.create();
    CountingEvaluator inner;
    LoggedEvaluator logged(inner, log, {});
    logged.score_with(score);
    auto rows = rows_of(0, xs);
    // A reference row (search -1, no design values) joins the same batch.
    LoggedEvaluation reference = rows_of(-1, {0.0}).front();
    reference.values = {std::numeric_limits<double>::quiet_NaN()};
    rows.insert(rows.begin(), reference);
    std::vector<hydroride::Candidate> with_reference(rows.size());
    logged.evaluate(rows, with_reference);
    CHECK(inner.runs == 4);
    CHECK(inner.batches == 1);
    CHECK(logged.session_evaluations() == 4);
    CHECK(rows[2].score.objective == 3.0 * 0.5 + 1.0);
    CHECK(std::isnan(rows[0].score.objective));
  }
  EvaluationLog log = make_log(file);
  CountingEvaluator inner;
  LoggedEvaluator logged(inner, log, log.resume());
  logged.score_with(score);
  CHECK(logged.recorded_rows(0) == 3);
  CHECK(logged.recorded_rows(-1) == 1);
  LoggedEvaluation reference = rows_of(-1, {0.0}).front();
  reference.values = {std::numeric_limits<double>::quiet_NaN()};
  std::vector<LoggedEvaluation> again{reference};
  logged.evaluate(again, {hydroride::Candidate{}});
  // Two of the recorded rows and one new one in a batch: only the new one runs.
  auto rows = rows_of(0, {0.25, 0.5, 2.0, 7.0});
  logged.evaluate(rows, std::vector<hydroride::Candidate>(rows.size()));
  CHECK(inner.runs == 1);
  CHECK(logged.session_evaluations() == 1);
  for (std::size_t k = 0; k < rows.size(); ++k) CHECK(rows[k].score.objective == 3.0 * rows[k].values[0] + 1.0);
  CHECK_NOTHROW(logged.check_replay_complete());
  // The new row is in the log: a third session replays all four.
  EvaluationLog third = make_log(file);
  CHECK(third.resume().size() == 5u);
}

TEST_CASE("the logged evaluator refuses a changed point and recorded rows left unasked for") {
  fs::create_directories(kDir);
  const fs::path file = kDir / "changed.csv";
  fs::remove(file);
  {
    EvaluationLog log = make_log(file);
    log.create();
    CountingEvaluator inner;
    LoggedEvaluator logged(inner, log, {});
    logged.score_with(score);
    auto rows = rows_of(0, {0.25, 0.5});
    logged.evaluate(rows, std::vector<hydroride::Candidate>(2));
  }
  EvaluationLog log = make_log(file);
  CountingEvaluator inner;
  {
    LoggedEvaluator logged(inner, log, log.resume());
    logged.score_with(score);
    auto changed = rows_of(0, {0.25000000000000006});
    CHECK_THROWS_WITH(logged.evaluate(changed, {hydroride::Candidate{}}),
                      Catch::Contains("search 0 asks at evaluation 0 for another point than the log records"));
  }
  EvaluationLog reopened = make_log(file);
  LoggedEvaluator logged(inner, reopened, reopened.resume());
  logged.score_with(score);
  auto first = rows_of(0, {0.25});
  logged.evaluate(first, {hydroride::Candidate{}});
  CHECK(inner.runs == 0);
  CHECK_THROWS_WITH(logged.check_replay_complete(), Catch::Contains("search 0 finished with 1 recorded evaluations left over"));
}
