target_sources(lcefsi_lib PRIVATE scene.cpp)
