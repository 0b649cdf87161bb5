add_executable(experiments_tests probe_scores_test.cc progress_test.cc run_config_test.cc
                                 slurm_test.cc stage_clock_test.cc sweep_test.cc trainer_test.cc
                                 event_file_test.cc plot_test.cc report_stats_test.cc
                                 report_test.cc experiment_spec_test.cc
                                 trajectory_strip_test.cc evaluate_test.cc)
target_link_libraries(experiments_tests PRIVATE lagea_experiments GTest::gtest_main)
target_include_directories(experiments_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/learn)
# the repository's experiment specs, each checked as sweep plans
target_compile_definitions(experiments_tests PRIVATE
                           LAGEA_EXPERIMENTS_DIR="${CMAKE_SOURCE_DIR}/experiments")
lagea_gtests(experiments_tests)

# the pipeline's stages and every method end to end on a real task; slower, so a binary of its
# own. toy_method.cc is a method added through the table alone (docs/shaping.md's checklist).
add_executable(pipeline_tests pipeline_test.cc toy_method.cc toy_method_test.cc)
target_link_libraries(pipeline_tests PRIVATE lagea_experiments lagea_net_testing GTest::gtest_main)
lagea_gtests(pipeline_tests)

# the reward probe on a real task, tiny budget
add_executable(reward_probe_tests reward_probe_test.cc)
target_link_libraries(reward_probe_tests PRIVATE lagea_experiments GTest::gtest_main)
lagea_gtests(reward_probe_tests)
add_executable(run_probe_tests run_probe_test.cc)
target_link_libraries(run_probe_tests PRIVATE lagea_experiments GTest::gtest_main)
lagea_gtests(run_probe_tests)
