add_library(lagea_shaping key_frames.cc relay.cc heads.cc losses.cc reward.cc ranking.cc stats.cc
            method_base.cc methods.cc sac_method.cc liv_method.cc liv_proj_method.cc
            furl_method.cc lagea_method.cc)
target_link_libraries(lagea_shaping PUBLIC lagea_core lagea_learn ${TORCH_LIBRARIES})
# torch.h costs 15-20 s per translation unit; one precompiled header serves them all
target_precompile_headers(lagea_shaping PRIVATE <torch/torch.h>)
