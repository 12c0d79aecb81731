# The clusterlab command and the modules it is made of.
find_package(TBB REQUIRED)
find_package(nlohmann_json REQUIRED)

# clusterlab_scene: meshes (procedural, glTF, the shared scenes), clusterlib's
# input for them and cluster statistics; no Embree. Linked by the command,
# the benchmarks and clusterlib's scene tests. The root CMakeLists.txt adds
# this folder for any of them; the rest needs the harness.
add_library(clusterlab_scene STATIC src/mesh.cpp src/procedural.cpp src/gltf_loader.cpp src/gltf_file.cpp
                                    src/json_depth.cpp src/gltf_references.cpp src/cluster_stats.cpp
                                    src/clusterlib_input.cpp src/shared_scenes.cpp src/clustering.cpp src/clu_file.cpp)
target_include_directories(clusterlab_scene PUBLIC src)
target_link_libraries(clusterlab_scene PUBLIC clusterlib PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(clusterlab_scene PRIVATE CLUSTERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
clusterlab_set_warnings(clusterlab_scene)
# tinygltf's header is not clean under our warnings; only its one file is relaxed.
set_source_files_properties(src/gltf_loader.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-pedantic;-Wno-unused-parameter")

# The glTF loader's tests need only the scene modules, so the sanitizer build
# (no harness, no Embree) runs them too.
if(CLUSTERLAB_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(nlohmann_json REQUIRED)
  add_executable(gltf_loader_tests tests/test_gltf.cpp)
  target_link_libraries(gltf_loader_tests PRIVATE clusterlab_scene nlohmann_json::nlohmann_json GTest::gtest_main)
  clusterlab_set_warnings(gltf_loader_tests)
  include(GoogleTest)
  gtest_discover_tests(gltf_loader_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()

# The fuzz targets of the scene readers: the glTF loader and the .clu reader,
# no Embree (scripts/fuzz.sh runs them; the seeds are in fuzz/corpus/).
if(CLUSTERLAB_LIBFUZZER)
  add_library(clusterlab_fuzz_support STATIC fuzz/fuzz_files.cpp fuzz/scene_guarantees.cpp)
  target_link_libraries(clusterlab_fuzz_support PUBLIC clusterlab_scene)
  clusterlab_set_warnings(clusterlab_fuzz_support)
  foreach(reader gltf_glb gltf_text clu)
    add_executable(${reader}_fuzz fuzz/fuzz_${reader}.cpp)
    target_link_libraries(${reader}_fuzz PRIVATE clusterlab_fuzz_support)
    target_link_options(${reader}_fuzz PRIVATE -fsanitize=fuzzer)
    clusterlab_set_warnings(${reader}_fuzz)
  endforeach()
  # Writes the seed corpus of every fuzz target (fuzz/corpus/, committed).
  add_executable(make_fuzz_seeds fuzz/make_fuzz_seeds.cpp)
  target_link_libraries(make_fuzz_seeds PRIVATE clusterlab_scene nlohmann_json::nlohmann_json)
  clusterlab_set_warnings(make_fuzz_seeds)
endif()

if(CLUSTERLAB_BUILD_HARNESS)
  find_package(embree 3 REQUIRED)
  find_package(PkgConfig REQUIRED)
  # Debian 12's OpenImageIO CMake config is broken (missing OpenCV headers):
  # pkg-config finds it instead.
  pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
  find_package(nlohmann_json REQUIRED)
  find_package(CLI11 REQUIRED)
  find_library(MESHOPTIMIZER_LIBRARY meshoptimizer REQUIRED)

  execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE CLUSTERLAB_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT CLUSTERLAB_GIT_COMMIT)
    set(CLUSTERLAB_GIT_COMMIT unknown)
  endif()

  # Everything of the command but main(), so tests and benchmarks link the
  # same code.
  add_library(clusterlab_harness STATIC
    src/compare.cpp src/compare_input.cpp src/json_file.cpp src/replay.cpp src/compare_metrics.cpp src/compare_report.cpp
    src/embree_layer.cpp src/environment.cpp src/images.cpp src/methods.cpp src/metrics.cpp src/pictures.cpp
    src/interrupt.cpp src/pierce.cpp src/report.cpp src/results_folder.cpp src/run.cpp src/traceable_scene.cpp src/tracing.cpp
    src/views.cpp src/merge.cpp src/rank_correlation.cpp src/sweep.cpp src/sweep_folder.cpp src/sweep_grid.cpp
    src/sweep_points.cpp src/sweep_sheet.cpp src/sweep_summary.cpp src/sweep_plots.cpp src/tune.cpp src/tune_objective.cpp
    src/tune_report.cpp)
  target_link_libraries(clusterlab_harness PUBLIC clusterlab_scene embree PkgConfig::OIIO nlohmann_json::nlohmann_json
                                                  ${MESHOPTIMIZER_LIBRARY} TBB::tbb)
  target_include_directories(clusterlab_harness PRIVATE ${PROJECT_SOURCE_DIR}/common)
  target_compile_definitions(clusterlab_harness PRIVATE CLUSTERLAB_GIT_COMMIT="${CLUSTERLAB_GIT_COMMIT}"
                                                        CLUSTERLAB_VERSION="${PROJECT_VERSION}")
  clusterlab_set_warnings(clusterlab_harness)
  # plot_sweep.py is found in the source tree when no copy sits next to the executable.
  set_source_files_properties(src/sweep_plots.cpp PROPERTIES COMPILE_DEFINITIONS CLUSTERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # OpenImageIO's headers are not clean under -Wconversion.
  set_source_files_properties(src/images.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-sign-conversion")

  add_executable(clusterlab src/main.cpp src/compare_command.cpp src/run_command.cpp src/sweep_command.cpp
                            src/tune_command.cpp)
  target_link_libraries(clusterlab PRIVATE clusterlab_harness CLI11::CLI11)
  clusterlab_set_warnings(clusterlab)

  if(CLUSTERLAB_BUILD_TESTS)
    add_subdirectory(tests)
  endif()
endif()
