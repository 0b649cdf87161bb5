# One file per task under metaworld/ (picked up here); registry.cc lists their factories.
file(GLOB LAGEA_TASK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/metaworld/*.cc)
add_library(lagea_tasks gripper.cc registry.cc ${LAGEA_TASK_SOURCES})
target_link_libraries(lagea_tasks PUBLIC lagea_sim)
