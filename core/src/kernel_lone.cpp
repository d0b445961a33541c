// The batched kernel for a lone candidate: a block of one, the same arithmetic.
#include "batch_kernel.hpp"
#include "kernels.hpp"

#include <memory>

namespace hydroride::detail {
inline namespace HYDRORIDE_KERNEL_ISA {

void run_lone_lane(const Scenario& scenario, Lane& lane, bool fast, TimeSeries* series) {
  if (fast) {
    auto kernel = std::make_unique<BlockKernel<1, true>>(&lane, 1);
    kernel->run(scenario, series);
  } else {
    auto kernel = std::make_unique<BlockKernel<1, false>>(&lane, 1);
    kernel->run(scenario, series);
  }
}

}  // namespace HYDRORIDE_KERNEL_ISA
}  // namespace hydroride::detail
