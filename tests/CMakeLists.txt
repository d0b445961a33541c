# Catch2 v2 tests; one executable per area so ctest can run them in parallel.
find_package(Catch2 2 REQUIRED)
include(Catch)
add_library(hydroride_test_main OBJECT test_main.cpp)
target_link_libraries(hydroride_test_main PUBLIC Catch2::Catch2)
file(GLOB HYDRORIDE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM HYDRORIDE_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp)
foreach(source ${HYDRORIDE_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE hydroride_test_main hydroride_optimize hydroride_studies Catch2::Catch2)
  target_compile_definitions(${name} PRIVATE
    HYDRORIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HYDRORIDE_BINARY="$<TARGET_FILE:hydroride>")
  add_dependencies(${name} hydroride)
  catch_discover_tests(${name} PROPERTIES TIMEOUT 600)
endforeach()
# Every writing command under a file-size limit: one line naming the file, exit code 2.
add_test(NAME full_disk COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.sh $<TARGET_FILE:hydroride> ${PROJECT_SOURCE_DIR})
set_tests_properties(full_disk PROPERTIES TIMEOUT 600)
# docs/commands.md's reference is the binary's own help (scripts/commands_doc.sh).
add_test(NAME commands_reference COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/commands_doc.sh --check $<TARGET_FILE:hydroride>)
# The sensitivity and uncertainty tests need the UQ library (OpenTURNS), and so does the
# test of enum names, for the Sobol estimators'.
foreach(name test_uq_indices test_uq_statistics test_uq_model test_uq_cli test_enum_names)
  target_link_libraries(${name} PRIVATE hydroride_uq)
endforeach()
# The plot scripts of scripts/ on tiny inputs, with Debian's python3 (scripts/setup.sh
# installs matplotlib there) and the Agg backend; plot_rainflow.py runs this hydroride.
add_test(NAME plot_scripts COMMAND /usr/bin/python3 -m unittest -v test_plot_scripts
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/plots)
set_tests_properties(plot_scripts PROPERTIES
  ENVIRONMENT "HYDRORIDE=$<TARGET_FILE:hydroride>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 600)
# The manual (docs/): the generated references equal what the binary prints, the site
# builds strictly with every internal link and anchor resolved, and no tracked file
# cites anything outside the repository.
add_test(NAME docs_reference COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_reference.sh $<TARGET_FILE:hydroride>
                                     ${PROJECT_SOURCE_DIR})
add_test(NAME docs_site COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/docs.sh ${CMAKE_BINARY_DIR}/docs-test/site)
add_test(NAME no_outside_citations COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_outside_citations.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_site PROPERTIES TIMEOUT 300)

# Kernel paths (core/src/kernel_dispatch.cpp). The suite above runs on the widest path this
# CPU has; the programs that run the batched kernel itself (label `kernel`: its block
# widths against the reference loop and lone runs, the closed forms the simulator meets,
# the fatigue passes with and without the AVX-512 intrinsics) run again once per lower
# path, forced by HYDRORIDE_KERNEL. The rest of the suite (files, the optimisers, the CLI)
# runs baseline code whatever the path, so repeating it would test nothing new.
set(HYDRORIDE_KERNEL_TESTS test_batch_kernel test_body_point_fatigue test_frame_loads test_quarter_car
  test_integration test_vehicle)
if(NOT HYDRORIDE_KERNEL_PATHS STREQUAL "native")
  foreach(path v3 v2)
    foreach(name ${HYDRORIDE_KERNEL_TESTS})
      add_test(NAME ${name}[kernel=${path}] COMMAND ${name})
      set_tests_properties(${name}[kernel=${path}] PROPERTIES ENVIRONMENT HYDRORIDE_KERNEL=${path}
        LABELS kernel TIMEOUT 600)
    endforeach()
  endforeach()
  # The shipped paper study, byte for byte, on every path; and the variable's refusals.
  add_test(NAME kernel_paths COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kernel_paths.sh
    $<TARGET_FILE:hydroride> ${PROJECT_SOURCE_DIR})
  set_tests_properties(kernel_paths PROPERTIES LABELS kernel TIMEOUT 600)
endif()
# No path's objects share a symbol with another's or with the baseline (kernel_isa.hpp).
# Checked on the optimised build, the one that is installed and packaged. The sanitizer
# build inlines less, and its kernel objects define std::vector<double> members weakly
# (a copy per path the linker may pick for any caller): harmless on the machine that
# builds and runs it, which has every path, but not a build to hand to another CPU.
if(NOT HYDRORIDE_SANITIZE)
  foreach(path ${HYDRORIDE_KERNEL_PATHS})
    add_test(NAME kernel_symbols_${path} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kernel_symbols.sh ${CMAKE_NM}
      isa_${path} $<TARGET_OBJECTS:hydroride_kernel_${path}> COMMAND_EXPAND_LISTS)
    set_tests_properties(kernel_symbols_${path} PROPERTIES LABELS kernel)
  endforeach()
endif()
# The installed-elsewhere case: the program under qemu-user as an AVX2 and an SSE4.2 CPU
# (not with the sanitizers, whose shadow memory qemu-user's address space does not hold).
find_program(HYDRORIDE_QEMU qemu-x86_64)
if(HYDRORIDE_QEMU AND NOT HYDRORIDE_KERNEL_PATHS STREQUAL "native" AND NOT HYDRORIDE_SANITIZE)
  add_test(NAME kernel_qemu COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kernel_qemu.sh $<TARGET_FILE:hydroride>
    ${PROJECT_SOURCE_DIR} ${HYDRORIDE_QEMU})
  set_tests_properties(kernel_qemu PROPERTIES LABELS kernel TIMEOUT 900)
endif()
