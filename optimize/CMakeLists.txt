# hydroride::optimize: the drivers of the core: NLopt design studies, Ceres damper fits
# and Pareto fronts. It depends on hydroride::core, never the reverse.
file(GLOB HYDRORIDE_OPTIMIZE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The NSGA-II peer comes in two sources: on pagmo2, or a stand-in that says it is absent.
if(HYDRORIDE_HAVE_PAGMO)
  list(REMOVE_ITEM HYDRORIDE_OPTIMIZE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/nsga2_peer_without_pagmo.cpp)
else()
  list(REMOVE_ITEM HYDRORIDE_OPTIMIZE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/nsga2_peer.cpp)
endif()
add_library(hydroride_optimize ${HYDRORIDE_OPTIMIZE_SOURCES})
add_library(hydroride::optimize ALIAS hydroride_optimize)
target_include_directories(hydroride_optimize PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
if(TARGET NLopt::nlopt)
  set(HYDRORIDE_NLOPT NLopt::nlopt)
else()
  set(HYDRORIDE_NLOPT NLopt::nlopt_cxx)
endif()
target_link_libraries(hydroride_optimize PUBLIC hydroride_core hydroride_cluster hydroride_studies
  ${HYDRORIDE_NLOPT} Ceres::ceres)
if(HYDRORIDE_HAVE_PAGMO)
  target_link_libraries(hydroride_optimize PRIVATE Pagmo::pagmo)
  target_compile_definitions(hydroride_optimize PUBLIC HYDRORIDE_HAVE_PAGMO=1)
endif()
add_subdirectory(uq)
