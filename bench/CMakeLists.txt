# Accuracy-versus-cost studies and throughput benchmarks; never pass/fail tests.
add_executable(bench_plate bench_plate.cpp)
target_link_libraries(bench_plate PRIVATE lcefsi::lcefsi)
add_executable(bench_cavity bench_cavity.cpp)
target_link_libraries(bench_cavity PRIVATE lcefsi::lcefsi)
add_executable(bench_taylor_green bench_taylor_green.cpp)
target_link_libraries(bench_taylor_green PRIVATE lcefsi::lcefsi)
add_executable(bench_mesh_motion bench_mesh_motion.cpp)
target_link_libraries(bench_mesh_motion PRIVATE lcefsi::lcefsi)
