add_executable(env_tests environment_test.cc expert_test.cc fetch_fidelity_test.cc video_test.cc)
target_link_libraries(env_tests PRIVATE lagea_env GTest::gtest_main)
lagea_gtests(env_tests)
target_link_libraries(env_tests PRIVATE gif)
target_compile_definitions(env_tests PRIVATE
  LAGEA_DEFAULT_UPSTREAM_ASSETS="${CMAKE_SOURCE_DIR}/../shared/assets")
# A throwaway task family registered at run time, in its own binary (registration is
# process-wide): its scenes live in scenes/ here.
add_executable(family_tests family_test.cc slider_family.cc)
target_link_libraries(family_tests PRIVATE lagea_feedback GTest::gtest_main)
target_compile_definitions(family_tests PRIVATE
  LAGEA_TEST_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
lagea_gtests(family_tests)
