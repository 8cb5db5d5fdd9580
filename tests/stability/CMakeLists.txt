# Stability: hard cases stay numerically stable or stop with a diagnosis.
add_executable(stability_tests ../unit/main.cpp test_newmark_large_dt.cpp)
target_link_libraries(stability_tests PRIVATE lcefsi::lcefsi GTest::gtest)
lcefsi_add_test(NAME stability_newmark LABELS stability
  COMMAND $<TARGET_FILE:stability_tests> --gtest_filter=StabilityNewmark.*)
