find_package(benchmark REQUIRED)

add_executable(bench_envs env_bench.cpp)
target_link_libraries(bench_envs PRIVATE ndrl_envs benchmark::benchmark)
add_dependencies(bench_envs ndrl_data)
