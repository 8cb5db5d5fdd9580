# Partitioned coupling: accelerations, convergence measure, fixed-point driver.
# Uses only common, Eigen and MPI (no plate or fluid headers).
target_sources(lcefsi_lib PRIVATE
  Acceleration.cpp Aitken.cpp ConstantRelaxation.cpp ConvergenceMeasure.cpp
  CouplingParameters.cpp IqnIls.cpp interface_vector.cpp iterate.cpp)
