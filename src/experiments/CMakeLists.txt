add_library(lagea_experiments agents.cc evaluate.cc feedback_channel.cc frame_encoder.cc launch.cc
            method_runner.cc plot.cc probe_pipeline.cc probe_scores.cc progress.cc relay_agent.cc
            reward_probe.cc reward_probe_report.cc run_config.cc run_dir.cc run_logs.cc
            side_thread.cc slurm.cc stage_clock.cc stop_signals.cc subprocess.cc sweep.cc sweep_plan_file.cc
            sweep_status.cc train_env.cc trainer.cc trainer_state.cc where_ran.cc)
# what a run shows its watchers: TensorBoard event files, gnuplot figures, episode cards
target_sources(lagea_experiments PRIVATE episode_card.cc episode_traces.cc event_file.cc
               gnuplot.cc scalar_tags.cc tfrecord.cc)
# the learning benchmark's report: statistics, tables, figures, Markdown and HTML
target_sources(lagea_experiments PRIVATE report.cc report_aggregates.cc report_convergence.cc
               report_document.cc report_figures.cc trajectory_strip.cc report_provenance.cc report_runs.cc report_scores.cc
               report_stats.cc report_viewpoints.cc experiment_params.cc experiment_spec.cc)
protobuf_generate_cpp(TENSORBOARD_SRCS TENSORBOARD_HDRS tensorboard.proto)
target_sources(lagea_experiments PRIVATE ${TENSORBOARD_SRCS})
target_include_directories(lagea_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(lagea_experiments PUBLIC lagea_learn lagea_env lagea_shaping lagea_encoders
                      lagea_feedback lagea_net nlohmann_json::nlohmann_json
                      PRIVATE ${TORCH_LIBRARIES} protobuf::libprotobuf PkgConfig::TOMLPP)
