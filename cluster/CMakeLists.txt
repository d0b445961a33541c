# hydroride::cluster: where batches of runs are evaluated. Always: the cell executor
# interface, the local (OpenMP) executor and the codec of what crosses between ranks.
# With HYDRORIDE_MPI: the MPI executor of rank 0, the workers' service and the launcher;
# without it, a launcher that just runs the command, so nothing needs MPI.
set(HYDRORIDE_CLUSTER_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/cell_executor.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/codec.cpp)
if(HYDRORIDE_MPI)
  file(GLOB HYDRORIDE_CLUSTER_MPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/mpi/*.cpp)
  list(APPEND HYDRORIDE_CLUSTER_SOURCES ${HYDRORIDE_CLUSTER_MPI_SOURCES})
else()
  list(APPEND HYDRORIDE_CLUSTER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/launch_local.cpp)
endif()
add_library(hydroride_cluster ${HYDRORIDE_CLUSTER_SOURCES})
add_library(hydroride::cluster ALIAS hydroride_cluster)
target_include_directories(hydroride_cluster PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hydroride_cluster PUBLIC hydroride_core)
if(HYDRORIDE_MPI)
  target_link_libraries(hydroride_cluster PRIVATE MPI::MPI_CXX)
endif()
