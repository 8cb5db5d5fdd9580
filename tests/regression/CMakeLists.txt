# Regression: short runs of the scenes and demos, compared with tables and
# across MPI layouts.
add_test(NAME regression_film_vacuum_mpi_same_answer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_same_answer.sh $<TARGET_FILE:lcefsi>
          ${PROJECT_SOURCE_DIR}/scenes/film_default.toml
          ${CMAKE_CURRENT_BINARY_DIR}/film_mpi)
set_tests_properties(regression_film_vacuum_mpi_same_answer PROPERTIES
  LABELS "regression;mpi" PROCESSORS 2 ENVIRONMENT "${LCEFSI_MPI_ENV}")

# The tapered film on the FE plate, distributed over 2 ranks: the same
# frequencies and response to 1e-7 (measured 1e-8: the eigensolver's 1e-12
# and the direct solves' round-off).
add_test(NAME regression_film_fe_mpi_same_answer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_same_answer.sh $<TARGET_FILE:lcefsi>
          ${PROJECT_SOURCE_DIR}/scenes/film_tapered.toml
          ${CMAKE_CURRENT_BINARY_DIR}/film_fe_mpi)
set_tests_properties(regression_film_fe_mpi_same_answer PROPERTIES
  LABELS "regression;mpi" PROCESSORS 2
  ENVIRONMENT "${LCEFSI_MPI_ENV};LCEFSI_RTOL=1e-7")

# Wall's flap, coupled, on 2 ranks: the film's tip and the fluid's work on
# it as on 1 rank, to the tolerances the steps are solved to. The ADI lines
# cut at the subdomain boundary change the fluid's iterates, not its
# converged answer: at a fluid drop of 1e-3 the two runs differ by 0.2-1.4 %,
# at 1e-6 by 3e-5; 1e-5 (3 steps) is asked here, compared at 1e-3.
add_test(NAME regression_flap_mpi_same_answer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_same_answer.sh $<TARGET_FILE:lcefsi>
          ${PROJECT_SOURCE_DIR}/scenes/wall_flap.toml
          ${CMAKE_CURRENT_BINARY_DIR}/flap_mpi --set time.end=0.015
          --set output.analysis_start=0.0075
          --set "fluid.grid.cells=[78,1,48]" --set time.dt=5e-3
          --set fluid.subiteration_tolerance=1e-5 --set coupling.tolerance=1e-7
          --set fluid.startup_subiterations=1000)
set_tests_properties(regression_flap_mpi_same_answer PROPERTIES
  LABELS "regression;mpi" PROCESSORS 2
  ENVIRONMENT "${LCEFSI_MPI_ENV};LCEFSI_RTOL=1e-3;LCEFSI_KEYS=modes_hz tip_amplitude_m tip_mean_m fluid_work_j")

# The film in air (the main job's scene) on 2 ranks: the tip, its phase,
# the work on the gas and the gas load as on 1 rank, to the tolerances the
# steps are solved to (a fluid drop of 1e-5, the coupling to 1e-6); two
# light periods on 32 x 32 cells, compared at 1e-3.
add_test(NAME regression_film_air_mpi_same_answer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_same_answer.sh $<TARGET_FILE:lcefsi>
          ${PROJECT_SOURCE_DIR}/scenes/film_air.toml
          ${CMAKE_CURRENT_BINARY_DIR}/film_air_mpi --set "fluid.grid.cells=[32,1,32]"
          --set time.end=4.4e-3 --set output.analysis_start=2.2e-3
          --set output.field_interval=0 --set fluid.subiteration_tolerance=1e-5
          --set coupling.tolerance=1e-6)
set_tests_properties(regression_film_air_mpi_same_answer PROPERTIES
  LABELS "regression;mpi" PROCESSORS 2
  ENVIRONMENT "${LCEFSI_MPI_ENV};LCEFSI_RTOL=1e-3;LCEFSI_KEYS=tip_amplitude_m phase_lag_rad fluid_work_j added_mass_ratio gas_damping_ratio")

# The film in 3-D (scenes/film_3d.toml on its demo's coarse grid, 13 x 16
# x 14 cells) on 2 ranks: the tip and the work on the gas over the light
# pulse's first 10 steps as on 1 rank, to the tolerances the steps are
# solved to (a fluid drop of 1e-5, the coupling to 1e-6), compared at 1e-3.
add_test(NAME regression_film_3d_mpi_same_answer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_same_answer.sh $<TARGET_FILE:lcefsi>
          ${PROJECT_SOURCE_DIR}/scenes/film_3d.toml
          ${CMAKE_CURRENT_BINARY_DIR}/film_3d_mpi
          --set "fluid.grid.segments_x=[10, 3]" --set "fluid.grid.segments_y=[5, 6, 5]"
          --set "fluid.grid.segments_z=[7, 7]"
          --set "fluid.grid.break_spacing=[2e-4, 5e-5, 5e-5]"
          --set time.end=2.5e-3 --set fluid.subiteration_tolerance=1e-5
          --set coupling.tolerance=1e-6)
set_tests_properties(regression_film_3d_mpi_same_answer PROPERTIES
  LABELS "regression;mpi" PROCESSORS 2
  ENVIRONMENT "${LCEFSI_MPI_ENV};LCEFSI_RTOL=1e-3;LCEFSI_KEYS=tip_amplitude_m tip_mean_m fluid_work_j photo_work_j")

# A symmetry plane through the film's centre line: the half of the 3-D film
# (coupling.symmetry_plane) gives the whole one's tip, works and forces to
# 1e-4 (tests/regression/symmetry_same_answer.sh).
add_test(NAME regression_film_3d_symmetry_same_answer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/symmetry_same_answer.sh $<TARGET_FILE:lcefsi>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/film_3d_symmetry)
set_tests_properties(regression_film_3d_symmetry_same_answer PROPERTIES
  LABELS regression ENVIRONMENT "${LCEFSI_MPI_ENV}")

# The half film on 2 ranks (the grid cut across the plane's direction) as
# on 1, to the same tolerances, compared at 1e-3 as the whole film's.
add_test(NAME regression_film_3d_symmetry_mpi_same_answer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_same_answer.sh $<TARGET_FILE:lcefsi>
          ${PROJECT_SOURCE_DIR}/scenes/film_3d.toml
          ${CMAKE_CURRENT_BINARY_DIR}/film_3d_symmetry_mpi
          --set "fluid.grid.segments_x=[10, 3]" --set "fluid.grid.segments_z=[7, 7]"
          --set "fluid.grid.breaks_y=[0.0, 0.5e-3, 4.0e-3]" --set "fluid.grid.segments_y=[3, 5]"
          --set "fluid.grid.break_spacing=[2e-4, 5e-5, 5e-5]" --set "plate.elements=[10, 4]"
          --set coupling.symmetry_plane=ymin --set fluid.boundary.ymin.type=symmetry
          --set output.uncertainty= --set time.end=2.5e-3
          --set fluid.subiteration_tolerance=1e-5 --set coupling.tolerance=1e-6)
set_tests_properties(regression_film_3d_symmetry_mpi_same_answer PROPERTIES
  LABELS "regression;mpi" PROCESSORS 2
  ENVIRONMENT "${LCEFSI_MPI_ENV};LCEFSI_RTOL=1e-3;LCEFSI_KEYS=tip_amplitude_m tip_mean_m fluid_work_j fluid_work_gas_side_j photo_work_j")

# The converged cavity on 2 ranks equals the 1-rank result: residual drop
# 1e-12 so that both are converged far below the 1e-8 asked here.
add_test(NAME regression_cavity_mpi_same_answer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_same_lines.sh $<TARGET_FILE:lcefsi>
          ${PROJECT_SOURCE_DIR}/scenes/cavity_re100.toml
          ${CMAKE_CURRENT_BINARY_DIR}/cavity_mpi u_vertical 1e-8
          --set "fluid.grid.cells=[24,1,24]" --set fluid.tolerance=1e-12)
set_tests_properties(regression_cavity_mpi_same_answer PROPERTIES
  LABELS "regression;mpi" PROCESSORS 2 ENVIRONMENT "${LCEFSI_MPI_ENV}")

# Every shipped scene (scenes/, demos/) runs as shipped: its first steps
# (5 time steps, or 5 pseudo-iterations of a steady flow) without an error.
add_test(NAME smoke_every_scene_runs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke_scenes.sh $<TARGET_FILE:lcefsi>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set_tests_properties(smoke_every_scene_runs PROPERTIES
  LABELS "smoke;regression" TIMEOUT 600 ENVIRONMENT "${LCEFSI_MPI_ENV}")

# The documented answers, pinned (tests/data/pinned_<name>.csv say where each
# value came from and why its tolerance): a shipped scene run as it is and
# its outputs compared with the pinned values.
function(lcefsi_add_pinned name scene)
  add_test(NAME regression_${name}_pinned
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pinned_run.sh $<TARGET_FILE:lcefsi>
            ${PROJECT_SOURCE_DIR}/scenes/${scene}
            ${CMAKE_CURRENT_BINARY_DIR}/${name}_pinned
            ${PROJECT_SOURCE_DIR}/tests/data/pinned_${name}.csv)
  set_tests_properties(regression_${name}_pinned PROPERTIES
    LABELS regression TIMEOUT 300 ENVIRONMENT "${LCEFSI_MPI_ENV}")
endfunction()
# the default film's modes, resonant amplitude and phase lag
lcefsi_add_pinned(film_default film_default.toml)
# the lid-driven cavity at Re 100 on 65 x 65: its centre lines
lcefsi_add_pinned(cavity_re100 cavity_re100.toml)
