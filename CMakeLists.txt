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
option(HYDRORIDE_NATIVE "Tune the code for the CPU it is built on (-march=native)" ON)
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

# Warnings and floating-point rules shared by every target of the project.
add_library(hydroride_build_flags INTERFACE)
target_compile_options(hydroride_build_flags INTERFACE
  -Wall -Wextra -Wpedantic
  # No fused multiply-add contraction by the compiler: a candidate's arithmetic must not
  # depend on whether the compiler vectorised the loop it sits in (bitwise determinism).
  # The kernel fuses where it says so, with explicit std::fma calls: fma is correctly
  # rounded, so those give the same bits scalar or at any vector width (vfmadd with
  # -march=native, libm's fma elsewhere; each build's results are self-consistent).
  -ffp-contract=off
  # sqrt never sets errno, so a loop over candidates that takes square roots has no
  # branch to a library call and vectorises (the values are the same IEEE roots).
  -fno-math-errno
  # GCC 12 reports false "may be used uninitialized" inside its own AVX-512 intrinsic
  # headers when Eigen's dense code is built with -march=native.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
if(HYDRORIDE_NATIVE AND NOT HYDRORIDE_SANITIZE)
  # A block of 8 candidates fills one 512-bit register where the CPU has them.
  target_compile_options(hydroride_build_flags INTERFACE -march=native)
endif()
if(HYDRORIDE_SANITIZE)
  target_compile_options(hydroride_build_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(hydroride_build_flags INTERFACE -fsanitize=address,undefined)
endif()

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

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS hydroride_core hydroride_cluster hydroride_studies hydroride_optimize_common
  hydroride_optimize_study hydroride_optimize_pareto hydroride_optimize_fit hydroride_optimize
  hydroride_uq
  hydroride_build_flags hydroride
  EXPORT hydrorideTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY core/include/ cluster/include/ studies/include/ optimize/common/include/
  optimize/study/include/ optimize/pareto/include/ optimize/fit/include/ optimize/uq/include/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT hydrorideTargets NAMESPACE hydroride::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hydroride)
configure_package_config_file(cmake/hydrorideConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/hydrorideConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hydroride)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hydrorideConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hydrorideConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/hydrorideConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hydroride)
