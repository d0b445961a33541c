// Where batches of runs are evaluated. A batch (every candidate on every scenario) is cut
// into cells, (scenario, consecutive candidates), and a CellExecutor runs the cells: the
// local one spreads them over this process's threads; under mpirun with more than one
// rank the launcher makes one that hands them out to the ranks. A cell is one
// simulate_batch call (the time domain) or one spectral_batch call (the linear model, on
// the scenario's road spectrum): run_cell, the one place either is called from. Neither's
// numbers depend on the batch, block or thread they run in, so the results are the same
// bit for bit whichever executor ran them, and where.
//
// The executor is passed down from the entry point (cluster::run_main hands the command
// its executor), never looked up: whoever evaluates is told where.
#pragma once

#include <vector>

#include "hydroride/metrics.hpp"
#include "hydroride/scenario.hpp"
#include "hydroride/road.hpp"
#include "hydroride/simulate.hpp"

namespace hydroride::cluster {

// grid[s][c]: candidate c on scenario s.
using RunGrid = std::vector<std::vector<RunResult>>;

// `count` consecutive candidates from `first`, on one scenario.
struct Cell {
  int scenario, first, count;
};

// Candidates per block-sized cell for `slots` threads: up to kBlockSize (a block costs
// about the same however few of its lanes are used), fewer when that leaves threads idle.
int block_cell_size(int scenarios, int candidates, int slots);
// The cells of `candidates` on each of `scenarios`, at most `cell_size` candidates each,
// scenario by scenario.
std::vector<Cell> plan_cells(int scenarios, int candidates, int cell_size);

// One cell: `block` on `scenario` by the simulator, or, given the scenario's road
// spectrum, by the linear model; `threads` as simulate_batch's.
std::vector<RunResult> run_cell(const Scenario& scenario, const RoadSpectrum* spectrum,
                                const std::vector<Candidate>& block, int threads);

class CellExecutor {
 public:
  virtual ~CellExecutor() = default;
  // Every candidate on every scenario with `threads` threads per process (<= 0: all
  // cores). Throws what a run threw (the cluster's: naming the rank).
  virtual RunGrid run(const std::vector<Scenario>& scenarios, const std::vector<Candidate>& candidates,
                      int threads) = 0;
  // The same, answered by the linear model: `spectra[s]` is scenario s's road spectrum.
  virtual RunGrid run_spectral(const std::vector<Scenario>& scenarios, const std::vector<RoadSpectrum>& spectra,
                               const std::vector<Candidate>& candidates, int threads) = 0;
};

// This process's threads, one per cell.
class LocalExecutor final : public CellExecutor {
 public:
  RunGrid run(const std::vector<Scenario>& scenarios, const std::vector<Candidate>& candidates,
              int threads) override;
  RunGrid run_spectral(const std::vector<Scenario>& scenarios, const std::vector<RoadSpectrum>& spectra,
                       const std::vector<Candidate>& candidates, int threads) override;

 private:
  RunGrid run_grid(const std::vector<Scenario>& scenarios, const std::vector<RoadSpectrum>* spectra,
                   const std::vector<Candidate>& candidates, int threads);
};

}  // namespace hydroride::cluster
