find_package(GTest REQUIRED)
find_package(TBB REQUIRED)

add_executable(clusterlib_tests
  test_api.cpp
  test_clusters.cpp
  test_connectivity.cpp
  test_cost_model.cpp
  test_fuzz.cpp
  ../fuzz/fuzz_api.cpp
  test_reference_model.cpp
  test_util.cpp
)
target_link_libraries(clusterlib_tests PRIVATE clusterlib clusterlab_scene GTest::gtest_main TBB::tbb)
target_compile_definitions(clusterlib_tests PRIVATE CLUSTERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
clusterlab_set_warnings(clusterlib_tests)
include(GoogleTest)
gtest_discover_tests(clusterlib_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The header is C: this file is compiled as C99 and builds clusters.
add_executable(clusterlib_c_test test_c_api.c)
set_target_properties(clusterlib_c_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF LINKER_LANGUAGE CXX)
target_link_libraries(clusterlib_c_test PRIVATE clusterlib)
clusterlab_set_warnings(clusterlib_c_test)
add_test(NAME clusterlib.c_api COMMAND clusterlib_c_test)

# Packaging: install, then build a consumer with find_package(clusterlib CONFIG),
# and another that uses add_subdirectory. (Not in sanitizer builds: the
# consumers are built without the sanitizer runtime.)
if(NOT CLUSTERLAB_SANITIZE)
add_test(NAME clusterlib.package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_package_test.cmake)
set_tests_properties(clusterlib.package_consumer PROPERTIES TIMEOUT 600)
endif()
