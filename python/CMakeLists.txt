# The Python extension `ndrl` (python/ndrl: the package, module.cpp: its C++ core `_ndrl`), built
# into <build>/python/ndrl, importable with PYTHONPATH=<build>/python, and installed under the
# interpreter's dist-packages. It links the LibTorch that Debian's python3-torch also loads, so
# tensors cross without copies.
pybind11_add_module(_ndrl MODULE module.cpp)
target_link_libraries(_ndrl PRIVATE ndrl_plot ndrl_torch ndrl_sweep ${NDRL_TORCH_PYTHON_LIBRARY})
target_include_directories(_ndrl PRIVATE ${CMAKE_SOURCE_DIR}/apps)
target_compile_options(_ndrl PRIVATE ${NDRL_WARNINGS})
set_target_properties(_ndrl PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${NDRL_PYTHON_BUILD_DIR}/ndrl)
add_dependencies(_ndrl ndrl_data)

file(GLOB NDRL_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ndrl/*.py ${CMAKE_CURRENT_SOURCE_DIR}/ndrl/*.pyi)
add_custom_target(ndrl_python_package ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${NDRL_PYTHON_BUILD_DIR}/ndrl
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${NDRL_PYTHON_FILES} ${NDRL_PYTHON_BUILD_DIR}/ndrl
  DEPENDS ${NDRL_PYTHON_FILES}
  COMMENT "Copying the ndrl Python package to ${NDRL_PYTHON_BUILD_DIR}/ndrl")
add_dependencies(_ndrl ndrl_python_package)

install(TARGETS _ndrl LIBRARY DESTINATION ${NDRL_PYTHON_INSTALL_DIR}/ndrl)
install(FILES ${NDRL_PYTHON_FILES} DESTINATION ${NDRL_PYTHON_INSTALL_DIR}/ndrl)
