# `ndrl plot`, shared by the executable and the Python module.
add_library(ndrl_plot STATIC plot.cpp)
target_link_libraries(ndrl_plot PUBLIC ndrl_torch ndrl_sweep)
target_compile_options(ndrl_plot PRIVATE ${NDRL_WARNINGS})

add_executable(ndrl ndrl.cpp)
target_link_libraries(ndrl PRIVATE ndrl_plot ndrl_torch ndrl_sweep CLI11::CLI11)
target_precompile_headers(ndrl REUSE_FROM ndrl_torch)
target_compile_options(ndrl PRIVATE ${NDRL_WARNINGS})
add_dependencies(ndrl ndrl_data)
