// The build without MPI: every process runs alone.
#include "hydroride/cluster/launch.hpp"

namespace hydroride::cluster {

int run_main(int argc, char** argv, int (*command_main)(int, char**)) { return command_main(argc, argv); }

}  // namespace hydroride::cluster
