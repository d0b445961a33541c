# hydroride: design tool for semi-active hydro-pneumatic suspensions of mining trucks.
cmake_minimum_required(VERSION 3.22)
project(hydroride VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HYDRORIDE_BUILD_TESTS "Build the Catch2 test suite" ON)
option(HYDRORIDE_NATIVE "Build for the CPU it is built on only (-march=native), one kernel path" OFF)
option(HYDRORIDE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HYDRORIDE_WITH_PAGMO "Build the NSGA-II peer of the Pareto fronts on pagmo2 (if found)" ON)
option(HYDRORIDE_MPI "Spread batches over MPI ranks under mpirun / srun (needs an MPI library)" OFF)
option(HYDRORIDE_PYTHON "Build the `hydroride` Python module (if pybind11 and Python 3's headers are found)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# Boost.Math (headers only): Student's t and normal quantiles for the scenario-set intervals.
find_package(Boost REQUIRED)
# OpenTURNS: distributions, designs of experiments and Sobol estimators of `sensitivity`
# and `uncertainty` (optimize/uq).
find_package(OpenTURNS REQUIRED)
set(HYDRORIDE_HAVE_PAGMO OFF)
if(HYDRORIDE_WITH_PAGMO)
  find_package(Pagmo CONFIG QUIET)
  if(Pagmo_FOUND)
    set(HYDRORIDE_HAVE_PAGMO ON)
  else()
    message(STATUS "pagmo2 not found: the NSGA-II peer of the Pareto fronts is left out")
  endif()
endif()
if(HYDRORIDE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(HYDRORIDE_FIND_MPI "find_dependency(MPI COMPONENTS CXX)")
endif()

# Warnings and floating-point rules for every target built here (directory-wide, so they
# never reach a project that uses the installed package).
add_compile_options(
  -Wall -Wextra -Wpedantic
  # No fused multiply-add contraction by the compiler: a candidate's arithmetic must not
  # depend on whether the compiler vectorised the loop it sits in (bitwise determinism).
  # The kernel fuses where it says so, with explicit std::fma calls: fma is correctly
  # rounded, so those give the same bits scalar or at any vector width, and on every
  # kernel path (vfmadd on x86-64-v3/v4, libm's exact fma on x86-64-v2).
  -ffp-contract=off
  # sqrt never sets errno, so a loop over candidates that takes square roots has no
  # branch to a library call and vectorises (the values are the same IEEE roots).
  -fno-math-errno
  # GCC 12 reports false "may be used uninitialized" inside its own AVX-512 intrinsic
  # headers when Eigen's dense code is built for AVX-512.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
# The instruction set: everything is built for the portable baseline, except the batched
# kernel's objects, built once per path (core/CMakeLists.txt sets their
# HYDRORIDE_KERNEL_MARCH) and chosen at run time. HYDRORIDE_NATIVE builds everything, and
# one kernel path, for this machine's CPU only.
if(HYDRORIDE_NATIVE AND NOT HYDRORIDE_SANITIZE)
  set(HYDRORIDE_BASELINE_MARCH native)
else()
  set(HYDRORIDE_BASELINE_MARCH x86-64-v2)
endif()
add_compile_options("-march=$<IF:$<BOOL:$<TARGET_PROPERTY:HYDRORIDE_KERNEL_MARCH>>,$<TARGET_PROPERTY:HYDRORIDE_KERNEL_MARCH>,${HYDRORIDE_BASELINE_MARCH}>")
if(HYDRORIDE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Before the targets: their INSTALL_INTERFACE include directories name CMAKE_INSTALL_INCLUDEDIR.
include(GNUInstallDirs)

# The reference truck ships as a data file and is also compiled into the binary, so
# `hydroride` works with no file at hand; one source of truth for both.
set(HYDRORIDE_REFERENCE_TRUCK "${CMAKE_CURRENT_SOURCE_DIR}/studies/reference_truck.toml")

add_subdirectory(core)
add_subdirectory(cluster)
add_subdirectory(studies)
add_subdirectory(optimize)
add_subdirectory(app)
# ASan in a Python extension would need the runtime LD_PRELOADed into python3: the
# sanitizer build leaves the module out.
if(HYDRORIDE_PYTHON AND NOT HYDRORIDE_SANITIZE)
  add_subdirectory(python)
endif()

if(HYDRORIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HYDRORIDE_MPI)
  enable_testing()
  add_subdirectory(tests/mpi)
endif()

include(CMakePackageConfigHelpers)
# `install` (and CPack) installs what is built; it does not build the whole tree (the
# test programs) first. scripts/package.sh builds what the package holds.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
# The installed package: one export set per component, so a project that asks only for
# `core` loads only core's targets and finds only core's dependencies
# (cmake/hydrorideConfig.cmake.in). A consumer's targets are hydroride::<component
# target> (hydroride::core, hydroride::optimize_common, ...), the in-tree ALIAS names.
set(HYDRORIDE_COMPONENT_core hydroride_core)
set(HYDRORIDE_COMPONENT_cluster hydroride_cluster)
set(HYDRORIDE_COMPONENT_studies hydroride_studies)
set(HYDRORIDE_COMPONENT_optimize hydroride_optimize_common hydroride_optimize_study hydroride_optimize_pareto)
set(HYDRORIDE_COMPONENT_fit hydroride_optimize_fit)
set(HYDRORIDE_COMPONENT_uq hydroride_uq)
set(HYDRORIDE_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hydroride)
foreach(component core cluster studies optimize fit uq)
  foreach(target ${HYDRORIDE_COMPONENT_${component}})
    string(REGEX REPLACE "^hydroride_" "" export_name ${target})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  endforeach()
  install(TARGETS ${HYDRORIDE_COMPONENT_${component}} EXPORT hydroride_${component}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT hydroride_${component} NAMESPACE hydroride:: FILE hydroride_${component}Targets.cmake
    DESTINATION ${HYDRORIDE_PACKAGE_DIR})
endforeach()
install(TARGETS hydroride RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The public headers; the few that only the optimiser's own sources include are left out.
install(DIRECTORY core/include/ cluster/include/ studies/include/ optimize/common/include/
  optimize/study/include/ optimize/pareto/include/ optimize/fit/include/ optimize/uq/include/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  PATTERN run_context.hpp EXCLUDE PATTERN spec_reading.hpp EXCLUDE PATTERN report_writing.hpp EXCLUDE)
configure_package_config_file(cmake/hydrorideConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/hydrorideConfig.cmake
  INSTALL_DESTINATION ${HYDRORIDE_PACKAGE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hydrorideConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hydrorideConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/hydrorideConfigVersion.cmake
  DESTINATION ${HYDRORIDE_PACKAGE_DIR})
# share/hydroride: what the installed program runs and plots: the studies (with the
# reference truck, studies/reference_truck.toml) and the plot scripts. The program finds
# a study there by its bare name (studies/src/installed_data.cpp).
install(DIRECTORY studies/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hydroride/studies
  FILES_MATCHING PATTERN "*.toml" PATTERN "*.csv" PATTERN "*.md" PATTERN include EXCLUDE PATTERN src EXCLUDE)
install(DIRECTORY scripts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hydroride/scripts
  FILES_MATCHING PATTERN "plot_*.py" PATTERN examples EXCLUDE)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
include(cmake/package.cmake)
