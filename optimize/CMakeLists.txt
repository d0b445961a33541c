# The drivers of the core, a folder and a library each, every one with its headers under
# include/hydroride/optimize/<driver>/:
#   common/  what the drivers share: the design problem (the one batch evaluator), the
#            study spec, scores, the evaluation log and resume, NLopt searches,
#            space-filling designs, held-out validation, run directories;
#   study/   `hydroride optimize`: NLopt design studies and their reports;
#   pareto/  `hydroride pareto`: fronts, their archive, hypervolume and spread, NSGA-II peer;
#   fit/     `hydroride fit` and `bench-data`: Ceres damper fits (the only Ceres user).
# common depends on hydroride::core, ::cluster and ::studies, never the reverse; a driver
# depends on common and on no other driver.

if(TARGET NLopt::nlopt)
  set(HYDRORIDE_NLOPT NLopt::nlopt)
else()
  set(HYDRORIDE_NLOPT NLopt::nlopt_cxx)
endif()

# hydroride_optimize_<name>: the sources in <name>/src, the headers in <name>/include.
function(hydroride_driver_library name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src/*.cpp)
  list(REMOVE_ITEM sources ${ARGN})
  add_library(hydroride_optimize_${name} ${sources})
  add_library(hydroride::optimize_${name} ALIAS hydroride_optimize_${name})
  target_include_directories(hydroride_optimize_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endfunction()

hydroride_driver_library(common)
target_link_libraries(hydroride_optimize_common PUBLIC hydroride_core hydroride_cluster hydroride_studies
  ${HYDRORIDE_NLOPT})

hydroride_driver_library(study)
target_link_libraries(hydroride_optimize_study PUBLIC hydroride_optimize_common)

# The NSGA-II peer comes in two sources: on pagmo2, or a stand-in that says it is absent.
if(HYDRORIDE_HAVE_PAGMO)
  hydroride_driver_library(pareto ${CMAKE_CURRENT_SOURCE_DIR}/pareto/src/nsga2_peer_without_pagmo.cpp)
  target_link_libraries(hydroride_optimize_pareto PRIVATE Pagmo::pagmo)
  target_compile_definitions(hydroride_optimize_pareto PUBLIC HYDRORIDE_HAVE_PAGMO=1)
else()
  hydroride_driver_library(pareto ${CMAKE_CURRENT_SOURCE_DIR}/pareto/src/nsga2_peer.cpp)
endif()
target_link_libraries(hydroride_optimize_pareto PUBLIC hydroride_optimize_common)

hydroride_driver_library(fit)
target_link_libraries(hydroride_optimize_fit PUBLIC hydroride_optimize_common Ceres::ceres)

# Every driver, for the programs that offer them all (the app, the tests, Python).
add_library(hydroride_optimize INTERFACE)
add_library(hydroride::optimize ALIAS hydroride_optimize)
target_link_libraries(hydroride_optimize INTERFACE hydroride_optimize_common hydroride_optimize_study
  hydroride_optimize_pareto hydroride_optimize_fit)

# uq/: `hydroride sensitivity` and `uncertainty` on OpenTURNS (hydroride_uq, not part of
# hydroride_optimize: only the app, the Python module and their tests link OpenTURNS).
add_subdirectory(uq)
