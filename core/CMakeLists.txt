# hydroride::core: the physics and the simulator. Plain value types in and out; it knows
# nothing of files, the command line or the optimisers.
file(GLOB HYDRORIDE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
set(HYDRORIDE_KERNEL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/kernel_block.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/kernel_lone.cpp)
list(REMOVE_ITEM HYDRORIDE_CORE_SOURCES ${HYDRORIDE_KERNEL_SOURCES})
add_library(hydroride_core ${HYDRORIDE_CORE_SOURCES})
add_library(hydroride::core ALIAS hydroride_core)
target_include_directories(hydroride_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hydroride_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

# The batched kernel, built once per path (name and -march), each in a namespace of its own
# (isa_<name>, kernel_isa.hpp) so that no inline function or template of one path can stand
# in for another's at link time; kernel_dispatch.cpp picks one at run time
# (docs/architecture.md, "Kernel paths"). test_kernel_symbols checks the namespaces hold.
if(HYDRORIDE_NATIVE AND NOT HYDRORIDE_SANITIZE)
  set(HYDRORIDE_KERNEL_PATHS native)
  set(HYDRORIDE_KERNEL_MARCH_native native)
else()
  set(HYDRORIDE_KERNEL_PATHS v4 v3 v2)  # widest first: the order dispatch tries them in
  foreach(path ${HYDRORIDE_KERNEL_PATHS})
    set(HYDRORIDE_KERNEL_MARCH_${path} x86-64-${path})
  endforeach()
endif()
set(HYDRORIDE_KERNEL_PATHS ${HYDRORIDE_KERNEL_PATHS} PARENT_SCOPE)
foreach(path ${HYDRORIDE_KERNEL_PATHS})
  set(target hydroride_kernel_${path})
  add_library(${target} OBJECT ${HYDRORIDE_KERNEL_SOURCES})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${target} PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX)
  target_compile_definitions(${target} PRIVATE HYDRORIDE_KERNEL_ISA=isa_${path})
  set_target_properties(${target} PROPERTIES HYDRORIDE_KERNEL_MARCH ${HYDRORIDE_KERNEL_MARCH_${path}}
    POSITION_INDEPENDENT_CODE ON)
  target_sources(hydroride_core PRIVATE $<TARGET_OBJECTS:${target}>)
endforeach()
# A block of candidates fills the widest vector registers the path has; the compiler
# prefers narrower ones unless told, and the lone (scalar) kernel is better left with its
# default.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/kernel_block.cpp PROPERTIES
  COMPILE_OPTIONS -mprefer-vector-width=512)
if(HYDRORIDE_KERNEL_PATHS STREQUAL "native")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/kernel_dispatch.cpp PROPERTIES
    COMPILE_DEFINITIONS HYDRORIDE_KERNEL_NATIVE=1)
endif()
