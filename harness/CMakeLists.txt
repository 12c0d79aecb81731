# The clusterlab command and the modules it is made of.
#
# clusterlab_scene: meshes (procedural and glTF) and their clustering items;
# linked by the command, the benchmarks and the tests.
add_library(clusterlab_scene STATIC src/mesh.cpp src/gltf_loader.cpp src/cluster_stats.cpp)
target_include_directories(clusterlab_scene PUBLIC src)
target_link_libraries(clusterlab_scene PUBLIC clusterlib)
clusterlab_set_warnings(clusterlab_scene)
# tinygltf's header is not clean under our warnings; only its one file is relaxed.
set_source_files_properties(src/gltf_loader.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-pedantic;-Wno-unused-parameter")

# Until the harness issue lands the command is a small example: it clusters a
# built-in generated mesh and prints what it made.
if(CLUSTERLAB_BUILD_HARNESS)
  add_executable(clusterlab src/main.cpp)
  target_link_libraries(clusterlab PRIVATE clusterlab_scene)
  clusterlab_set_warnings(clusterlab)
  if(CLUSTERLAB_BUILD_TESTS)
    add_test(NAME harness.example_runs COMMAND clusterlab --triangles 20000)
  endif()
endif()
