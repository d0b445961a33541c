// The entry point under a cluster launcher. Alone (no mpirun, one rank, or a build
// without MPI) it just runs the command. Under mpirun / srun with more than one rank,
// rank 0 runs the command with the cluster executor installed, owning the study, the
// search and every file; every other rank serves cells until rank 0 tells it to stop,
// and exits with rank 0's exit code, so a bad study is reported once, by rank 0, and the
// whole job ends non-zero without a hang.
#pragma once

namespace hydroride::cluster {

// Returns the process's exit code. `command_main` reports its own errors and must return
// (not exit) so the workers can be stopped.
int run_main(int argc, char** argv, int (*command_main)(int, char**));

}  // namespace hydroride::cluster
