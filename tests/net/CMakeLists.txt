add_executable(net_test http_client_test.cc server_text_test.cc)
target_link_libraries(net_test PRIVATE lagea_net lagea_net_testing GTest::gtest_main)
lagea_gtests(net_test)
