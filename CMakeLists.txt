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
option(NDRL_BUILD_PYTHON "Build the Python extension `ndrl` (needs pybind11-dev and Debian's python3-torch)" ON)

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

# The commit every run directory records (provenance.csv; "-dirty" when the tree had changes),
# found at each build: a tiny library whose one source the ndrl_commit target rewrites when the
# commit changes (cmake/git_commit.cmake).
set(NDRL_COMMIT_SOURCE ${CMAKE_BINARY_DIR}/generated/ndrl_commit.cpp)
add_custom_target(ndrl_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${NDRL_COMMIT_SOURCE} -P ${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${NDRL_COMMIT_SOURCE}
  COMMENT "git describe of the source tree"
  VERBATIM)

# The Python extension: Debian's /usr/bin/python3 (another python3 may come first on PATH), its
# torch (python3-torch, the same LibTorch as libtorch-dev) and pybind11. The static libraries
# it links are then built position-independent.
set(NDRL_PYTHON OFF)
if(NDRL_BUILD_PYTHON)
  if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import os, torch; print(os.path.dirname(torch.__file__))"
                    OUTPUT_VARIABLE NDRL_TORCH_PYTHON_DIR OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(NDRL_TORCH_PYTHON_DIR)
      find_library(NDRL_TORCH_PYTHON_LIBRARY torch_python PATHS ${NDRL_TORCH_PYTHON_DIR}/lib NO_DEFAULT_PATH)
    endif()
  endif()
  if(NDRL_TORCH_PYTHON_LIBRARY)
    set(NDRL_PYTHON ON)
    # Every unit position-independent (-fPIC, not CMake's -fPIC for libraries and -fPIE for
    # executables): the executables reuse ndrl_torch's precompiled torch header, which GCC only
    # takes when both were compiled with the same setting.
    add_compile_options(-fPIC)
    set(NDRL_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python)
    # Debian's python3 searches <prefix>/lib/python3.X/dist-packages for the default prefix /usr/local.
    set(NDRL_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
        CACHE STRING "Where `cmake --install` puts the ndrl Python package, under the prefix")
    message(STATUS "Python extension: on (${Python3_EXECUTABLE}, torch in ${NDRL_TORCH_PYTHON_DIR})")
  else()
    message(STATUS "Python extension: off (needs /usr/bin/python3 with python3-torch, python3-dev and pybind11-dev)")
  endif()
endif()

add_subdirectory(src)
add_subdirectory(apps)
if(NDRL_PYTHON)
  add_subdirectory(python)
endif()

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
