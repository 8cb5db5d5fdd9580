# UFL -> C with FFCx (run under Debian's /usr/bin/python3, which has FEniCS).
# Generated code lives in the build tree only.
#
# The plate templates are written once per element, so that all variants
# export the same names (FFCx names forms, coefficients and constants after
# the file's Python globals): plate_<tag>.py -> form_plate_<tag>_<form>.
set(_dir ${CMAKE_CURRENT_BINARY_DIR})
set(_generated)

function(lcefsi_ffcx _ufl _name)
  set(_c ${_dir}/${_name}.c)
  add_custom_command(
    OUTPUT ${_c} ${_dir}/${_name}.h
    COMMAND ${SYSTEM_PYTHON3} ${FFCX_EXECUTABLE} ${_ufl} -o ${_dir}
    DEPENDS ${_ufl}
    WORKING_DIRECTORY ${_dir}
    COMMENT "FFCx: ${_name}.py"
    VERBATIM)
  set(_generated ${_generated} ${_c} PARENT_SCOPE)
endfunction()

# C0 interior penalty plate: tag:cell:degree
foreach(_v P2:triangle:2 P3:triangle:3 Q2:quadrilateral:2 Q3:quadrilateral:3)
  string(REPLACE ":" ";" _v ${_v})
  list(GET _v 0 TAG)
  list(GET _v 1 CELL)
  list(GET _v 2 DEGREE)
  configure_file(plate.py.in ${_dir}/plate_${TAG}.py @ONLY)
  lcefsi_ffcx(${_dir}/plate_${TAG}.py plate_${TAG})
endforeach()
# Hellan-Herrmann-Johnson cross-check: HHJ_k x P_k+1
foreach(DEGREE 1 2)
  configure_file(plate_hhj.py.in ${_dir}/plate_hhj${DEGREE}.py @ONLY)
  lcefsi_ffcx(${_dir}/plate_hhj${DEGREE}.py plate_hhj${DEGREE})
endforeach()
# Basix Hermite beam, for the test of its defect only
lcefsi_ffcx(${CMAKE_CURRENT_SOURCE_DIR}/hermite_beam.py hermite_beam)

add_library(lcefsi_forms STATIC ${_generated})
target_include_directories(lcefsi_forms PUBLIC ${_dir})
# ufcx.h comes with DOLFINx's dependencies (FFCx installs it).
target_link_libraries(lcefsi_forms PUBLIC dolfinx)
set_target_properties(lcefsi_forms PROPERTIES POSITION_INDEPENDENT_CODE ON C_STANDARD 11)
# Generated code is not ours to lint.
target_compile_options(lcefsi_forms PRIVATE -w)
