// The build without MPI: every process runs alone.
#include "hydroride/cluster/launch.hpp"

namespace hydroride::cluster {

int run_main(int argc, char** argv, CommandMain command_main) {
  LocalExecutor executor;
  return command_main(argc, argv, executor);
}

}  // namespace hydroride::cluster
