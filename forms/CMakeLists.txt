# UFL -> C with FFCx (run under Debian's /usr/bin/python3, which has FEniCS).
# Generated code lives in the build tree only.
set(LCEFSI_UFL_FILES plate.py)

set(_generated)
foreach(_ufl ${LCEFSI_UFL_FILES})
  get_filename_component(_name ${_ufl} NAME_WE)
  set(_c ${CMAKE_CURRENT_BINARY_DIR}/${_name}.c)
  set(_h ${CMAKE_CURRENT_BINARY_DIR}/${_name}.h)
  add_custom_command(
    OUTPUT ${_c} ${_h}
    COMMAND ${SYSTEM_PYTHON3} ${FFCX_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${_ufl}
            -o ${CMAKE_CURRENT_BINARY_DIR}
    DEPENDS ${_ufl}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    COMMENT "FFCx: compiling forms/${_ufl}"
    VERBATIM)
  list(APPEND _generated ${_c})
endforeach()

add_library(lcefsi_forms STATIC ${_generated})
target_include_directories(lcefsi_forms PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
# ufcx.h comes with DOLFINx's dependencies (FFCx installs it).
target_link_libraries(lcefsi_forms PUBLIC dolfinx)
set_target_properties(lcefsi_forms PROPERTIES POSITION_INDEPENDENT_CODE ON C_STANDARD 11)
# Generated code is not ours to lint.
target_compile_options(lcefsi_forms PRIVATE -w)
