target_sources(lcefsi_lib PRIVATE Grid.cpp generators.cpp FluidSolver.cpp
  boundary.cpp bodies.cpp residual.cpp af_adi.cpp time_stepping.cpp sample.cpp
  multigrid.cpp newton_krylov.cpp)
