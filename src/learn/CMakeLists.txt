find_package(ZLIB REQUIRED)
add_library(lagea_learn adam_state.cc archive.cc bf16_gemm.cc fused_updates.cc mlp.cc replay_buffer.cc sac.cc)
# sqrt vectorises without errno; a multiply-add is fused only where the code says std::fma
set_source_files_properties(fused_updates.cc PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off"
                            SKIP_PRECOMPILE_HEADERS ON)
target_link_libraries(lagea_learn PUBLIC lagea_core PRIVATE ${TORCH_LIBRARIES} dnnl::dnnl ZLIB::ZLIB)
target_precompile_headers(lagea_learn PRIVATE <torch/torch.h>)
