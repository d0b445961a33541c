// Ranks above 0: command-agnostic servants. They never read a study; they keep the
// scenarios rank 0 sends, run the cells it sends with OpenMP inside, answer each with
// its results (or the error it threw), and return the exit code rank 0 stops them with.
#pragma once

namespace hydroride::cluster::mpi {

int serve_cells(int rank);

}  // namespace hydroride::cluster::mpi
