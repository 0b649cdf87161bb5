add_library(lagea_cli_lib commands.cc parse.cc render_command.cc
            tasks_command.cc rollout_command.cc goal_image_command.cc)
target_sources(lagea_cli_lib PRIVATE probe_encoder_command.cc probe_reward_command.cc
               probe_run_command.cc fit_encoder_command.cc)
target_sources(lagea_cli_lib PRIVATE train_command.cc eval_command.cc plot_command.cc
               episode_card_command.cc)
target_link_libraries(lagea_cli_lib PUBLIC lagea_experiments)
target_link_libraries(lagea_cli_lib PUBLIC lagea_render lagea_env CLI11::CLI11 nlohmann_json::nlohmann_json)
target_link_libraries(lagea_cli_lib PUBLIC lagea_encoders)
target_sources(lagea_cli_lib PRIVATE reflect_command.cc sweep_command.cc sweep_launch.cc
               report_command.cc experiment_command.cc trajectory_strip_command.cc)
target_link_libraries(lagea_cli_lib PUBLIC lagea_feedback)
# where `lagea experiment` finds the named experiments' spec files by default
target_compile_definitions(lagea_cli_lib PRIVATE
                           LAGEA_EXPERIMENTS_DIR="${CMAKE_SOURCE_DIR}/experiments")
# the commit the binary is built from, for each run's where.jsonl: refreshed at every build,
# linked into the lagea binary only (test binaries keep core/build_info.cc's weak "unknown")
set(LAGEA_BUILD_COMMIT_CC ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cc)
add_custom_target(lagea_build_commit
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                          -DOUT=${LAGEA_BUILD_COMMIT_CC} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_commit.cmake
                  BYPRODUCTS ${LAGEA_BUILD_COMMIT_CC})
add_executable(lagea main.cc ${LAGEA_BUILD_COMMIT_CC})
add_dependencies(lagea lagea_build_commit)
target_link_libraries(lagea PRIVATE lagea_cli_lib)
set_target_properties(lagea PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
