# Regression: short runs of the scenes and demos, compared with tables and
# across MPI layouts.
add_test(NAME regression_film_vacuum_mpi_same_answer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_same_answer.sh $<TARGET_FILE:lcefsi>
          ${PROJECT_SOURCE_DIR}/scenes/film_default.toml
          ${CMAKE_CURRENT_BINARY_DIR}/film_mpi)
set_tests_properties(regression_film_vacuum_mpi_same_answer PROPERTIES
  LABELS "regression;mpi" PROCESSORS 2 ENVIRONMENT "${LCEFSI_MPI_ENV}")
