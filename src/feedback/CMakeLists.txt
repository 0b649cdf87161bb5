add_library(lagea_feedback taxonomy.cc reflection.cc episode_record.cc builtin_critic.cc
            history.cc prompt_text.cc prompt.cc backend.cc builtin_backend.cc
            openai_backend.cc async_feedback.cc feedback_log.cc env_record.cc
            reflect_episode.cc replay_backend.cc)
target_link_libraries(lagea_feedback PUBLIC lagea_env lagea_net nlohmann_json::nlohmann_json
                      Threads::Threads)
