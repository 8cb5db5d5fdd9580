target_sources(lcefsi_lib PRIVATE Runtime.cpp checkpoint.cpp interrupt.cpp signal.cpp solver.cpp)
