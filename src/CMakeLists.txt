# Libraries, one way down: core <- envs <- (torch-facing) ndrl_torch; core <- sweep.
# The torch header is the build's cost driver (20-28 s per unit), so only ndrl_torch sees it,
# through one precompiled header.

add_library(ndrl_core STATIC
  ndrl/core/config.cpp
  ndrl/core/csv.cpp
  ndrl/core/error.cpp
  ndrl/core/files.cpp
  ndrl/core/gemm.cpp
  ndrl/core/interrupt.cpp
  ndrl/core/log.cpp
  ndrl/core/metrics.cpp
  ndrl/core/process.cpp
  ndrl/core/progress.cpp
  ndrl/core/rng.cpp
  ndrl/core/run_status.cpp
  ndrl/core/stats.cpp
  ndrl/core/run_dir.cpp
  ${NDRL_COMMIT_SOURCE})  # ndrl::build_commit(), written at each build by the ndrl_commit target
set_source_files_properties(${NDRL_COMMIT_SOURCE} PROPERTIES GENERATED TRUE)
add_dependencies(ndrl_core ndrl_commit)
target_include_directories(ndrl_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(ndrl_core PUBLIC yaml-cpp spdlog::spdlog fmt::fmt Threads::Threads ${CMAKE_DL_LIBS})
target_compile_options(ndrl_core PRIVATE ${NDRL_WARNINGS})

add_library(ndrl_envs STATIC
  ndrl/envs/cartpole.cpp
  ndrl/envs/env.cpp
  ndrl/envs/mujoco_env.cpp
  ndrl/envs/task_facts.cpp
  ndrl/envs/registry.cpp
  ndrl/envs/rollout.cpp)
target_link_libraries(ndrl_envs PUBLIC ndrl_core mujoco::mujoco)
target_compile_options(ndrl_envs PRIVATE ${NDRL_WARNINGS})

# Sweeps: grid files, the sweep directory, the local and Slurm launchers, status and the
# summary across seeds. No LibTorch: it starts `ndrl run` processes and reads their files.
file(GLOB NDRL_SWEEP_SOURCES CONFIGURE_DEPENDS ndrl/sweep/*.cpp)
add_library(ndrl_sweep STATIC ${NDRL_SWEEP_SOURCES})
target_link_libraries(ndrl_sweep PUBLIC ndrl_core)
target_compile_options(ndrl_sweep PRIVATE ${NDRL_WARNINGS})

# Every torch-facing folder: new files join by being there (CONFIGURE_DEPENDS re-globs).
file(GLOB NDRL_TORCH_SOURCES CONFIGURE_DEPENDS
  ndrl/nn/*.cpp ndrl/dynamics/*.cpp ndrl/train/*.cpp ndrl/agents/*.cpp ndrl/loop/*.cpp ndrl/experiments/*.cpp)
add_library(ndrl_torch STATIC
  ndrl/core/torch_runtime.cpp
  ndrl/envs/task_fns.cpp
  ndrl/envs/tensor_io.cpp
  ${NDRL_TORCH_SOURCES})
target_link_libraries(ndrl_torch PUBLIC ndrl_envs ${TORCH_LIBRARIES} ${DNNL_LIBRARY} ${CMAKE_DL_LIBS})
target_include_directories(ndrl_torch PRIVATE ${DNNL_INCLUDE_DIR})
target_compile_options(ndrl_torch PRIVATE ${NDRL_WARNINGS})
target_precompile_headers(ndrl_torch PRIVATE <torch/torch.h>)

# The C++ package (`cmake --install`): the libraries, their headers under include/ndrl and a CMake
# package config; a project links them with find_package(ndrl) and ndrl::ndrl.
add_library(ndrl_all INTERFACE)
target_link_libraries(ndrl_all INTERFACE ndrl_torch ndrl_sweep)
set_target_properties(ndrl_all PROPERTIES EXPORT_NAME ndrl)
install(TARGETS ndrl_core ndrl_envs ndrl_sweep ndrl_torch ndrl_all EXPORT ndrlTargets ARCHIVE DESTINATION lib
        INCLUDES DESTINATION include)
install(DIRECTORY ndrl DESTINATION include FILES_MATCHING PATTERN "*.hpp")
install(EXPORT ndrlTargets NAMESPACE ndrl:: DESTINATION lib/cmake/ndrl)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ndrlConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ndrlConfig.cmake
                              INSTALL_DESTINATION lib/cmake/ndrl)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ndrlConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ndrlConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ndrlConfigVersion.cmake
        DESTINATION lib/cmake/ndrl)
