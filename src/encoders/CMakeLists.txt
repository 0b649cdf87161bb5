add_library(lagea_encoders
  embedding_cache.cc
  fit_encoder.cc
  fitted_network.cc
  hash_text_encoder.cc
  histogram_encoder.cc
  image_encoder.cc
  openai_text_encoder.cc
  pixels_encoder.cc
  preprocess.cc
  probe.cc
  probe_stats.cc
  randconv_encoder.cc
  text_encoder.cc
  threads.cc
  torchscript_image_encoder.cc)
target_link_libraries(lagea_encoders PUBLIC lagea_env lagea_net PRIVATE ${TORCH_LIBRARIES})
# Only the libtorch files pay for the torch headers, precompiled once.
target_precompile_headers(lagea_encoders PRIVATE <torch/script.h>)
foreach(src embedding_cache.cc hash_text_encoder.cc histogram_encoder.cc image_encoder.cc
            openai_text_encoder.cc pixels_encoder.cc preprocess.cc probe.cc probe_stats.cc text_encoder.cc
            threads.cc)
  set_source_files_properties(${src} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endforeach()
