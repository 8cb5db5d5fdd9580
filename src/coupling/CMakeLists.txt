# Partitioned coupling: accelerations, convergence measure, fixed-point driver.
# Uses only common, Eigen and MPI (no plate or fluid headers).
target_sources(lcefsi_lib PRIVATE
  ConvergenceMeasure.cpp CouplingParameters.cpp interface_vector.cpp)
