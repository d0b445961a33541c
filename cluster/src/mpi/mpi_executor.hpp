// Rank 0's executor: hands the cells of a batch (simulated or spectral) out one at a time to whichever rank has
// room for one (each worker holds the cell it runs and the next; rank 0 computes too, on
// a thread of its own, while this thread does the messaging), and puts each result in
// its fixed place in the grid, so the grid does not depend on which rank ran what, or
// when. Keeps per-rank busy time, cell counts and the cost of the messages for the
// report at the end.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "hydroride/cluster/cell_executor.hpp"

namespace hydroride::cluster::mpi {

struct Message;
class Outbox;

class MpiExecutor final : public CellExecutor {
 public:
  // `rank_threads[r]`: the threads rank r runs when told to use all its cores.
  explicit MpiExecutor(std::vector<int> rank_threads);

  RunGrid run(const std::vector<Scenario>& scenarios, const std::vector<Candidate>& candidates,
              int threads) override;
  RunGrid run_spectral(const std::vector<Scenario>& scenarios, const std::vector<RoadSpectrum>& spectra,
                       const std::vector<Candidate>& candidates, int threads) override;

  // Tells every worker to exit with `exit_code`. Called once, at the end of the command.
  void stop(int exit_code);
  // Per-rank busy time and cells, and the cost of the messages; empty when no batch ran.
  std::string report() const;

 private:
  struct CachedScenario {
    std::uint64_t id;
    std::shared_ptr<const RoadProfile> road;  // held, so no other road takes its address
    std::vector<char> bytes;                  // the whole scenario, encoded once
  };
  struct RankStats {
    long cells = 0;
    double busy_s = 0.0;
  };
  const CachedScenario& cached(const Scenario& scenario);
  // The cells of a batch for every thread of the job (`threads` per rank, 0: each rank's own).
  std::vector<Cell> plan_job_cells(int scenarios, int candidates, int threads) const;
  // Cell k's message: its scenario's id, the threads, its kind (and spectrum), candidates.
  static std::vector<char> cell_message(int k, const Cell& cell, std::uint64_t scenario_id,
                                        const std::vector<RoadSpectrum>* spectra,
                                        const std::vector<Candidate>& candidates, int threads);
  // Posts `scenario` to `rank` unless that rank holds it already.
  void send_scenario_once(int rank, const CachedScenario& scenario, Outbox& outbox);
  // A worker's result message into the grid (and the statistics); its outcome, with the
  // error text of a cell that did not run in `error`.
  int take_result(const Message& message, std::chrono::steady_clock::time_point received,
                  const std::vector<Cell>& cells, const std::vector<std::chrono::steady_clock::time_point>& sent_at,
                  const std::vector<char>& sent_to_idle, RunGrid& grid, std::string& error);
  // Either kind of batch: `spectra` null for the simulator's cells.
  RunGrid run_grid(const std::vector<Scenario>& scenarios, const std::vector<RoadSpectrum>* spectra,
                   const std::vector<Candidate>& candidates, int threads);

  std::vector<int> rank_threads_;
  std::mutex batch_mutex_;  // one batch at a time: MPI is called from one thread at a time
  std::map<std::pair<const void*, std::string>, CachedScenario> scenarios_;
  std::vector<std::set<std::uint64_t>> sent_;  // scenarios each rank holds
  std::vector<RankStats> stats_;
  long batches_ = 0, remote_cells_ = 0, idle_round_trips_ = 0, scenarios_sent_ = 0;
  double batch_wall_s_ = 0.0, dispatch_s_ = 0.0, round_trip_overhead_s_ = 0.0;
  double cell_bytes_out_ = 0.0, result_bytes_back_ = 0.0, scenario_bytes_ = 0.0, scenario_send_s_ = 0.0;
};

}  // namespace hydroride::cluster::mpi
