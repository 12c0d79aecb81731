# The Python module `clusterlab` (doc/python.md): the package's Python files
# and its native half, _native (pybind11), laid out together in
# BUILD/python/clusterlab/, so that PYTHONPATH=BUILD/python imports it.
# Built for /usr/bin/python3 when it exists (Debian's, the interpreter with
# numpy and pandas); -DPython3_EXECUTABLE=... picks another.
# Under ThreadSanitizer the interpreter would have to load the TSan runtime
# first, and its uninstrumented threads would drown the reports: not built.
if(CLUSTERLAB_TSAN)
  message(STATUS "clusterlab: the Python module is not built under ThreadSanitizer")
  return()
endif()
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
target_link_libraries(clusterlab_native PRIVATE clusterlab_cluster TBB::tbb)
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
  set(CLUSTERLAB_PYTHON_TEST_ENVIRONMENT
      "PYTHONPATH=${CLUSTERLAB_PYTHON_DIR};CLUSTERLAB=$<TARGET_FILE:clusterlab>;CLUSTERLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(CLUSTERLAB_SANITIZE)
    # The interpreter is not instrumented: the ASan and UBSan runtimes are
    # preloaded so the module can load, and leak detection is off (the
    # interpreter's own allocations at exit are not leaks of ours).
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE CLUSTERLAB_ASAN_RUNTIME
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE CLUSTERLAB_UBSAN_RUNTIME
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND CLUSTERLAB_PYTHON_TEST_ENVIRONMENT "LD_PRELOAD=${CLUSTERLAB_ASAN_RUNTIME}:${CLUSTERLAB_UBSAN_RUNTIME}"
         "ASAN_OPTIONS=detect_leaks=0")
  endif()
  add_test(NAME python.module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.module PROPERTIES ENVIRONMENT "${CLUSTERLAB_PYTHON_TEST_ENVIRONMENT}" TIMEOUT 900)
endif()
