// Entry points of the batched kernel, one per block width. Each lives in its own
// translation unit so the block one can be built for the widest vectors (see
// core/CMakeLists.txt) while the lone one keeps the compiler's scalar tuning.
#pragma once

#include "simulation_parts.hpp"

namespace hydroride::detail {

// Runs 1..kBlockSize lanes together. `fast`: all their struts are of the common kind.
void run_block_lanes(const Scenario& scenario, Lane* lanes, int count, bool fast);
// Runs one lane, recording every step into `series` when it is given.
void run_lone_lane(const Scenario& scenario, Lane& lane, bool fast, TimeSeries* series);

}  // namespace hydroride::detail
