add_executable(learn_tests archive_test.cc fused_updates_test.cc mlp_test.cc replay_buffer_test.cc sac_test.cc)
target_link_libraries(learn_tests PRIVATE lagea_learn ${TORCH_LIBRARIES} GTest::gtest_main)
lagea_gtests(learn_tests)
