add_library(lagea_render gl_context.cc image.cc renderer.cc)
target_link_libraries(lagea_render PUBLIC lagea_sim PRIVATE PNG::PNG ${CMAKE_DL_LIBS})
