# The git commit the build comes from, taken when CMake configures (a clone without git,
# or a source tarball, says "unknown"), and a generated header that carries it with the
# project's version. Only studies/src/version.cpp includes the header, so a new commit
# recompiles one file.
find_package(Git QUIET)
set(HYDRORIDE_COMMIT "unknown")
if(GIT_FOUND)
  execute_process(
    COMMAND ${GIT_EXECUTABLE} describe --always --dirty
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE described
    OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE git_status
    ERROR_QUIET)
  if(git_status EQUAL 0 AND NOT described STREQUAL "")
    set(HYDRORIDE_COMMIT "${described}")
  endif()
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/build_version.hpp.in
  ${PROJECT_BINARY_DIR}/generated/hydroride_build_version.hpp @ONLY)
