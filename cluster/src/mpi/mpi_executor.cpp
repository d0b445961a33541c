#include "mpi_executor.hpp"

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <thread>

#include "hydroride/cluster/codec.hpp"
#include "hydroride/input_error.hpp"
#include "messages.hpp"

namespace hydroride::cluster::mpi {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

MpiExecutor::MpiExecutor(std::vector<int> rank_threads)
    : rank_threads_(std::move(rank_threads)), sent_(rank_threads_.size()), stats_(rank_threads_.size()) {}

const MpiExecutor::CachedScenario& MpiExecutor::cached(const Scenario& scenario) {
  ByteWriter head;
  encode_without_road(head, scenario);
  const auto& bytes = head.bytes();
  std::pair<const void*, std::string> key{scenario.road.get(), std::string(bytes.begin(), bytes.end())};
  if (const auto found = scenarios_.find(key); found != scenarios_.end()) return found->second;
  ByteWriter whole;
  whole.u64(scenarios_.size());
  encode(whole, scenario);
  CachedScenario entry{scenarios_.size(), scenario.road, whole.take()};
  return scenarios_.emplace(std::move(key), std::move(entry)).first->second;
}

RunGrid MpiExecutor::run(const std::vector<Scenario>& scenarios, const std::vector<Candidate>& candidates,
                         int threads) {
  return run_grid(scenarios, nullptr, candidates, threads);
}

RunGrid MpiExecutor::run_spectral(const std::vector<Scenario>& scenarios, const std::vector<RoadSpectrum>& spectra,
                                  const std::vector<Candidate>& candidates, int threads) {
  if (spectra.size() != scenarios.size())
    throw std::invalid_argument("MpiExecutor::run_spectral: one road spectrum per scenario");
  return run_grid(scenarios, &spectra, candidates, threads);
}

std::vector<Cell> MpiExecutor::plan_job_cells(int scenarios, int candidates, int threads) const {
  // Block-sized pieces for every thread of the job, grouped so that a cell fills a
  // rank's threads while each rank still gets about three cells, for the balance.
  const int ranks = static_cast<int>(rank_threads_.size());
  const auto threads_of = [&](int rank) { return threads > 0 ? threads : rank_threads_[rank]; };
  int slots = 0;
  for (int r = 0; r < ranks; ++r) slots += threads_of(r);
  const int piece = block_cell_size(scenarios, candidates, slots);
  const int pieces = scenarios * ((candidates + piece - 1) / piece);
  const int group = std::clamp(pieces / (3 * ranks), 1, std::max(1, threads_of(ranks > 1 ? 1 : 0)));
  return plan_cells(scenarios, candidates, piece * group);
}

std::vector<char> MpiExecutor::cell_message(int k, const Cell& cell, std::uint64_t scenario_id,
                                            const std::vector<RoadSpectrum>* spectra,
                                            const std::vector<Candidate>& candidates, int threads) {
  ByteWriter out;
  out.u64(static_cast<std::uint64_t>(k));
  out.u64(scenario_id);
  out.i32(threads);
  out.i32(spectra ? kSpectralCell : kSimulatedCell);
  if (spectra) encode(out, (*spectra)[cell.scenario]);
  out.u64(static_cast<std::uint64_t>(cell.count));
  for (int m = 0; m < cell.count; ++m) encode(out, candidates[cell.first + m]);
  return out.take();
}

void MpiExecutor::send_scenario_once(int rank, const CachedScenario& scenario, Outbox& outbox) {
  if (!sent_[rank].insert(scenario.id).second) return;
  const auto t0 = Clock::now();
  outbox.post(scenario.bytes, rank, kScenarioTag);
  ++scenarios_sent_;
  scenario_bytes_ += static_cast<double>(scenario.bytes.size());
  scenario_send_s_ += seconds_between(t0, Clock::now());
}

int MpiExecutor::take_result(const Message& message, Clock::time_point received, const std::vector<Cell>& cells,
                             const std::vector<Clock::time_point>& sent_at, const std::vector<char>& sent_to_idle,
                             RunGrid& grid, std::string& error) {
  ByteReader in(message.bytes);
  const auto k = static_cast<std::size_t>(in.u64());
  const int outcome = in.i32();
  const double busy_s = in.f64();
  RankStats& stats = stats_[message.source];
  ++stats.cells;
  stats.busy_s += busy_s;
  ++remote_cells_;
  result_bytes_back_ += static_cast<double>(message.bytes.size());
  if (sent_to_idle.at(k)) {
    ++idle_round_trips_;
    round_trip_overhead_s_ += seconds_between(sent_at[k], received) - busy_s;
  }
  const Cell& cell = cells.at(k);
  if (outcome == kRan) {
    for (int m = 0; m < cell.count; ++m) grid[cell.scenario][cell.first + m] = decode_run_result(in);
  } else {
    error = "rank " + std::to_string(message.source) + ": " + in.str() +
            " (the evaluations recorded so far are kept for --resume)";
  }
  return outcome;
}

RunGrid MpiExecutor::run_grid(const std::vector<Scenario>& scenarios, const std::vector<RoadSpectrum>* spectra,
                              const std::vector<Candidate>& candidates, int threads) {
  std::lock_guard lock(batch_mutex_);
  const auto start = Clock::now();
  const int ranks = static_cast<int>(rank_threads_.size());
  const int scenario_count = static_cast<int>(scenarios.size());
  const int n = static_cast<int>(candidates.size());
  RunGrid grid(scenarios.size(), std::vector<RunResult>(candidates.size()));
  if (scenario_count == 0 || n == 0) return grid;

  const std::vector<Cell> cells = plan_job_cells(scenario_count, n, threads);
  std::vector<const CachedScenario*> scenario_of(scenarios.size());
  for (int s = 0; s < scenario_count; ++s) scenario_of[s] = &cached(scenarios[s]);

  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  const auto take = [&]() -> int {
    if (failed.load()) return -1;
    const int k = next++;
    return k < static_cast<int>(cells.size()) ? k : -1;
  };
  // A worker holds a second cell while it runs one, so it does not wait a round trip
  // between cells; only while more cells are left than ranks, so a small batch still
  // goes one cell to each rank (rank 0's thread included).
  const auto plenty_left = [&] { return static_cast<int>(cells.size()) - next.load() > ranks; };
  Outbox outbox;
  std::vector<int> held(rank_threads_.size(), 0);
  std::vector<Clock::time_point> sent_at(cells.size());
  std::vector<char> sent_to_idle(cells.size(), 0);  // the round trips that measure latency
  int outstanding = 0;
  const auto give = [&](int rank) {
    const int k = take();
    if (k < 0) return;
    const auto t0 = Clock::now();
    const Cell& cell = cells[k];
    const CachedScenario& scenario = *scenario_of[cell.scenario];
    send_scenario_once(rank, scenario, outbox);
    const auto cell_start = Clock::now();
    std::vector<char> message = cell_message(k, cell, scenario.id, spectra, candidates, threads);
    cell_bytes_out_ += static_cast<double>(message.size());
    outbox.post(std::move(message), rank, kCellTag);
    sent_at[k] = t0;
    sent_to_idle[k] = held[rank] == 0;
    ++held[rank];
    ++outstanding;
    dispatch_s_ += seconds_between(cell_start, Clock::now());
  };

  // A message that cannot be sent or read ends the batch like a failed cell: the
  // cells out are still waited for, so the local thread is joined and no rank hangs.
  std::exception_ptr dispatch_error;
  const auto give_safely = [&](int rank) {
    try {
      give(rank);
    } catch (...) {
      if (!dispatch_error) dispatch_error = std::current_exception();
      failed = true;
    }
  };

  // The workers first, so they start at once; then rank 0's own share, on a thread.
  for (int r = 1; r < ranks; ++r) give_safely(r);
  for (int r = 1; r < ranks && plenty_left(); ++r) give_safely(r);
  std::exception_ptr local_error;
  std::thread local([&] {
    for (int k; (k = take()) >= 0;) {
      try {
        const auto t0 = Clock::now();
        const Cell& cell = cells[k];
        auto results = run_cell(scenarios[cell.scenario], spectra ? &(*spectra)[cell.scenario] : nullptr,
                                {candidates.begin() + cell.first, candidates.begin() + cell.first + cell.count},
                                threads);
        std::move(results.begin(), results.end(), grid[cell.scenario].begin() + cell.first);
        ++stats_[0].cells;
        stats_[0].busy_s += seconds_between(t0, Clock::now());
      } catch (...) {
        local_error = std::current_exception();
        failed = true;
      }
    }
  });

  // Each result goes to its cell's place; its rank gets the next cell. After a failure
  // no cell is handed out, and the ones out are waited for, so no rank is left mid-cell.
  std::string remote_error;
  int remote_outcome = kRan;
  while (outstanding > 0) {
    const Message message = receive(MPI_ANY_SOURCE, kResultTag, &outbox);
    const auto t0 = Clock::now();
    --outstanding;
    --held[message.source];
    try {
      std::string error;
      const int outcome = take_result(message, t0, cells, sent_at, sent_to_idle, grid, error);
      if (outcome != kRan) {
        if (remote_error.empty()) {
          remote_error = std::move(error);
          remote_outcome = outcome;
        }
        failed = true;
      }
    } catch (...) {
      if (!dispatch_error) dispatch_error = std::current_exception();
      failed = true;
    }
    dispatch_s_ += seconds_between(t0, Clock::now());
    if (held[message.source] == 0 || plenty_left()) give_safely(message.source);
  }
  local.join();
  outbox.drain();
  ++batches_;
  batch_wall_s_ += seconds_between(start, Clock::now());
  if (local_error) std::rethrow_exception(local_error);
  if (dispatch_error) std::rethrow_exception(dispatch_error);
  if (remote_outcome == kInputError) throw InputError(remote_error);
  if (!remote_error.empty()) throw std::runtime_error(remote_error);
  return grid;
}

void MpiExecutor::stop(int exit_code) {
  std::lock_guard lock(batch_mutex_);
  ByteWriter out;
  out.i32(exit_code);
  for (int r = 1; r < static_cast<int>(rank_threads_.size()); ++r) send(out.bytes(), r, kStopTag);
}

std::string MpiExecutor::report() const {
  if (batches_ == 0) return "";
  std::string text;
  char line[256];
  std::snprintf(line, sizeof line, "hydroride: cluster: %zu ranks, %ld batches, %.3f s in batches\n",
                rank_threads_.size(), batches_, batch_wall_s_);
  text += line;
  for (std::size_t r = 0; r < stats_.size(); ++r) {
    std::snprintf(line, sizeof line, "hydroride: cluster: rank %zu: %ld cells, busy %.3f s (%.0f%%)\n", r,
                  stats_[r].cells, stats_[r].busy_s,
                  batch_wall_s_ > 0.0 ? 100.0 * stats_[r].busy_s / batch_wall_s_ : 0.0);
    text += line;
  }
  if (remote_cells_ > 0) {
    const double cells = static_cast<double>(remote_cells_);
    std::snprintf(line, sizeof line,
                  "hydroride: cluster: per remote cell: %.0f bytes out, %.0f bytes back, rank 0 busy %.6f s "
                  "sending and receiving, round trip to an idle rank beyond the computation %.6f s\n",
                  cell_bytes_out_ / cells, result_bytes_back_ / cells, dispatch_s_ / cells,
                  idle_round_trips_ > 0 ? round_trip_overhead_s_ / static_cast<double>(idle_round_trips_) : 0.0);
    text += line;
    std::snprintf(line, sizeof line, "hydroride: cluster: scenarios: %ld sent, %.0f bytes, %.6f s\n", scenarios_sent_,
                  scenario_bytes_, scenario_send_s_);
    text += line;
  }
  return text;
}

}  // namespace hydroride::cluster::mpi
