add_executable(encoders_tests
  embedding_cache_test.cc
  fit_encoder_test.cc
  image_encoder_test.cc
  openai_text_encoder_test.cc
  preprocess_test.cc
  probe_test.cc
  probe_stats_test.cc
  text_encoder_test.cc
  torchscript_test.cc)
target_link_libraries(encoders_tests PRIVATE lagea_encoders lagea_net_testing GTest::gtest_main
                      ${TORCH_LIBRARIES})
# tiny_linear.pt is made by tools/make_encoder_fixture.py
target_compile_definitions(encoders_tests PRIVATE
  LAGEA_ENCODER_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data/encoders")
lagea_gtests(encoders_tests)
