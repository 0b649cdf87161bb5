add_executable(render_tests renderer_test.cc)
target_link_libraries(render_tests PRIVATE lagea_render GTest::gtest_main)
target_include_directories(render_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
lagea_gtests(render_tests)
