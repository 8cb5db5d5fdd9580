target_sources(lcefsi_lib PRIVATE Newmark.cpp)
