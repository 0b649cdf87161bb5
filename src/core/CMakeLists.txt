add_library(lagea_core allocator.cc build_info.cc config.cc duration_text.cc files.cc host.cc
                       nearest.cc rng.cc)
target_include_directories(lagea_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(lagea_core PUBLIC fmt::fmt PRIVATE PkgConfig::TOMLPP)
