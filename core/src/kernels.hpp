// Entry points of the batched kernel, one per block width, and the path that runs them.
// The kernel is built once per instruction-set path (kernel_isa.hpp); each path's
// run_block_lanes() and run_lone_lane() live in its own namespace, and the rest of core
// calls the chosen path's through chosen_kernel() (kernel_dispatch.cpp).
// Both run prepared, running lanes (prepare_lane()) to the end of the scenario and leave
// each lane's result in lane.result (ok with its metrics, or diverged with a reason); a
// lane that fails does not make them throw. run_block_lanes() throws std::logic_error when
// the lanes' wheelbases differ. Cost: see batch_kernel.hpp (`hydroride bench` times it).
#pragma once

#include <string>
#include <vector>

#include "kernel_isa.hpp"
#include "lane.hpp"

namespace hydroride::detail {

// One path's entry points.
struct KernelEntries {
  const char* name;  // "x86-64-v4", "x86-64-v3", "x86-64-v2" or "native"
  // Runs 1..kBlockSize lanes together. `fast`: all their struts are of the common kind
  // (fast_struts()). The lanes must share their wheelbase (one road sample serves them).
  void (*run_block_lanes)(const Scenario& scenario, Lane* lanes, int count, bool fast);
  // Runs one lane, recording every step into `series` when it is given.
  void (*run_lone_lane)(const Scenario& scenario, Lane& lane, bool fast, TimeSeries* series);
};

// The path this process runs: chosen at the first call, from the CPU and HYDRORIDE_KERNEL
// (hydroride/kernel_path.hpp says how; throws InputError as kernel_path() does).
const KernelEntries& chosen_kernel();

// The columns of the series run_lone_lane() records, with their units.
std::vector<std::string> series_columns();

inline namespace HYDRORIDE_KERNEL_ISA {
// This path's entry points (defined only in the kernel's own objects).
void run_block_lanes(const Scenario& scenario, Lane* lanes, int count, bool fast);
void run_lone_lane(const Scenario& scenario, Lane& lane, bool fast, TimeSeries* series);
}  // namespace HYDRORIDE_KERNEL_ISA

}  // namespace hydroride::detail
