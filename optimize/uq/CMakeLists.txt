# hydroride::uq: sensitivity (Morris, Sobol) and uncertainty propagation over the design
# problem, on OpenTURNS' distributions, designs of experiments and estimators.
file(GLOB HYDRORIDE_UQ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hydroride_uq ${HYDRORIDE_UQ_SOURCES})
add_library(hydroride::uq ALIAS hydroride_uq)
target_include_directories(hydroride_uq PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hydroride_uq PUBLIC hydroride_optimize_common OT)
