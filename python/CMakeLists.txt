# The Python module `mfp` (pybind11, numpy arrays), built into build/python:
#   PYTHONPATH=build/python python3 -c "import mfp"
# It is Debian's python3 (/usr/bin/python3, whose python3-numpy and python3-pytest
# scripts/install-deps.sh installs) that the module is built for and tested with.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

# The package build/python/mfp: __init__.py and the extension mfp._mfp.
pybind11_add_module(mfp_python mfp_module.cpp)
set_target_properties(mfp_python PROPERTIES OUTPUT_NAME _mfp LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/mfp)
configure_file(mfp/__init__.py ${PROJECT_BINARY_DIR}/python/mfp/__init__.py COPYONLY)
target_link_libraries(mfp_python PRIVATE mfp_commands mfp_io mfp_adapt mfp_solver mfp_generator mfp_core)
mfp_set_warnings(mfp_python)
# Installed beside Debian's own Python modules under the prefix.
install(TARGETS mfp_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/mfp)
install(FILES mfp/__init__.py DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/mfp)
# The interpreter the tests run the module with (tests/CMakeLists.txt).
set(MFP_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
