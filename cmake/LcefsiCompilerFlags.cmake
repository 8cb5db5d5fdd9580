# Build types: Release (default), Debug, RelWithDebInfo and Developer.
# Developer = Debug + warnings as errors + libstdc++ assertions.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Release Debug RelWithDebInfo Developer)

set(CMAKE_CXX_FLAGS_DEVELOPER "-O1 -g -Wall -Wextra -pedantic -Werror -D_GLIBCXX_ASSERTIONS"
  CACHE STRING "C++ flags of the Developer build type")
set(CMAKE_C_FLAGS_DEVELOPER "-O1 -g" CACHE STRING "C flags of the Developer build type")
set(CMAKE_EXE_LINKER_FLAGS_DEVELOPER "" CACHE STRING "")
set(CMAKE_SHARED_LINKER_FLAGS_DEVELOPER "" CACHE STRING "")
mark_as_advanced(CMAKE_CXX_FLAGS_DEVELOPER CMAKE_C_FLAGS_DEVELOPER
  CMAKE_EXE_LINKER_FLAGS_DEVELOPER CMAKE_SHARED_LINKER_FLAGS_DEVELOPER)

# Internal assertions (LCEFSI_ASSERT) are on in Debug and Developer builds.
set(LCEFSI_ASSERTIONS_GENEX
  "$<OR:$<CONFIG:Debug>,$<CONFIG:Developer>,$<BOOL:${LCEFSI_RELEASE_WITH_ASSERTIONS}>>")
