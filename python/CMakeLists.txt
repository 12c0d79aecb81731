# The Python module `clusterlab` (doc/python.md): the package's Python files
# and its native half, _native (pybind11), laid out together in
# BUILD/python/clusterlab/, so that PYTHONPATH=BUILD/python imports it.
# Built for /usr/bin/python3 when it exists (Debian's, the interpreter with
# numpy and pandas); -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "clusterlab: the Python module is not built (needs python3-dev and python3-pybind11)")
  return()
endif()

find_package(TBB REQUIRED)
set(CLUSTERLAB_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
pybind11_add_module(clusterlab_native MODULE src/native_module.cpp)
set_target_properties(clusterlab_native PROPERTIES OUTPUT_NAME _native
                                                   LIBRARY_OUTPUT_DIRECTORY ${CLUSTERLAB_PYTHON_DIR}/clusterlab)
target_link_libraries(clusterlab_native PRIVATE clusterlab_scene TBB::tbb)
clusterlab_set_warnings(clusterlab_native)
# pybind11's headers are not clean under -Wconversion and -Wpedantic.
target_compile_options(clusterlab_native PRIVATE -Wno-conversion -Wno-sign-conversion -Wno-pedantic)

# The package's Python files beside _native.
set(CLUSTERLAB_PYTHON_FILES clusterlab/__init__.py clusterlab/results.py)
foreach(file ${CLUSTERLAB_PYTHON_FILES})
  configure_file(${file} ${CLUSTERLAB_PYTHON_DIR}/${file} COPYONLY)
endforeach()

if(CLUSTERLAB_BUILD_TESTS)
  # pytest over tests/, with the module from the build folder and the
  # command (for the .clu and results comparisons) from harness/.
  add_test(NAME python.module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.module PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CLUSTERLAB_PYTHON_DIR};CLUSTERLAB=$<TARGET_FILE:clusterlab>;CLUSTERLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 600)
endif()
