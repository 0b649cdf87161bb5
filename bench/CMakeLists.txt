# Benchmarks: each prints what it measured and how to rerun it. Not part of ctest.
add_executable(sim_render_bench sim_render_bench.cc)
target_link_libraries(sim_render_bench PRIVATE lagea_render benchmark::benchmark)
target_compile_definitions(sim_render_bench PRIVATE LAGEA_SCENE_DIR="${LAGEA_SCENE_DIR}")

add_executable(env_bench env_bench.cc)
target_link_libraries(env_bench PRIVATE lagea_env benchmark::benchmark)

add_executable(sac_update_bench sac_update_bench.cc)
target_link_libraries(sac_update_bench PRIVATE lagea_learn)
target_compile_definitions(sac_update_bench PRIVATE LAGEA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(feedback_async_bench feedback_async_bench.cc)
target_link_libraries(feedback_async_bench PRIVATE lagea_feedback lagea_net_testing)

add_executable(encoders_bench encoders_bench.cc)
target_link_libraries(encoders_bench PRIVATE lagea_encoders benchmark::benchmark ${TORCH_LIBRARIES})

add_executable(feedback_loop_bench feedback_loop_bench.cc)
target_link_libraries(feedback_loop_bench PRIVATE lagea_experiments lagea_net_testing CLI11::CLI11)

add_executable(gemm_bench gemm_bench.cc)
target_link_libraries(gemm_bench PRIVATE lagea_learn benchmark::benchmark ${TORCH_LIBRARIES})

add_executable(replay_bench replay_bench.cc)
target_link_libraries(replay_bench PRIVATE lagea_learn benchmark::benchmark)
