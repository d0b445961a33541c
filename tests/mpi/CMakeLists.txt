# The runs under mpirun (HYDRORIDE_MPI builds): byte-identical files against the
# one-process run, a bad study, a failing rank. They need only the hydroride binary, so
# scripts/test.sh --mpi builds that alone (HYDRORIDE_BUILD_TESTS=OFF) and runs these.
find_program(HYDRORIDE_MPIRUN NAMES mpirun mpiexec REQUIRED)
set(HYDRORIDE_MPI_TESTS ${CMAKE_CURRENT_SOURCE_DIR})
set(HYDRORIDE_TINY_STUDY ${CMAKE_CURRENT_SOURCE_DIR}/tiny_study.toml)

# One command of a study, alone and under `mpirun -np 2` and `-np 3`: the same files,
# with cells run on the other ranks. Tests mpi_<name>_np2 and _np3.
function(hydroride_mpi_same_outputs name command study)
  foreach(np 2 3)
    add_test(NAME mpi_${name}_np${np}
      COMMAND ${HYDRORIDE_MPI_TESTS}/same_outputs.sh $<TARGET_FILE:hydroride> ${np} ${command} ${study} ${ARGN})
    set_tests_properties(mpi_${name}_np${np} PROPERTIES LABELS mpi TIMEOUT 600)
  endforeach()
endfunction()

hydroride_mpi_same_outputs(simulate simulate ${HYDRORIDE_TINY_STUDY})
hydroride_mpi_same_outputs(optimize optimize ${HYDRORIDE_TINY_STUDY})
hydroride_mpi_same_outputs(pareto pareto ${HYDRORIDE_TINY_STUDY})
# Sobol and Morris, and propagation, on a 3 s road: the same indices and moments.
set(HYDRORIDE_TINY_UQ_STUDY ${CMAKE_CURRENT_SOURCE_DIR}/tiny_uq_study.toml)
hydroride_mpi_same_outputs(sensitivity sensitivity ${HYDRORIDE_TINY_UQ_STUDY})
hydroride_mpi_same_outputs(uncertainty uncertainty ${HYDRORIDE_TINY_UQ_STUDY})
# A spectral study: its cells are the linear model's, spread over the ranks like the
# simulator's (the shipped screen, 898 designs on 3 scenarios, with the time-domain
# confirmation of its best designs).
hydroride_mpi_same_outputs(screen_spectral optimize ${PROJECT_SOURCE_DIR}/studies/screen_spectral.toml)

foreach(np 2 3)
  add_test(NAME mpi_bad_study_np${np} COMMAND ${HYDRORIDE_MPI_TESTS}/bad_study.sh $<TARGET_FILE:hydroride> ${np})
  set_tests_properties(mpi_bad_study_np${np} PROPERTIES LABELS mpi TIMEOUT 120)
endforeach()
# A rank fails mid-run; resumed alone, and resumed under MPI.
add_test(NAME mpi_failing_rank_np2_resume_alone
  COMMAND ${HYDRORIDE_MPI_TESTS}/failing_rank.sh $<TARGET_FILE:hydroride> 2 1 ${HYDRORIDE_TINY_STUDY})
add_test(NAME mpi_failing_rank_np3_resume_np3
  COMMAND ${HYDRORIDE_MPI_TESTS}/failing_rank.sh $<TARGET_FILE:hydroride> 3 3 ${HYDRORIDE_TINY_STUDY})
set_tests_properties(mpi_failing_rank_np2_resume_alone mpi_failing_rank_np3_resume_np3 PROPERTIES
  LABELS mpi TIMEOUT 300)
