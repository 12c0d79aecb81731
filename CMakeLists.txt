cmake_minimum_required(VERSION 3.22)
project(clusterlab VERSION 0.1.0 LANGUAGES C CXX)

# Defaults for a build of this repository; a parent project that uses
# add_subdirectory gets only the library.
include(CMakeDependentOption)
option(CLUSTERLAB_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(CLUSTERLAB_BUILD_BENCH "Build the Google Benchmark suites in bench/" ${PROJECT_IS_TOP_LEVEL})
option(CLUSTERLAB_BUILD_HARNESS "Build the clusterlab command in harness/" ${PROJECT_IS_TOP_LEVEL})
# Off, clusterlib's tests need only clusterlib, GoogleTest and TBB.
option(CLUSTERLAB_BUILD_SCENE_TESTS
       "With the tests, also build clusterlib_scene_tests: the library tests on the glTF scenes of ../shared/scenes, which link the scene loader of harness/ (tinygltf). Defaults to CLUSTERLAB_BUILD_HARNESS; the sanitizer build (scripts/build.sh sanitize) turns it on"
       ${CLUSTERLAB_BUILD_HARNESS})
option(CLUSTERLAB_BUILD_PYTHON
       "With the harness, build the Python module clusterlab (python/) when python3-dev and python3-pybind11 are found"
       ${PROJECT_IS_TOP_LEVEL})
# OFF: a command without OpenImageIO (and its ~250 shared libraries) for
# compute nodes that lack it; it runs with --no-images only (base/build_features.hpp).
option(CLUSTERLAB_IMAGES "The clusterlab command writes images (needs OpenImageIO)" ON)
option(NVCLUSTER_BUILDER_SHARED "Build clusterlib as a shared library" OFF)
option(CLUSTERLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CLUSTERLAB_TSAN "Build with ThreadSanitizer" OFF)
option(CLUSTERLAB_WERROR "Treat compiler warnings as errors" OFF)
# The libFuzzer targets (clang only; scripts/build.sh fuzz, scripts/fuzz.sh):
# clusterlib_fuzz, and the harness's readers gltf_glb_fuzz, gltf_text_fuzz, clu_fuzz, points_fuzz,
# compare_input_fuzz.
option(CLUSTERLAB_LIBFUZZER "Build the libFuzzer targets (clang only)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES AND PROJECT_IS_TOP_LEVEL)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Warnings)
include(Sanitizers)

if(CLUSTERLAB_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(clusterlib)
# harness/ also holds the core folders (scene, cluster, records, ...) that the benchmarks
# and clusterlib's scene tests link.
if(CLUSTERLAB_BUILD_HARNESS OR CLUSTERLAB_BUILD_BENCH OR (CLUSTERLAB_BUILD_TESTS AND CLUSTERLAB_BUILD_SCENE_TESTS)
   OR CLUSTERLAB_LIBFUZZER)
  add_subdirectory(harness)
endif()
if(CLUSTERLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(CLUSTERLAB_BUILD_PYTHON AND CLUSTERLAB_BUILD_HARNESS)
  add_subdirectory(python)
endif()
