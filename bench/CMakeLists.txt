# Accuracy-versus-cost studies and throughput benchmarks; never pass/fail tests.
add_executable(bench_plate bench_plate.cpp)
target_link_libraries(bench_plate PRIVATE lcefsi::lcefsi)
