# The clusterlab command and the modules it is made of.
find_package(TBB REQUIRED)
find_package(nlohmann_json REQUIRED)

# clusterlab_scene: meshes (procedural, glTF, the shared scenes), clusterlib's
# input for them and cluster statistics; no Embree. Linked by the command,
# the benchmarks and clusterlib's scene tests. The root CMakeLists.txt adds
# this folder for any of them; the rest needs the harness.
add_library(clusterlab_scene STATIC
  # base/: JSON nesting limits, the bounded reader of outside files, the checked writer
  src/base/json_depth.cpp src/base/outside_file.cpp src/base/checked_write.cpp
  # scene/: built-in scenes, glTF files, the shared scenes
  src/scene/mesh.cpp src/scene/procedural.cpp src/scene/gltf_loader.cpp src/scene/gltf_file.cpp
  src/scene/gltf_references.cpp src/scene/shared_scenes.cpp src/scene/scene_lookup.cpp
  # cluster/: clusterings and what needs no Embree
  src/cluster/cluster_stats.cpp src/cluster/clusterlib_input.cpp src/cluster/clusterlib_clustering.cpp src/cluster/clustering.cpp src/cluster/clu_file.cpp
  src/cluster/knobs.cpp)
target_include_directories(clusterlab_scene PUBLIC src)
# Position-independent, as clusterlib is: the Python module links both into
# a shared object.
set_target_properties(clusterlab_scene PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(clusterlab_scene PUBLIC clusterlib PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(clusterlab_scene PRIVATE CLUSTERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
clusterlab_set_warnings(clusterlab_scene)
# tinygltf's header is not clean under our warnings; only its one file is relaxed.
set_source_files_properties(src/scene/gltf_loader.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-pedantic;-Wno-unused-parameter")

# The glTF loader's tests need only the scene modules, so the sanitizer build
# (no harness, no Embree) runs them too.
if(CLUSTERLAB_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(nlohmann_json REQUIRED)
  add_executable(gltf_loader_tests tests/test_gltf.cpp tests/test_gltf_hostile.cpp tests/test_gltf_conformance.cpp)
  target_link_libraries(gltf_loader_tests PRIVATE clusterlab_scene nlohmann_json::nlohmann_json GTest::gtest_main)
  clusterlab_set_warnings(gltf_loader_tests)
  include(GoogleTest)
  gtest_discover_tests(gltf_loader_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()

# clusterlab_records: the result files the commands read back and compare
# (points.jsonl, sweep.json, run.json as compare reads it) and the comparison
# itself; no Embree, no OpenImageIO. Linked by the harness and by the fuzz
# targets of those readers.
if(CLUSTERLAB_BUILD_HARNESS OR CLUSTERLAB_LIBFUZZER)
  add_library(clusterlab_records STATIC
    src/base/json_file.cpp src/base/json_csv.cpp src/base/float_text.cpp src/base/metric_catalogue.cpp src/base/folder_lock.cpp
    src/sweep/record_key.cpp src/sweep/grid_lists.cpp src/sweep/sweep_points.cpp src/sweep/sweep_folder.cpp
    src/compare/compare_input.cpp src/compare/compare_metrics.cpp src/compare/comparison.cpp)
  target_link_libraries(clusterlab_records PUBLIC clusterlab_scene nlohmann_json::nlohmann_json TBB::tbb)
  target_include_directories(clusterlab_records PRIVATE ${PROJECT_SOURCE_DIR}/common)
  clusterlab_set_warnings(clusterlab_records)
endif()

# The fuzz targets of the readers: the glTF loader, the .clu reader, the
# sweep files (points.jsonl, sweep.json: resume and merge) and compare's
# input, no Embree (scripts/fuzz.sh runs them; the seeds are in fuzz/corpus/).
if(CLUSTERLAB_LIBFUZZER)
  add_library(clusterlab_fuzz_support STATIC fuzz/fuzz_files.cpp fuzz/scene_guarantees.cpp)
  target_link_libraries(clusterlab_fuzz_support PUBLIC clusterlab_scene)
  clusterlab_set_warnings(clusterlab_fuzz_support)
  foreach(reader gltf_glb gltf_text clu points compare_input)
    add_executable(${reader}_fuzz fuzz/fuzz_${reader}.cpp)
    target_link_libraries(${reader}_fuzz PRIVATE clusterlab_fuzz_support clusterlab_records)
    target_link_options(${reader}_fuzz PRIVATE -fsanitize=fuzzer)
    clusterlab_set_warnings(${reader}_fuzz)
  endforeach()
  # Writes the seed corpus of every fuzz target (fuzz/corpus/, committed).
  add_executable(make_fuzz_seeds fuzz/make_fuzz_seeds.cpp)
  target_link_libraries(make_fuzz_seeds PRIVATE clusterlab_records nlohmann_json::nlohmann_json)
  clusterlab_set_warnings(make_fuzz_seeds)
endif()

if(CLUSTERLAB_BUILD_HARNESS)
  find_package(embree 3 REQUIRED)
  find_package(PkgConfig REQUIRED)
  # Debian 12's OpenImageIO CMake config is broken (missing OpenCV headers):
  # pkg-config finds it instead. Without it (CLUSTERLAB_IMAGES=OFF) the
  # image functions throw and the command refuses to run without --no-images.
  if(CLUSTERLAB_IMAGES)
    pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
    set(CLUSTERLAB_IMAGE_SOURCES src/report/images.cpp)
    set(CLUSTERLAB_IMAGE_LIBRARIES PkgConfig::OIIO)
  else()
    set(CLUSTERLAB_IMAGE_SOURCES src/report/images_unavailable.cpp)
    set(CLUSTERLAB_IMAGE_LIBRARIES)
  endif()
  find_package(nlohmann_json REQUIRED)
  find_package(CLI11 REQUIRED)
  find_library(MESHOPTIMIZER_LIBRARY meshoptimizer REQUIRED)

  # The commit and whether the tree was dirty, taken at every build into a
  # generated header (cmake/BuildIdentity.cmake), which changes only when
  # HEAD or the tree's state does: `clusterlab --version` and run.json say
  # what was built, not what was configured.
  set(CLUSTERLAB_IDENTITY_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/build_identity.hpp)
  add_custom_target(clusterlab_build_identity
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CLUSTERLAB_IDENTITY_HEADER}
            -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/BuildIdentity.cmake
    BYPRODUCTS ${CLUSTERLAB_IDENTITY_HEADER}
    COMMENT "" VERBATIM)

  # Everything of the command but main(), so tests and benchmarks link the
  # same code.
  set(CLUSTERLAB_HARNESS_SOURCES
    # base/: no harness dependencies
    src/base/interrupt.cpp src/base/progress.cpp src/base/rank_correlation.cpp
    src/base/spread.cpp src/base/machine_load.cpp src/base/cpu_pin.cpp src/base/results_folder.cpp src/base/thread_limit.cpp
    # cluster/: the method table and the metrics that need the whole clustering
    src/cluster/methods.cpp src/cluster/cluster_metrics.cpp src/cluster/cluster_table.cpp
    # trace/: Embree and the rays
    src/trace/embree_device.cpp src/trace/structures.cpp src/trace/environment.cpp src/trace/pierce.cpp src/trace/reference_bvh.cpp src/trace/traversal_cost.cpp src/trace/traceable_scene.cpp
    src/trace/tracing.cpp src/trace/views.cpp
    # measure/: the stages of a run
    src/measure/options_check.cpp src/measure/run_arguments.cpp src/measure/run_record.cpp src/measure/stages.cpp
    src/measure/timing_protocol.cpp
    # run/: the run command's work
    src/run/run.cpp
    # report/: what a run writes and reads back
    src/report/run_report.cpp src/report/pictures.cpp ${CLUSTERLAB_IMAGE_SOURCES} src/report/replay.cpp src/report/plots.cpp
    # sweep/, tune/, compare/: the commands' work, without the command line
    src/sweep/sweep.cpp src/sweep/calibrate.cpp src/sweep/sweep_grid.cpp
    src/sweep/sweep_sheet.cpp src/sweep/sweep_summary.cpp src/sweep/merge.cpp
    src/tune/tune.cpp src/tune/tune_objective.cpp src/tune/verification.cpp src/tune/tune_report.cpp
    src/compare/compare.cpp src/compare/compare_report.cpp)
  add_library(clusterlab_harness STATIC ${CLUSTERLAB_HARNESS_SOURCES})
  target_link_libraries(clusterlab_harness PUBLIC clusterlab_records clusterlab_scene embree ${CLUSTERLAB_IMAGE_LIBRARIES} nlohmann_json::nlohmann_json
                                                  ${MESHOPTIMIZER_LIBRARY} TBB::tbb)
  target_include_directories(clusterlab_harness PRIVATE ${PROJECT_SOURCE_DIR}/common
                                                        ${CMAKE_CURRENT_BINARY_DIR}/generated)
  add_dependencies(clusterlab_harness clusterlab_build_identity)
  target_compile_definitions(clusterlab_harness PUBLIC CLUSTERLAB_IMAGES=$<BOOL:${CLUSTERLAB_IMAGES}>)
  clusterlab_set_warnings(clusterlab_harness)
  # plot_sweep.py is found in the source tree when no copy sits next to the executable.
  set_source_files_properties(src/report/plots.cpp PROPERTIES COMPILE_DEFINITIONS CLUSTERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # OpenImageIO's headers are not clean under -Wconversion.
  set_source_files_properties(src/report/images.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-sign-conversion")

  # cli/: the command line, the only layer that includes CLI11 and prints.
  add_executable(clusterlab src/cli/main.cpp src/cli/terminal.cpp src/cli/compare_command.cpp src/cli/run_command.cpp
                            src/cli/sweep_command.cpp src/cli/tune_command.cpp)
  target_link_libraries(clusterlab PRIVATE clusterlab_harness CLI11::CLI11)
  target_include_directories(clusterlab PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  add_dependencies(clusterlab clusterlab_build_identity)
  clusterlab_set_warnings(clusterlab)

  # `cmake --install`: the command, plot_sweep.py beside it (where the
  # command looks first) and the Slurm job script.
  include(GNUInstallDirs)
  install(TARGETS clusterlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_sweep.py DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/sweep-array.sbatch DESTINATION ${CMAKE_INSTALL_DATADIR}/clusterlab)

  if(CLUSTERLAB_BUILD_TESTS)
    add_subdirectory(tests)
  endif()
endif()
