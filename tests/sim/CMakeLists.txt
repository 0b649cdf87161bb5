add_executable(sim_tests physics_test.cc)
target_link_libraries(sim_tests PRIVATE lagea_sim GTest::gtest_main)
target_include_directories(sim_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
lagea_gtests(sim_tests)
