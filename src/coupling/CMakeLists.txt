# Partitioned coupling: accelerations, convergence measure, fixed-point driver.
# The accelerations use only common, Eigen and MPI; InterfaceMap stands
# between the plate and the fluid (each knows nothing of the other).
target_sources(lcefsi_lib PRIVATE
  Acceleration.cpp Aitken.cpp ConstantRelaxation.cpp ConvergenceMeasure.cpp
  CouplingParameters.cpp InterfaceMap.cpp IqnIls.cpp interface_vector.cpp
  iterate.cpp)
