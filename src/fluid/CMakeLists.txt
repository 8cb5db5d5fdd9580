target_sources(lcefsi_lib PRIVATE Grid.cpp generators.cpp FluidSolver.cpp multigrid.cpp)
