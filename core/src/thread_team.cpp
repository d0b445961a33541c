// The bound on a thread count (thread_team.hpp).
#include "hydroride/thread_team.hpp"

#include <omp.h>

#include <algorithm>

#include "hydroride/input_error.hpp"

namespace hydroride {

int max_thread_count() { return std::max(8, 4 * omp_get_num_procs()); }

void check_thread_count(int threads, const std::string& what) {
  const int limit = max_thread_count();
  if (threads >= 0 && threads <= limit) return;
  throw InputError(what + " = " + std::to_string(threads) + ": must be 0 (all cores) or 1.." + std::to_string(limit) +
                   " (4 x the machine's " + std::to_string(omp_get_num_procs()) + " logical cores, at least 8)");
}

int thread_team(int threads) {
  check_thread_count(threads);
  return threads > 0 ? threads : std::min(omp_get_max_threads(), max_thread_count());
}

}  // namespace hydroride
