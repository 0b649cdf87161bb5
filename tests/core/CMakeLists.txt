add_executable(core_tests config_test.cc duration_text_test.cc host_test.cc nearest_test.cc
                          rng_streams_test.cc)
target_link_libraries(core_tests PRIVATE lagea_core GTest::gtest_main)
lagea_gtests(core_tests)
