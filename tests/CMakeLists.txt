find_package(GTest REQUIRED)
include(GoogleTest)

# Two binaries: tests that need no LibTorch start in milliseconds; the torch-facing ones pay
# LibTorch's ~1 s start-up once per test process, so they stay in a binary of their own.
add_executable(ndrl_unit_tests
  core/config_test.cpp
  core/error_test.cpp
  core/files_test.cpp
  core/process_test.cpp
  core/progress_test.cpp
  core/rng_test.cpp
  core/stats_test.cpp
  envs/cartpole_test.cpp
  envs/mujoco_env_test.cpp
  envs/registry_test.cpp)
target_link_libraries(ndrl_unit_tests PRIVATE ndrl_envs GTest::gtest_main)
add_dependencies(ndrl_unit_tests ndrl_data)
gtest_discover_tests(ndrl_unit_tests DISCOVERY_TIMEOUT 60)

file(GLOB NDRL_TORCH_TEST_SOURCES CONFIGURE_DEPENDS
  nn/*_test.cpp dynamics/*_test.cpp train/*_test.cpp agents/*_test.cpp loop/*_test.cpp experiments/*_test.cpp sweep/*_test.cpp)
add_executable(ndrl_torch_tests
  torch_test_main.cpp
  core/gemm_test.cpp
  envs/task_fns_test.cpp
  ${NDRL_TORCH_TEST_SOURCES})
target_link_libraries(ndrl_torch_tests PRIVATE ndrl_torch ndrl_sweep GTest::gtest)
target_precompile_headers(ndrl_torch_tests REUSE_FROM ndrl_torch)
add_dependencies(ndrl_torch_tests ndrl_data)
gtest_discover_tests(ndrl_torch_tests DISCOVERY_TIMEOUT 120)

# Command-line behaviour, run against the real binary.
add_test(NAME e2e.cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cli_test.sh $<TARGET_FILE:ndrl>)
set_tests_properties(e2e.cli PROPERTIES LABELS "e2e")
add_test(NAME e2e.fit_model_and_sample COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/fit_model_test.sh $<TARGET_FILE:ndrl>)
set_tests_properties(e2e.fit_model_and_sample PROPERTIES LABELS "e2e")
add_test(NAME e2e.cartpole_transition
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cartpole_transition_test.sh $<TARGET_FILE:ndrl> ${CMAKE_SOURCE_DIR})
set_tests_properties(e2e.cartpole_transition PROPERTIES LABELS "e2e")
add_test(NAME e2e.cartpole_policy_in_model
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cartpole_policy_test.sh $<TARGET_FILE:ndrl> ${CMAKE_SOURCE_DIR})
set_tests_properties(e2e.cartpole_policy_in_model PROPERTIES LABELS "e2e")
add_test(NAME e2e.cartpole_adaptation
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cartpole_adaptation_test.sh $<TARGET_FILE:ndrl> ${CMAKE_SOURCE_DIR})
set_tests_properties(e2e.cartpole_adaptation PROPERTIES LABELS "e2e")
add_test(NAME e2e.mujoco_planning
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/mujoco_planning_test.sh $<TARGET_FILE:ndrl> ${CMAKE_SOURCE_DIR})
set_tests_properties(e2e.mujoco_planning PROPERTIES LABELS "e2e")
# `ndrl plot` on a run directory named with shell syntax, and its bad-input errors.
add_test(NAME e2e.plot_hostile_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/plot_hostile_test.sh $<TARGET_FILE:ndrl> ${CMAKE_SOURCE_DIR})
set_tests_properties(e2e.plot_hostile_input PROPERTIES LABELS "e2e")

# A SIGKILL aimed inside each file write of a tiny run of every experiment; resumed runs end as
# uninterrupted ones.
add_test(NAME e2e.kill_at_write
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/kill_at_write_test.sh $<TARGET_FILE:ndrl> ${CMAKE_SOURCE_DIR})
# About 140 starts of the binary (a killed run and its rerun per write of five experiments): a
# few minutes on a quiet machine, more than the presets' 900 s on one whose two cores are busy
# with other work (2026-12-22: timed out at 900 s beside two sweep cells, 2 of 5 experiments done).
set_tests_properties(e2e.kill_at_write PROPERTIES LABELS "e2e" TIMEOUT 3600)
add_test(NAME e2e.interrupt COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/interrupt_test.sh $<TARGET_FILE:ndrl> ${CMAKE_SOURCE_DIR})
set_tests_properties(e2e.interrupt PROPERTIES LABELS "e2e")
# Progress lines on and off a terminal, --quiet, and `ndrl status` on the four states of a run.
add_test(NAME e2e.progress_status
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/progress_status_test.sh $<TARGET_FILE:ndrl> ${CMAKE_SOURCE_DIR})
set_tests_properties(e2e.progress_status PROPERTIES LABELS "e2e")
add_test(NAME e2e.sweep_local COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/sweep_local_test.sh $<TARGET_FILE:ndrl> ${CMAKE_SOURCE_DIR})
set_tests_properties(e2e.sweep_local PROPERTIES LABELS "e2e")
# Starts a single-node Slurm cluster on localhost (root, slurm-wlm and munge); exit 77 = skipped.
add_test(NAME e2e.sweep_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/sweep_slurm_test.sh $<TARGET_FILE:ndrl> ${CMAKE_SOURCE_DIR})
set_tests_properties(e2e.sweep_slurm PROPERTIES LABELS "e2e" SKIP_RETURN_CODE 77)

if(EXISTS /usr/bin/python3)
  set(NDRL_TEST_PYTHON /usr/bin/python3)
else()
  set(NDRL_TEST_PYTHON python3)
endif()

# The bad-input table (bad_inputs.tsv): every row a command that must fail with a named exit 2.
add_test(NAME e2e.bad_inputs
         COMMAND ${NDRL_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/bad_inputs_test.py $<TARGET_FILE:ndrl> ${CMAKE_SOURCE_DIR})
set_tests_properties(e2e.bad_inputs PROPERTIES LABELS "e2e")
# `ndrl plot` over a hand-made Fig. 5 sweep (finished, running and pending cells) and over plain
# run directories: the spec §14 claim verdicts and the table of final returns, worked out by hand.
add_test(NAME e2e.fig5_claims
         COMMAND ${NDRL_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/fig5_claims_test.py $<TARGET_FILE:ndrl> ${CMAKE_SOURCE_DIR})
set_tests_properties(e2e.fig5_claims PROPERTIES LABELS "e2e")

# The claim verdicts of the figure scripts, on hand-made curves (Debian's python3, which has
# numpy and matplotlib, as `ndrl plot` uses).
add_test(NAME plot.adaptation_claims
         COMMAND ${NDRL_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot/adaptation_claims_test.py ${CMAKE_SOURCE_DIR}/tools/plot)
set_tests_properties(plot.adaptation_claims PROPERTIES LABELS "plot")
add_test(NAME plot.sweep_panels
         COMMAND ${NDRL_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot/sweep_panels_test.py ${CMAKE_SOURCE_DIR}/tools/plot)
set_tests_properties(plot.sweep_panels PROPERTIES LABELS "plot")

# The Python API (python/ndrl), with pytest through Debian's python3, against the CLI and the
# C++ planner (ndrl_plan_reference).
if(NDRL_PYTHON)
  add_executable(ndrl_plan_reference python/plan_reference.cpp)
  target_link_libraries(ndrl_plan_reference PRIVATE ndrl_torch)
  target_precompile_headers(ndrl_plan_reference REUSE_FROM ndrl_torch)
  add_dependencies(ndrl_plan_reference ndrl_data _ndrl)
  add_test(NAME python.api COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.api PROPERTIES LABELS "python" ENVIRONMENT
    "PYTHONPATH=${NDRL_PYTHON_BUILD_DIR};NDRL_BIN=$<TARGET_FILE:ndrl>;NDRL_PLAN_REFERENCE=$<TARGET_FILE:ndrl_plan_reference>")
  add_test(NAME python.example
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/examples/python/sde_in_the_loop.py --small --out ${CMAKE_CURRENT_BINARY_DIR}/example)
  set_tests_properties(python.example PROPERTIES LABELS "python" ENVIRONMENT "PYTHONPATH=${NDRL_PYTHON_BUILD_DIR};MPLBACKEND=Agg")
endif()
# The C++ package: install into a temporary prefix, then build and run a project that links it.
add_test(NAME package.consumer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(package.consumer PROPERTIES LABELS "package")
