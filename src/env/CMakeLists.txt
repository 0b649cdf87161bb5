add_library(lagea_env environment.cc goal_image.cc rollout.cc video.cc)
target_link_libraries(lagea_env PUBLIC lagea_tasks lagea_render PRIVATE gif)
# Our scenes ship in the source tree; binaries find them from any working directory.
target_compile_definitions(lagea_env PRIVATE LAGEA_SCENE_DIR="${LAGEA_SCENE_DIR}")
