# The `hydroride` Python module (pybind11): python/hydroride_module.cpp binds the thin
# facade python/study_facade.hpp, the one place that calls the study loader and the
# optimiser's evaluator. Built into build/python/, so
#   PYTHONPATH=build/python /usr/bin/python3 -c "import hydroride"
# works from the build tree; `cmake --install` puts it in Python's site directory.
#
# Debian's interpreter, the one that has numpy, scipy and matplotlib from apt (a pyenv
# or venv python3 first on PATH would have neither, nor these headers).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "pybind11 or Python 3's headers not found: the Python module is left out "
                 "(scripts/setup.sh installs pybind11-dev and python3-dev)")
  return()
endif()

# The libraries go into a shared object: position-independent code (the same arithmetic,
# so the same bits as the command line's).
set_target_properties(hydroride_core hydroride_cluster hydroride_studies hydroride_optimize_common hydroride_uq
  PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(hydroride_python_facade STATIC study_facade.cpp study_samples.cpp)
set_target_properties(hydroride_python_facade PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hydroride_python_facade PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hydroride_python_facade PUBLIC hydroride_optimize_common hydroride_uq hydroride_studies)

pybind11_add_module(hydroride_python MODULE hydroride_module.cpp)
target_link_libraries(hydroride_python PRIVATE hydroride_python_facade)
set_target_properties(hydroride_python PROPERTIES
  OUTPUT_NAME hydroride
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)

# The C++ side of scripts/bench_python.py: the same batch through the facade, no Python.
add_executable(hydroride_python_bench bench_evaluate.cpp)
target_link_libraries(hydroride_python_bench PRIVATE hydroride_python_facade)
set_target_properties(hydroride_python_bench PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)

# Where this Python looks for modules under the install prefix (Debian: the posix_local
# scheme's lib/python3.X/dist-packages, which /usr/local/... is on sys.path).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
    "import os, sysconfig; p = sysconfig.get_path('platlib', vars={'platbase': '/P', 'base': '/P'}); r = os.path.relpath(p, '/P'); print(r[len('local/'):] if r.startswith('local/') else r)"
  OUTPUT_VARIABLE HYDRORIDE_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(HYDRORIDE_PYTHON_INSTALL_DIR "${HYDRORIDE_PYTHON_SITE}" CACHE STRING
  "Where `cmake --install` puts the Python module, relative to the install prefix")
install(TARGETS hydroride_python LIBRARY DESTINATION ${HYDRORIDE_PYTHON_INSTALL_DIR})

if(HYDRORIDE_BUILD_TESTS)
  enable_testing()
  # Plain unittest with Debian's python3 (no pip): one ctest test per file, so they run
  # in parallel; each writes only into its own scratch directory.
  set(HYDRORIDE_PYTHON_ENV
    PYTHONPATH=${PROJECT_BINARY_DIR}/python
    HYDRORIDE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    HYDRORIDE_BINARY=$<TARGET_FILE:hydroride>
    HYDRORIDE_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch
    MPLBACKEND=Agg)
  file(GLOB HYDRORIDE_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${HYDRORIDE_PYTHON_TESTS})
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python_${name}
      COMMAND ${Python3_EXECUTABLE} -m unittest -v ${name}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${HYDRORIDE_PYTHON_ENV}" TIMEOUT 600)
  endforeach()
  # The two examples, with small settings, writing into a scratch directory.
  set(HYDRORIDE_EXAMPLES ${PROJECT_SOURCE_DIR}/scripts/examples)
  add_test(NAME python_example_tune_skyhook_scipy
    COMMAND ${Python3_EXECUTABLE} ${HYDRORIDE_EXAMPLES}/tune_skyhook_scipy.py --quick
            --out ${CMAKE_CURRENT_BINARY_DIR}/scratch/example_tune)
  add_test(NAME python_example_plot_run
    COMMAND ${Python3_EXECUTABLE} ${HYDRORIDE_EXAMPLES}/plot_run.py --quick
            --out ${CMAKE_CURRENT_BINARY_DIR}/scratch/example_plot/run.png)
  set_tests_properties(python_example_tune_skyhook_scipy python_example_plot_run PROPERTIES
    ENVIRONMENT "${HYDRORIDE_PYTHON_ENV}" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 600)
endif()
