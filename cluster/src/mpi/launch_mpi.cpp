// The build with MPI. MPI starts only under a launcher (mpirun, srun, mpiexec), seen from
// the variables it sets, so a plain `hydroride ...` pays nothing for the MPI build.
#include <mpi.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <vector>

#include "hydroride/cluster/launch.hpp"
#include "hydroride/thread_team.hpp"
#include "mpi_executor.hpp"
#include "worker.hpp"

namespace hydroride::cluster {

namespace {

bool launched_by_mpi() {
  // Open MPI's mpirun, PMIx (srun --mpi=pmix, prterun), PMI-1/2 (MPICH's hydra, srun --mpi=pmi2).
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}

// A worker's service cannot fail short of a broken message or MPI itself; then the job
// cannot go on, and only an abort ends every rank (rank 0 waits for that worker).
int serve_or_abort(int rank) {
  try {
    return mpi::serve_cells(rank);
  } catch (const std::exception& error) {
    std::cerr << "hydroride: rank " << rank << ": internal error: " << error.what() << "\n";
    MPI_Abort(MPI_COMM_WORLD, 3);
    return 3;
  }
}

}  // namespace

int run_main(int argc, char** argv, CommandMain command_main) {
  LocalExecutor local;
  if (!launched_by_mpi()) return command_main(argc, argv, local);
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  // Rank 0 may call MPI from whichever thread evaluates (never two at once).
  if (provided < MPI_THREAD_SERIALIZED) {
    if (rank == 0) std::cerr << "hydroride: error: this MPI library does not support MPI_THREAD_SERIALIZED\n";
    MPI_Finalize();
    return 3;
  }
  // The team a rank forms for `--threads 0` (OMP_NUM_THREADS or its cores), held to the
  // machine's bound as every team is: what rank 0 plans its cells with.
  const int threads = thread_team(0);
  std::vector<int> rank_threads(static_cast<std::size_t>(size));
  MPI_Gather(&threads, 1, MPI_INT, rank_threads.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);

  int code = 0;
  if (size == 1) {
    code = command_main(argc, argv, local);
  } else if (rank > 0) {
    code = serve_or_abort(rank);
  } else {
    mpi::MpiExecutor executor(rank_threads);
    try {
      code = command_main(argc, argv, executor);
    } catch (...) {
      code = 3;  // command_main reports its own errors; this keeps the workers from waiting
    }
    executor.stop(code);
    std::cerr << executor.report();
  }
  MPI_Finalize();
  return code;
}

}  // namespace hydroride::cluster
