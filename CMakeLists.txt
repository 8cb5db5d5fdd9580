# lcefsi: fluid-structure interaction of photomechanical liquid-crystal-elastomer films.
cmake_minimum_required(VERSION 3.20)
project(lcefsi VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

include(FeatureSummary)
include(LcefsiCompilerFlags)

option(BUILD_TESTING "Build the test suite" ON)
option(LCEFSI_BUILD_DEMOS "Build the demo executables" ON)
option(LCEFSI_BUILD_BENCH "Build the benchmarks in bench/" ON)
add_feature_info(LCEFSI_BUILD_BENCH LCEFSI_BUILD_BENCH "accuracy-versus-cost benchmarks")
option(LCEFSI_RELEASE_WITH_ASSERTIONS "Keep internal assertions in Release" OFF)
add_feature_info(BUILD_TESTING BUILD_TESTING "unit, verification, regression and stability tests")
add_feature_info(LCEFSI_BUILD_DEMOS LCEFSI_BUILD_DEMOS "one executable per geometry in demos/")
add_feature_info(LCEFSI_RELEASE_WITH_ASSERTIONS LCEFSI_RELEASE_WITH_ASSERTIONS "internal assertions in Release")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# --- Dependencies (all from Debian bookworm packages) ---------------------
find_package(DOLFINX 0.5.2 REQUIRED)
if(NOT DEFINED PETSC_SCALAR_COMPLEX)
  set(PETSC_SCALAR_COMPLEX 0)
endif()
if(PETSC_SCALAR_COMPLEX EQUAL 1)
  message(FATAL_ERROR "lcefsi needs PETSc with real double scalars "
    "(Debian package libpetsc-real-dev); found a complex-scalar PETSc.")
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(MPI REQUIRED COMPONENTS C CXX)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
add_library(lcefsi_gmsh INTERFACE)
target_include_directories(lcefsi_gmsh SYSTEM INTERFACE ${GMSH_INCLUDE_DIR})
target_link_libraries(lcefsi_gmsh INTERFACE ${GMSH_LIBRARY})

find_program(FFCX_EXECUTABLE ffcx PATHS /usr/bin NO_DEFAULT_PATH)
find_program(FFCX_EXECUTABLE ffcx REQUIRED)
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

# Open MPI refuses root without these; CI runs as root. Used by every test.
set(LCEFSI_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

if(BUILD_TESTING)
  enable_testing()
endif()

# --- Library ---------------------------------------------------------------
add_subdirectory(forms)
add_subdirectory(src)
add_subdirectory(apps/lcefsi)
add_subdirectory(meshes)
if(LCEFSI_BUILD_DEMOS)
  add_subdirectory(demos)
endif()

if(LCEFSI_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

feature_summary(WHAT ALL)
