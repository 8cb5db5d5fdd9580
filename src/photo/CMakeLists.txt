target_sources(lcefsi_lib PRIVATE photostrain.cpp schedule.cpp)
