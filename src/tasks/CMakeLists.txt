# A family is a folder (metaworld/, fetch/: its spec, embodiment and one file per task, picked up here);
# registry.cc lists the built-in families.
file(GLOB LAGEA_TASK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/metaworld/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/fetch/*.cc)
add_library(lagea_tasks registry.cc scene_math.cc task.cc ${LAGEA_TASK_SOURCES})
target_link_libraries(lagea_tasks PUBLIC lagea_sim)
