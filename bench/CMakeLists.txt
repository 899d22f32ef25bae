find_package(benchmark REQUIRED)

add_executable(bench_envs env_bench.cpp)
target_link_libraries(bench_envs PRIVATE ndrl_envs benchmark::benchmark)
add_dependencies(bench_envs ndrl_data)

add_executable(bench_torch torch_bench.cpp)
target_link_libraries(bench_torch PRIVATE ndrl_torch benchmark::benchmark)
target_precompile_headers(bench_torch REUSE_FROM ndrl_torch)

add_executable(bench_ensemble ensemble_bench.cpp)
target_link_libraries(bench_ensemble PRIVATE ndrl_torch benchmark::benchmark)
target_precompile_headers(bench_ensemble REUSE_FROM ndrl_torch)

add_executable(bench_models models_bench.cpp)
target_link_libraries(bench_models PRIVATE ndrl_torch benchmark::benchmark)
target_precompile_headers(bench_models REUSE_FROM ndrl_torch)

add_executable(bench_sac sac_bench.cpp)
target_link_libraries(bench_sac PRIVATE ndrl_torch benchmark::benchmark)
target_precompile_headers(bench_sac REUSE_FROM ndrl_torch)

add_executable(bench_planner planner_bench.cpp)
target_link_libraries(bench_planner PRIVATE ndrl_torch benchmark::benchmark)
target_precompile_headers(bench_planner REUSE_FROM ndrl_torch)
add_dependencies(bench_planner ndrl_data)

add_executable(bench_loop loop_bench.cpp)
target_link_libraries(bench_loop PRIVATE ndrl_torch benchmark::benchmark)
target_precompile_headers(bench_loop REUSE_FROM ndrl_torch)
add_dependencies(bench_loop ndrl_data)

# Not a Google Benchmark: the peak memory of the model pool's resize (results/perf/pool-resize-peak-*.txt).
add_executable(pool_resize_peak pool_resize_peak.cpp)
target_link_libraries(pool_resize_peak PRIVATE ndrl_torch)

# Not a Google Benchmark: the peak memory of a checkpoint of the model pool, streamed and held in
# memory (results/perf/checkpoint-peak-*.txt).
add_executable(checkpoint_peak checkpoint_peak.cpp)
target_link_libraries(checkpoint_peak PRIVATE ndrl_torch)
