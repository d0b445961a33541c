// simulate() and simulate_batch(): candidates prepared for the scenario, the infeasible
// ones answered at once, the rest grouped by strut kind into blocks of kBlockSize lanes
// that run in parallel through the batched kernel. A lone candidate is a block of one.
#include "hydroride/simulate.hpp"
#include "hydroride/thread_team.hpp"

#include <omp.h>

#include <algorithm>

#include "block_layout.hpp"
#include "kernels.hpp"
#include "lane.hpp"

namespace hydroride {

using namespace detail;

RunResult simulate(const Scenario& scenario, const Candidate& candidate, TimeSeries* series) {
  Lane lane = prepare_lane(scenario, candidate);
  const KernelEntries& kernel = chosen_kernel();
  if (lane.running) kernel.run_lone_lane(scenario, lane, fast_struts(lane.config), series);
  return lane.result;
}

std::vector<RunResult> simulate_batch(const Scenario& scenario,
                                      const std::vector<Candidate>& candidates, int threads) {
  const int count = static_cast<int>(candidates.size());
  const int team = thread_team(threads);
  const KernelEntries& kernel = chosen_kernel();  // here: it may throw, a parallel region must not
  std::vector<Lane> lanes(candidates.size());
#pragma omp parallel for schedule(dynamic, 8) num_threads(team)
  for (int k = 0; k < count; ++k) lanes[k] = prepare_lane(scenario, candidates[k]);

  // Blocks of runnable lanes of one strut kind and one wheelbase (so that one road sample
  // serves a block); infeasible lanes already hold their result. A block is closed when
  // full; the lanes' numbers do not depend on which block they are in.
  struct Block {
    std::vector<int> members;
    bool fast;
    double wheelbase_m;
  };
  std::vector<Block> blocks;
  for (const bool fast : {true, false}) {
    std::vector<Block> open;  // one per wheelbase, in order of first appearance
    for (int k = 0; k < count; ++k) {
      if (!lanes[k].running || fast_struts(lanes[k].config) != fast) continue;
      const double wheelbase = lanes[k].config.wheelbase_m;
      auto block = std::find_if(open.begin(), open.end(),
                                [&](const Block& b) { return b.wheelbase_m == wheelbase; });
      if (block == open.end()) block = open.insert(open.end(), Block{{}, fast, wheelbase});
      block->members.push_back(k);
      if (static_cast<int>(block->members.size()) == kBlockSize) {
        blocks.push_back(std::move(*block));
        open.erase(block);
      }
    }
    for (auto& block : open) blocks.push_back(std::move(block));
  }
  const int block_count = static_cast<int>(blocks.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (int b = 0; b < block_count; ++b) {
    std::vector<Lane> group;
    group.reserve(blocks[b].members.size());
    for (const int k : blocks[b].members) group.push_back(std::move(lanes[k]));
    kernel.run_block_lanes(scenario, group.data(), static_cast<int>(group.size()), blocks[b].fast);
    for (std::size_t m = 0; m < group.size(); ++m) lanes[blocks[b].members[m]] = std::move(group[m]);
  }
  std::vector<RunResult> results;
  results.reserve(candidates.size());
  for (auto& lane : lanes) results.push_back(std::move(lane.result));
  return results;
}

}  // namespace hydroride
