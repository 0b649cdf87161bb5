# libFuzzer targets (clang only): configure with CXX=clang++-14 -DLAGEA_BUILD_FUZZ=ON.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LAGEA_BUILD_FUZZ needs clang (libFuzzer); configure with CXX=clang++-14")
endif()

# The code under test is compiled into the target so that it is instrumented too.
set(LAGEA_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -g)
add_executable(reflection_fuzz reflection_fuzz.cc ${CMAKE_SOURCE_DIR}/src/feedback/reflection.cc
               ${CMAKE_SOURCE_DIR}/src/feedback/taxonomy.cc)
target_include_directories(reflection_fuzz PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_options(reflection_fuzz PRIVATE ${LAGEA_FUZZ_FLAGS})
target_link_options(reflection_fuzz PRIVATE ${LAGEA_FUZZ_FLAGS})
target_link_libraries(reflection_fuzz PRIVATE fmt::fmt nlohmann_json::nlohmann_json)

# CI smoke run: 20 s from the seed corpus (new inputs go to the build tree, not the sources).
# Longer on demand: ./reflection_fuzz -max_total_time=3600 fuzz-corpus fuzz/corpus/reflection
if(LAGEA_BUILD_TESTS)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus)
  add_test(NAME reflection_fuzz_smoke
           COMMAND reflection_fuzz -max_total_time=20 -seed=1 -max_len=4096
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/reflection)
endif()
