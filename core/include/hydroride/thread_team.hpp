// The OpenMP team a `threads` parameter (Ceres' num_threads: 0 for all cores) stands for,
// bounded by the machine. libgomp makes every thread asked for, each with its own stack:
// 100 000 of them crash the runtime and 1 000 exhaust the process's limits (exit 1 with
// libgomp's own message), so a count past the bound is an input error, checked by every
// command and Python call before any work and again where a team is formed.
#pragma once

#include <string>

namespace hydroride {

// 4 x the machine's logical cores (omp_get_num_procs), and at least 8: room to
// oversubscribe for a test, far from what the runtime cannot make.
int max_thread_count();

// Throws InputError "<what> = <threads>: must be 0 (all cores) or 1..<max> (4 x the
// machine's N logical cores)" when `threads` is negative or past max_thread_count().
void check_thread_count(int threads, const std::string& what = "--threads");

// The team for `threads`: itself, or with 0 the OpenMP default (OMP_NUM_THREADS or the
// cores), that default also held to max_thread_count(). Checks `threads` as above.
int thread_team(int threads);

}  // namespace hydroride
