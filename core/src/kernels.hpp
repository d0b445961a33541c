// Entry points of the batched kernel, one per block width. Each lives in its own
// translation unit so the block one can be built for the widest vectors (see
// core/CMakeLists.txt) while the lone one keeps the compiler's scalar tuning.
// Both run prepared, running lanes (prepare_lane()) to the end of the scenario and leave
// each lane's result in lane.result (ok with its metrics, or diverged with a reason); a
// lane that fails does not make them throw. run_block_lanes() throws std::logic_error when
// the lanes' wheelbases differ. Cost: see batch_kernel.hpp (`hydroride bench` times it).
#pragma once

#include <string>
#include <vector>

#include "lane.hpp"

namespace hydroride::detail {

// Runs 1..kBlockSize lanes together. `fast`: all their struts are of the common kind
// (fast_struts()). The lanes must share their wheelbase (one road sample serves them).
void run_block_lanes(const Scenario& scenario, Lane* lanes, int count, bool fast);
// Runs one lane, recording every step into `series` when it is given.
void run_lone_lane(const Scenario& scenario, Lane& lane, bool fast, TimeSeries* series);
// The columns of the series run_lone_lane() records, with their units.
std::vector<std::string> series_columns();

}  // namespace hydroride::detail
