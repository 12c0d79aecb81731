# The clusterlab command. Until the harness issue lands it is a small example:
# it clusters a built-in generated mesh and prints what it made.
add_executable(clusterlab src/main.cpp)
target_link_libraries(clusterlab PRIVATE clusterlib)
clusterlab_set_warnings(clusterlab)
if(CLUSTERLAB_BUILD_TESTS)
  add_test(NAME harness.example_runs COMMAND clusterlab --triangles 20000)
endif()
