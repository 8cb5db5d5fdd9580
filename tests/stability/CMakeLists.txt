# Stability: hard cases stay numerically stable or stop with a diagnosis.
add_executable(stability_tests ../unit/main.cpp test_newmark_large_dt.cpp
  test_fluid_large_dt.cpp)
target_link_libraries(stability_tests PRIVATE lcefsi::lcefsi GTest::gtest)
lcefsi_add_test(NAME stability_newmark LABELS stability
  COMMAND $<TARGET_FILE:stability_tests> --gtest_filter=StabilityNewmark.*)
add_test(NAME stability_fluid_unconvergeable_step
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unconvergeable_step.sh $<TARGET_FILE:lcefsi>
          ${PROJECT_SOURCE_DIR}/scenes/cylinder_re100.toml
          ${CMAKE_CURRENT_BINARY_DIR}/unconvergeable)
set_tests_properties(stability_fluid_unconvergeable_step PROPERTIES
  LABELS stability ENVIRONMENT "${LCEFSI_MPI_ENV}")
lcefsi_add_test(NAME stability_fluid_large_dt LABELS stability
  COMMAND $<TARGET_FILE:stability_tests> --gtest_filter=StabilityFluid.*)
add_test(NAME stability_fluid_far_field_sign_change
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/far_field_sign_change.sh $<TARGET_FILE:lcefsi>
          ${PROJECT_SOURCE_DIR}/scenes/plate_heave.toml
          ${CMAKE_CURRENT_BINARY_DIR}/far_field_sign_change)
set_tests_properties(stability_fluid_far_field_sign_change PROPERTIES
  LABELS stability ENVIRONMENT "${LCEFSI_MPI_ENV}")
# Hard coupled cases of the film in air: 1 Pa, 10 atm, a 40 % swing, ten
# times the time step, a film a hundred times lighter under each
# acceleration: stable with finite outputs or a diagnosed stop, no NaN in
# any output, never a hang.
add_test(NAME stability_hard_film_cases
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hard_film_cases.sh $<TARGET_FILE:lcefsi>
          ${PROJECT_SOURCE_DIR}/scenes/film_air.toml
          ${CMAKE_CURRENT_BINARY_DIR}/hard_film_cases)
set_tests_properties(stability_hard_film_cases PROPERTIES
  LABELS stability ENVIRONMENT "${LCEFSI_MPI_ENV}")
