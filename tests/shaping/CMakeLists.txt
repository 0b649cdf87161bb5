add_executable(shaping_tests heads_test.cc key_frames_test.cc relay_test.cc losses_test.cc ranking_test.cc
               reward_test.cc method_test.cc torch_threads.cc)
target_link_libraries(shaping_tests PRIVATE lagea_shaping GTest::gtest_main)
target_precompile_headers(shaping_tests REUSE_FROM lagea_shaping)
lagea_gtests(shaping_tests)
