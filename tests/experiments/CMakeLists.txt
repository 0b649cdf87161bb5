add_executable(experiments_tests run_config_test.cc sweep_test.cc trainer_test.cc)
target_link_libraries(experiments_tests PRIVATE lagea_experiments GTest::gtest_main)
target_include_directories(experiments_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/learn)
gtest_discover_tests(experiments_tests DISCOVERY_TIMEOUT 60)

# the shaping methods end to end on a real task (MethodHook); slower, so a binary of its own
add_executable(method_hook_tests method_hook_test.cc)
target_link_libraries(method_hook_tests PRIVATE lagea_experiments GTest::gtest_main)
gtest_discover_tests(method_hook_tests DISCOVERY_TIMEOUT 60)
