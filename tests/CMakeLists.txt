# Tests: ctest labels unit, verification, regression, stability.
# MPI-relevant tests run again under mpirun -np 2.
find_package(GTest REQUIRED)

find_program(MPIEXEC_BIN NAMES mpirun mpiexec REQUIRED)

# lcefsi_add_test(NAME name COMMAND exe args... LABELS l... [NP n...] [TIMEOUT s])
# Registers name (serial) and name_np<n> for each n in NP.
function(lcefsi_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "COMMAND;LABELS;NP;ENV" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_test(NAME ${T_NAME} COMMAND ${T_COMMAND})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}"
    TIMEOUT ${T_TIMEOUT} ENVIRONMENT "${LCEFSI_MPI_ENV};${T_ENV}")
  foreach(np ${T_NP})
    add_test(NAME ${T_NAME}_np${np}
      COMMAND ${MPIEXEC_BIN} -np ${np} ${T_COMMAND})
    set_tests_properties(${T_NAME}_np${np} PROPERTIES
      LABELS "${T_LABELS};mpi" TIMEOUT ${T_TIMEOUT}
      ENVIRONMENT "${LCEFSI_MPI_ENV};${T_ENV}" PROCESSORS ${np})
  endforeach()
endfunction()

add_subdirectory(unit)
add_subdirectory(verification)
add_subdirectory(stability)
add_subdirectory(regression)
