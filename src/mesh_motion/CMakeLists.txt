target_sources(lcefsi_lib PRIVATE AlgebraicMover.cpp Asmrm.cpp MeshMover.cpp)
