cmake_minimum_required(VERSION 3.25)
project(ndrl VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(NDRL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(NDRL_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(NDRL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  # Lets ccache cache units built with the precompiled torch header (with the sloppiness that
  # scripts/quickstart sets).
  add_compile_options(-fpch-preprocess)
endif()

# Binaries in <build>/bin, shipped data in <build>/share/ndrl: the same relative layout as an
# install, so the program finds its assets from its own location (core/files.cpp).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(NDRL_DATA_BUILD_DIR ${CMAKE_BINARY_DIR}/share/ndrl)

if(NDRL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Torch REQUIRED)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
# oneDNN (Debian's libdnnl-dev, the same library LibTorch links): the fused inference layers.
find_path(DNNL_INCLUDE_DIR dnnl.hpp REQUIRED)
find_library(DNNL_LIBRARY dnnl REQUIRED)

set(NDRL_WARNINGS -Wall -Wextra -Wno-unused-parameter)

add_subdirectory(src)
add_subdirectory(apps)

# Shipped data (MJCF models, figure scripts, the experiment configs) copied next to the build's
# binaries.
add_custom_target(ndrl_data ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/assets ${NDRL_DATA_BUILD_DIR}/assets
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/tools ${NDRL_DATA_BUILD_DIR}/tools
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/configs ${NDRL_DATA_BUILD_DIR}/configs
  COMMENT "Copying assets to ${NDRL_DATA_BUILD_DIR}")

install(TARGETS ndrl RUNTIME DESTINATION bin)
install(DIRECTORY assets tools configs DESTINATION share/ndrl)

if(NDRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NDRL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
