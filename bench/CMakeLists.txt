find_package(benchmark REQUIRED)
find_package(TBB REQUIRED)

# Clustering speed, working set and quality.
add_executable(bench_clustering bench_clustering.cpp heap_counter.cpp)
target_link_libraries(bench_clustering PRIVATE clusterlab_cluster benchmark::benchmark TBB::tbb)
clusterlab_set_warnings(bench_clustering)

# Traversal and structure builds, through the harness's own code.
if(TARGET clusterlab_harness)
  add_executable(bench_tracing bench_tracing.cpp)
  target_link_libraries(bench_tracing PRIVATE clusterlab_harness benchmark::benchmark TBB::tbb)
  clusterlab_set_warnings(bench_tracing)
endif()
