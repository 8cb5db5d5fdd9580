#The run of a scene : scene->parameter structs->the effects it asks for
#->solvers->coupler->results(src / scene only reads and validates).
target_sources(lcefsi_lib PRIVATE run.cpp coupled.cpp participants.cpp scheme.cpp)
