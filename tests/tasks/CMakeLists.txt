add_executable(tasks_tests registry_test.cc success_test.cc success_cases.cc)
target_link_libraries(tasks_tests PRIVATE lagea_tasks GTest::gtest_main)
target_compile_definitions(tasks_tests PRIVATE LAGEA_SCENE_DIR="${LAGEA_SCENE_DIR}")
lagea_gtests(tasks_tests)
