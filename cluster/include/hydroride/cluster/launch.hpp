// The entry point under a cluster launcher. Alone (no mpirun, one rank, or a build
// without MPI) it just runs the command. Under mpirun / srun with more than one rank,
// rank 0 runs the command with the cluster executor, owning the study, the
// search and every file; every other rank serves cells until rank 0 tells it to stop,
// and exits with rank 0's exit code, so a bad study is reported once, by rank 0, and the
// whole job ends non-zero without a hang.
// Either way the command is handed the executor its evaluations go to.
#pragma once

#include "hydroride/cluster/cell_executor.hpp"

namespace hydroride::cluster {

using CommandMain = int (*)(int argc, char** argv, CellExecutor& executor);

// Returns the process's exit code. `command_main` reports its own errors and must return
// (not exit) so the workers can be stopped.
int run_main(int argc, char** argv, CommandMain command_main);

}  // namespace hydroride::cluster
