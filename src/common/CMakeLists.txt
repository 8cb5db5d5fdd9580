target_sources(lcefsi_lib PRIVATE Runtime.cpp interrupt.cpp signal.cpp solver.cpp)
