cmake_minimum_required(VERSION 3.25)
project(lagea VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(LAGEA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LAGEA_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(LAGEA_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Every dependency is a Debian 12 package (see scripts/setup.sh).
find_package(PkgConfig REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
# TensorBoard's Event messages in run directories (experiments/tensorboard.proto)
find_package(Protobuf REQUIRED)
find_package(Threads REQUIRED)
find_library(MUJOCO_LIB mujoco REQUIRED)
find_path(MUJOCO_INCLUDE mujoco/mujoco.h REQUIRED)
# EGL and OSMesa are opened at run time (render/gl_context.cc); only their headers are needed.
find_path(EGL_INCLUDE EGL/egl.h REQUIRED)
find_path(OSMESA_INCLUDE GL/osmesa.h REQUIRED)
find_package(Torch REQUIRED)
# oneDNN's GEMM for the learners' linear layers (learn/mlp.h says why). Its CMake package
# demands OpenCL, which we do not use, so the library and header are found directly.
find_library(DNNL_LIB dnnl REQUIRED)
find_path(DNNL_INCLUDE oneapi/dnnl/dnnl.h REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

add_library(dnnl::dnnl UNKNOWN IMPORTED)
set_target_properties(dnnl::dnnl PROPERTIES IMPORTED_LOCATION ${DNNL_LIB}
                      INTERFACE_INCLUDE_DIRECTORIES ${DNNL_INCLUDE})
add_library(mujoco::mujoco UNKNOWN IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES IMPORTED_LOCATION ${MUJOCO_LIB}
                      INTERFACE_INCLUDE_DIRECTORIES ${MUJOCO_INCLUDE})

# Where the shipped scenes live, so binaries find them from any working directory.
set(LAGEA_SCENE_DIR ${CMAKE_SOURCE_DIR}/scenes)

if(LAGEA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Every test's temporary files go under this build tree (TMPDIR), so two checkouts running
  # their suites at once never share a file name in /tmp.
  set(LAGEA_TEST_TMPDIR ${CMAKE_BINARY_DIR}/test-tmp)
  file(MAKE_DIRECTORY ${LAGEA_TEST_TMPDIR})
  function(lagea_gtests target)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                         PROPERTIES ENVIRONMENT "TMPDIR=${LAGEA_TEST_TMPDIR}")
  endfunction()
endif()

# Layers, lowest first; each may depend only on layers above it in this list.
foreach(layer core sim render tasks env net encoders feedback learn shaping experiments cli)
  if(EXISTS ${CMAKE_SOURCE_DIR}/src/${layer}/CMakeLists.txt)
    add_subdirectory(src/${layer})
  endif()
  if(LAGEA_BUILD_TESTS AND EXISTS ${CMAKE_SOURCE_DIR}/tests/${layer}/CMakeLists.txt)
    add_subdirectory(tests/${layer})
  endif()
endforeach()

if(LAGEA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(LAGEA_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
