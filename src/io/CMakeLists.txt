target_sources(lcefsi_lib PRIVATE output.cpp xdmf.cpp)
