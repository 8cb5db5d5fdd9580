# Film mesh generator (gmsh C++ API); the committed .msh files beside it were
# written by it (see README.md here).
add_executable(lcefsi_film_mesh film_mesh.cpp)
target_link_libraries(lcefsi_film_mesh PRIVATE lcefsi::lcefsi CLI11::CLI11)
