// The cell plan and the local executor (the OpenMP cell loop).
#include "hydroride/cluster/cell_executor.hpp"
#include "hydroride/spectral_run.hpp"
#include "hydroride/thread_team.hpp"

#include <omp.h>

#include <algorithm>
#include <exception>
#include <stdexcept>

namespace hydroride::cluster {

int block_cell_size(int scenarios, int candidates, int slots) {
  const int n = candidates;
  const int wanted = std::min(n, (slots + scenarios - 1) / std::max(1, scenarios));
  const int blocks = std::max((n + kBlockSize - 1) / kBlockSize, wanted);
  return blocks > 0 ? (n + blocks - 1) / blocks : 1;
}

std::vector<Cell> plan_cells(int scenarios, int candidates, int cell_size) {
  std::vector<Cell> cells;
  const int size = std::max(1, cell_size);
  for (int s = 0; s < scenarios; ++s) {
    for (int first = 0; first < candidates; first += size)
      cells.push_back({s, first, std::min(size, candidates - first)});
  }
  return cells;
}

std::vector<RunResult> run_cell(const Scenario& scenario, const RoadSpectrum* spectrum,
                                const std::vector<Candidate>& block, int threads) {
  return spectrum ? spectral_batch(scenario, *spectrum, block, threads) : simulate_batch(scenario, block, threads);
}

RunGrid LocalExecutor::run(const std::vector<Scenario>& scenarios, const std::vector<Candidate>& candidates,
                           int threads) {
  return run_grid(scenarios, nullptr, candidates, threads);
}

RunGrid LocalExecutor::run_spectral(const std::vector<Scenario>& scenarios, const std::vector<RoadSpectrum>& spectra,
                                    const std::vector<Candidate>& candidates, int threads) {
  if (spectra.size() != scenarios.size())
    throw std::invalid_argument("LocalExecutor::run_spectral: one road spectrum per scenario");
  return run_grid(scenarios, &spectra, candidates, threads);
}

RunGrid LocalExecutor::run_grid(const std::vector<Scenario>& scenarios, const std::vector<RoadSpectrum>* spectra,
                                const std::vector<Candidate>& candidates, int threads) {
  const int scenario_count = static_cast<int>(scenarios.size());
  const int n = static_cast<int>(candidates.size());
  const int team = thread_team(threads);
  const auto cells = plan_cells(scenario_count, n, block_cell_size(scenario_count, n, team));
  RunGrid grid(scenarios.size(), std::vector<RunResult>(candidates.size()));
  std::vector<std::exception_ptr> errors(cells.size());
  // Each cell writes only its own candidates' entries of its scenario's row.
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (int k = 0; k < static_cast<int>(cells.size()); ++k) {
    // An exception must not leave an OpenMP region: keep it for after the loop.
    try {
      const Cell& cell = cells[k];
      const std::vector<Candidate> block(candidates.begin() + cell.first,
                                         candidates.begin() + cell.first + cell.count);
      const RoadSpectrum* spectrum = spectra ? &(*spectra)[cell.scenario] : nullptr;
      auto results = run_cell(scenarios[cell.scenario], spectrum, block, 1);
      std::move(results.begin(), results.end(), grid[cell.scenario].begin() + cell.first);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  }
  for (const auto& error : errors) {
    if (error) std::rethrow_exception(error);
  }
  return grid;
}

}  // namespace hydroride::cluster
