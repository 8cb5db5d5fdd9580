add_executable(lcefsi main.cpp)
target_link_libraries(lcefsi PRIVATE lcefsi::lcefsi CLI11::CLI11)
# The command line lands at the top of the build tree: build/lcefsi
set_target_properties(lcefsi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
