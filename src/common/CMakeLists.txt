target_sources(lcefsi_lib PRIVATE Runtime.cpp signal.cpp solver.cpp)
