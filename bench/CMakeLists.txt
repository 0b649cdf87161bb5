# Benchmarks: each prints what it measured and how to rerun it. Not part of ctest.
add_executable(sim_render_bench sim_render_bench.cc)
target_link_libraries(sim_render_bench PRIVATE lagea_render benchmark::benchmark)
target_compile_definitions(sim_render_bench PRIVATE LAGEA_SCENE_DIR="${LAGEA_SCENE_DIR}")
