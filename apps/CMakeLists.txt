add_executable(ndrl ndrl.cpp)
target_link_libraries(ndrl PRIVATE ndrl_torch ndrl_sweep CLI11::CLI11)
target_precompile_headers(ndrl REUSE_FROM ndrl_torch)
target_compile_options(ndrl PRIVATE ${NDRL_WARNINGS})
# The commit every run directory records (provenance.csv); "-dirty" when the tree had changes.
execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE NDRL_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_rc)
if(NOT git_rc EQUAL 0 OR NDRL_GIT_COMMIT STREQUAL "")
  set(NDRL_GIT_COMMIT "unknown")
endif()
target_compile_definitions(ndrl PRIVATE NDRL_GIT_COMMIT="${NDRL_GIT_COMMIT}")
add_dependencies(ndrl ndrl_data)
