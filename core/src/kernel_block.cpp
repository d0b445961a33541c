// The batched kernel at full block width (built with the widest vector preference).
#include "batch_kernel.hpp"
#include "kernels.hpp"

#include <memory>

namespace hydroride::detail {

void run_block_lanes(const Scenario& scenario, Lane* lanes, int count, bool fast) {
  if (fast) {
    auto kernel = std::make_unique<BlockKernel<kBlockSize, true>>(lanes, count);
    kernel->run(scenario, nullptr);
  } else {
    auto kernel = std::make_unique<BlockKernel<kBlockSize, false>>(lanes, count);
    kernel->run(scenario, nullptr);
  }
}

}  // namespace hydroride::detail
