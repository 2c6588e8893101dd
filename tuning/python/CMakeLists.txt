# The Python package hydestoc: the C++ module _hydestoc (pybind11) and the
# package's Python files, laid out in the build tree as they are installed,
# so that PYTHONPATH=build/python imports it.
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

set(package_dir ${CMAKE_BINARY_DIR}/python/hydestoc)
# NO_EXTRAS: no link-time optimisation (its serial-compilation warning).
pybind11_add_module(_hydestoc NO_EXTRAS module.cpp python_setup.cpp)
target_link_libraries(_hydestoc PRIVATE hydestoc_training)
set_target_properties(_hydestoc PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  CXX_VISIBILITY_PRESET hidden)

set(python_files __init__.py env.py)
foreach(file ${python_files})
  configure_file(hydestoc/${file} ${package_dir}/${file} COPYONLY)
endforeach()

# Debian's python3 looks in PREFIX/lib/python3/dist-packages.
set(HYDESTOC_PYTHON_DESTINATION lib/python3/dist-packages/hydestoc)
install(TARGETS _hydestoc LIBRARY DESTINATION ${HYDESTOC_PYTHON_DESTINATION})
list(TRANSFORM python_files PREPEND hydestoc/)
install(FILES ${python_files} DESTINATION ${HYDESTOC_PYTHON_DESTINATION})
