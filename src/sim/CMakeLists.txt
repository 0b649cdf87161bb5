add_library(lagea_sim model.cc physics.cc)
target_link_libraries(lagea_sim PUBLIC lagea_core mujoco::mujoco)
