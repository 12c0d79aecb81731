find_package(GTest REQUIRED)
find_package(TBB REQUIRED)

# Helpers shared by the two test programs: generated inputs and the checks.
add_library(clusterlib_test_util STATIC test_util.cpp tie_order.cpp)
target_link_libraries(clusterlib_test_util PUBLIC clusterlib GTest::gtest TBB::tbb)
clusterlab_set_warnings(clusterlib_test_util)

# The library tests: clusterlib, GoogleTest and TBB only.
add_executable(clusterlib_tests
  test_api.cpp
  test_clusters.cpp
  test_connectivity.cpp
  test_cost_model.cpp
  test_fuzz.cpp
  ../fuzz/fuzz_api.cpp
  test_reference_model.cpp
  test_stable_partition.cpp
  test_tie_order.cpp
)
target_link_libraries(clusterlib_tests PRIVATE clusterlib_test_util GTest::gtest_main)
clusterlab_set_warnings(clusterlib_tests)
include(GoogleTest)
gtest_discover_tests(clusterlib_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The same checks on the shared glTF scenes, through the harness's scene
# loader (clusterlab_scene and clusterlab_cluster, harness/CMakeLists.txt).
if(CLUSTERLAB_BUILD_SCENE_TESTS)
  add_executable(clusterlib_scene_tests test_scenes.cpp scene_meshes.cpp)
  target_link_libraries(clusterlib_scene_tests PRIVATE clusterlib_test_util clusterlab_cluster GTest::gtest_main)
  clusterlab_set_warnings(clusterlib_scene_tests)
  gtest_discover_tests(clusterlib_scene_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()

# ThreadSanitizer's canary (scripts/tsan-tests.sh): races in our own code
# must still be reported through the TSan build's edges and suppressions.
if(CLUSTERLAB_TSAN)
  add_executable(tsan_canary tsan_canary.cpp)
  target_include_directories(tsan_canary PRIVATE ${PROJECT_SOURCE_DIR}/common)
  target_link_libraries(tsan_canary PRIVATE TBB::tbb)
  clusterlab_set_warnings(tsan_canary)
endif()

# The header is C: this file is compiled as C99 and builds clusters.
add_executable(clusterlib_c_test test_c_api.c)
set_target_properties(clusterlib_c_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF LINKER_LANGUAGE CXX)
target_link_libraries(clusterlib_c_test PRIVATE clusterlib)
clusterlab_set_warnings(clusterlib_c_test)
add_test(NAME clusterlib.c_api COMMAND clusterlib_c_test)

# Packaging: install, then build a consumer with find_package(clusterlib CONFIG),
# and another that uses add_subdirectory. (Not in sanitizer builds: the
# consumers are built without the sanitizer runtime.)
if(NOT CLUSTERLAB_SANITIZE AND NOT CLUSTERLAB_TSAN)
add_test(NAME clusterlib.package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_package_test.cmake)
set_tests_properties(clusterlib.package_consumer PROPERTIES TIMEOUT 600)
endif()
