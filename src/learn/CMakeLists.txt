find_package(ZLIB REQUIRED)
add_library(lagea_learn adam_state.cc archive.cc linear.cc replay_buffer.cc sac.cc)
target_link_libraries(lagea_learn PUBLIC lagea_core PRIVATE ${TORCH_LIBRARIES} dnnl::dnnl ZLIB::ZLIB)
target_precompile_headers(lagea_learn PRIVATE <torch/torch.h>)
