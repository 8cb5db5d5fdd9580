# unit_tests: fast tests of the modules, one ctest entry per module tag.
add_executable(unit_tests
  main.cpp
  test_photo.cpp
  test_schedule.cpp
  test_scene.cpp
  test_bspline.cpp
  test_signal.cpp
  test_fluid.cpp
  test_xdmf.cpp
  test_film_mesh.cpp)
target_link_libraries(unit_tests PRIVATE lcefsi::lcefsi GTest::gtest)
target_compile_definitions(unit_tests PRIVATE
  LCEFSI_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  LCEFSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

lcefsi_add_test(NAME unit_photo LABELS unit
  COMMAND $<TARGET_FILE:unit_tests> --gtest_filter=Photo*:Schedule*:PlateBasis*:PlateFilmMesh*:Signal*:Io*)
lcefsi_add_test(NAME unit_fluid LABELS unit
  COMMAND $<TARGET_FILE:unit_tests> --gtest_filter=Fluid* NP 2)
lcefsi_add_test(NAME unit_scene LABELS unit
  COMMAND $<TARGET_FILE:unit_tests> --gtest_filter=Scene* NP 2)

# forms_tests: the UFL -> FFCx -> DOLFINx chain (heavy headers, own binary).
add_executable(forms_tests main.cpp test_forms.cpp)
target_link_libraries(forms_tests PRIVATE lcefsi::lcefsi lcefsi_forms GTest::gtest)
lcefsi_add_test(NAME unit_forms LABELS unit COMMAND $<TARGET_FILE:forms_tests> NP 2)

# The command line's user-facing behaviour: bad scenes are refused, naming the key.
set(_scenes ${PROJECT_SOURCE_DIR}/tests/data/scenes)
set(_expect ${PROJECT_SOURCE_DIR}/tests/cli/expect_error.sh)
foreach(case typo_key:thicknes negative_thickness:film.thickness
             poisson_high:poisson_ratio zero_depth:absorption_depth
             missing_mesh:plate.mesh wrong_type:film.length
             syntax_error:TOML zero_elements:plate.elements negative_dt:time.dt
             negative_light:light.amplitude fluid_beta:fluid.beta
             fluid_periodic:periodic fluid_patch:outside.the.grid
             fluid_body:body.'block'.*outside.the.grid fluid_plate:plate.has.zero.extent
             fluid_name:fluid.boundary.xmin.name.*only.walls
             fluid_motion:fluid.motion.wall.*names.no.wall
             fe_no_clamp:plate.mesh.*no.edge.on.x.=.0
             fe_unreadable:plate.mesh.*film_unreadable.msh
             fe_degree:plate.degree.*1
             time_scheme:time.newmark_beta.*generalized_alpha)
  string(REPLACE ":" ";" _pair ${case})
  list(GET _pair 0 _name)
  list(GET _pair 1 _key)
  add_test(NAME cli_rejects_${_name}
    COMMAND ${_expect} ${_key} $<TARGET_FILE:lcefsi> check ${_scenes}/bad_${_name}.toml)
  set_tests_properties(cli_rejects_${_name} PROPERTIES LABELS unit
    ENVIRONMENT "${LCEFSI_MPI_ENV}")
endforeach()
add_test(NAME cli_rejects_bad_set
  COMMAND ${_expect} "film.thickness" $<TARGET_FILE:lcefsi> check
          ${_scenes}/film_default.toml --set film.thickness=-1)
add_test(NAME cli_rejects_unknown_set
  COMMAND ${_expect} "film.thicknes" $<TARGET_FILE:lcefsi> check
          ${_scenes}/film_default.toml --set film.thicknes=1e-5)
set_tests_properties(cli_rejects_bad_set cli_rejects_unknown_set PROPERTIES
  LABELS unit ENVIRONMENT "${LCEFSI_MPI_ENV}")
