add_executable(feedback_test reflection_test.cc critic_test.cc openai_backend_test.cc
               async_feedback_test.cc env_critic_test.cc reflect_episode_test.cc)
target_link_libraries(feedback_test PRIVATE lagea_feedback lagea_net_testing GTest::gtest_main)
lagea_gtests(feedback_test)
