pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(lagea_net http_client.cc base64.cc server_text.cc)
target_link_libraries(lagea_net PUBLIC lagea_core nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::HTTPLIB Threads::Threads)

# Loopback server for tests of any layer; never linked into the lagea binary.
add_library(lagea_net_testing test_server.cc)
target_link_libraries(lagea_net_testing PUBLIC lagea_net PRIVATE PkgConfig::HTTPLIB Threads::Threads)
