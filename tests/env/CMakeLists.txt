add_executable(env_tests environment_test.cc expert_test.cc video_test.cc)
target_link_libraries(env_tests PRIVATE lagea_env GTest::gtest_main)
gtest_discover_tests(env_tests DISCOVERY_TIMEOUT 60)
target_link_libraries(env_tests PRIVATE gif)
target_compile_definitions(env_tests PRIVATE
  LAGEA_DEFAULT_UPSTREAM_ASSETS="${CMAKE_SOURCE_DIR}/../shared/assets/metaworld_v2")
