// The batched kernel at full block width (built with the widest vector preference).
#include "batch_kernel.hpp"
#include "kernels.hpp"

#include <memory>

namespace hydroride::detail {
inline namespace HYDRORIDE_KERNEL_ISA {

namespace {

template <int W>
void run_width(const Scenario& scenario, Lane* lanes, int count, bool fast) {
  if (fast) {
    auto kernel = std::make_unique<BlockKernel<W, true>>(lanes, count);
    kernel->run(scenario, nullptr);
  } else {
    auto kernel = std::make_unique<BlockKernel<W, false>>(lanes, count);
    kernel->run(scenario, nullptr);
  }
}

}  // namespace

// A short block (the tail of a batch, or a batch of a few) runs at a narrower width so
// it does not pay for sixteen lanes; the arithmetic per lane is the same at every width.
void run_block_lanes(const Scenario& scenario, Lane* lanes, int count, bool fast) {
  if (count <= 1) {
    run_lone_lane(scenario, *lanes, fast, nullptr);  // scalar code, tuned in its own file
  } else if (count <= 4) {
    run_width<4>(scenario, lanes, count, fast);
  } else {
    run_width<kBlockSize>(scenario, lanes, count, fast);
  }
}

}  // namespace HYDRORIDE_KERNEL_ISA
}  // namespace hydroride::detail
