# hydroride::core: the physics and the simulator. Plain value types in and out; it knows
# nothing of files, the command line or the optimisers.
file(GLOB HYDRORIDE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hydroride_core ${HYDRORIDE_CORE_SOURCES})
add_library(hydroride::core ALIAS hydroride_core)
target_include_directories(hydroride_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hydroride_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX hydroride_build_flags)
# A block of candidates fills the widest vector registers the CPU has; the compiler
# prefers narrower ones unless told, and scalar code is better left with its default.
if(HYDRORIDE_NATIVE AND NOT HYDRORIDE_SANITIZE)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/kernel_block.cpp PROPERTIES
    COMPILE_OPTIONS -mprefer-vector-width=512)
endif()
