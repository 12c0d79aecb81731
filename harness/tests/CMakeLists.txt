find_package(GTest REQUIRED)
# The build without OpenImageIO runs the command with --no-images only: the
# tests that need its images are left out of it (they run in the others),
# and the small run passes the flag.
set(CLUSTERLAB_TEST_NO_IMAGES)
if(NOT CLUSTERLAB_IMAGES)
  set(CLUSTERLAB_TEST_NO_IMAGES --no-images)
endif()
add_executable(harness_tests test_structures.cpp $<$<BOOL:${CLUSTERLAB_IMAGES}>:test_images.cpp> test_timing_protocol.cpp test_traversal_cost.cpp test_clu.cpp test_run.cpp test_metrics.cpp test_views.cpp test_replay.cpp
                             test_pierce.cpp test_traceable.cpp test_compare.cpp test_results.cpp test_checks.cpp
                             test_sweep.cpp test_tune.cpp test_files.cpp)
target_link_libraries(harness_tests PRIVATE clusterlab_harness GTest::gtest_main)
target_compile_definitions(harness_tests PRIVATE CLUSTERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
clusterlab_set_warnings(harness_tests)
include(GoogleTest)
gtest_discover_tests(harness_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# The glTF loader's tests: the scene folder alone.
add_executable(gltf_loader_tests test_gltf.cpp test_gltf_hostile.cpp test_gltf_conformance.cpp)
target_link_libraries(gltf_loader_tests PRIVATE clusterlab_scene GTest::gtest_main)
clusterlab_set_warnings(gltf_loader_tests)
gtest_discover_tests(gltf_loader_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The command itself: --help, a small run, and clear errors for a bad scene and a bad value.
add_test(NAME harness.help COMMAND clusterlab --help)
add_test(NAME harness.run_small COMMAND clusterlab run --triangles 20000 --width 64 --height 48 ${CLUSTERLAB_TEST_NO_IMAGES}
                                         --out ${CMAKE_CURRENT_BINARY_DIR}/run_small)
add_test(NAME harness.bad_scene COMMAND clusterlab run --scene no-such-file.glb --out ${CMAKE_CURRENT_BINARY_DIR}/run_bad)
set_tests_properties(harness.bad_scene PROPERTIES WILL_FAIL TRUE)
# A value out of range is refused by validateOptions, before any work.
add_test(NAME harness.bad_option COMMAND clusterlab run --width 0 --out ${CMAKE_CURRENT_BINARY_DIR}/run_bad_option)
set_tests_properties(harness.bad_option PROPERTIES WILL_FAIL TRUE)
# --pin: a CPU the process may not use is refused with the reason, exit 1, nothing written (run and sweep);
# a pin to CPU 0 runs and records it.
add_test(NAME harness.pin COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pin_option.sh
                                   $<TARGET_FILE:clusterlab> ${CMAKE_CURRENT_BINARY_DIR})

# --up: a value other than x, y or z is refused with the choices; z is recorded in settings.up, and its
# top view looks down -z.
add_test(NAME harness.up_axis COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/up_axis.sh
                                   $<TARGET_FILE:clusterlab> ${CMAKE_CURRENT_BINARY_DIR})

# The regression gate (scripts/gate.sh, results/reference): it fails on a
# deliberately worse clustering, and passes with the shared scenes absent.
add_test(NAME gate.catches_worse COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gate_catches_worse.sh
                                         $<TARGET_FILE:clusterlab> ${CMAKE_CURRENT_BINARY_DIR}/gate_worse)
if(CLUSTERLAB_IMAGES)  # writes images
  add_test(NAME gate.without_shared_scenes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gate_without_shared.sh
                                                   ${CMAKE_CURRENT_BINARY_DIR}/gate_no_shared $<TARGET_FILE:clusterlab>)
endif()
# Ctrl-C and SIGTERM stop a run cleanly: exit 130 or 143, one line, nothing left behind.
add_test(NAME harness.interrupt_int COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_run.sh $<TARGET_FILE:clusterlab>
                                            ${CMAKE_CURRENT_BINARY_DIR}/interrupt_int INT 130)
add_test(NAME harness.interrupt_term COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_run.sh $<TARGET_FILE:clusterlab>
                                             ${CMAKE_CURRENT_BINARY_DIR}/interrupt_term TERM 143)
# --export-clusters inside --out: the .clu files land with the folder.
add_test(NAME harness.export_inside_out COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_inside_out.sh
                                                 $<TARGET_FILE:clusterlab> ${CMAKE_CURRENT_BINARY_DIR}/export_inside)
# An image that cannot fit in memory is refused from the estimate, at once.
add_test(NAME harness.memory_estimate COMMAND clusterlab run --width 16384 --height 16384 --ao-samples 1024
                                              --out ${CMAKE_CURRENT_BINARY_DIR}/run_memory)
set_tests_properties(harness.memory_estimate PROPERTIES PASS_REGULAR_EXPRESSION "the run needs about [0-9.]+ GB .*--ignore-memory-estimate runs it anyway" TIMEOUT 20)
# clusterlab sweep: shards through GNU parallel merged equal the unsharded sweep, merge refuses bad
# shard sets; a killed or interrupted sweep resumed equals an uninterrupted one; a bad grid point is
# refused before any work.
if(CLUSTERLAB_IMAGES)  # writes images
  add_test(NAME sweep.shards_parallel_merge COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_shards.sh
                                                    $<TARGET_FILE:clusterlab> ${CMAKE_CURRENT_BINARY_DIR}/sweep_shards)
endif()
add_test(NAME sweep.clusters_files COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_clusters.sh $<TARGET_FILE:clusterlab>
         ${CMAKE_CURRENT_BINARY_DIR}/sweep_clusters)
add_test(NAME sweep.kill_and_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_resume.sh $<TARGET_FILE:clusterlab>
                                            ${CMAKE_CURRENT_BINARY_DIR}/sweep_resume)
# A full disk (a small tmpfs; needs root and mount, else skipped): run, sweep and tune exit 1, leaving nothing complete.
if(CLUSTERLAB_IMAGES)  # writes images
  add_test(NAME harness.disk_full COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_full.sh $<TARGET_FILE:clusterlab>
                                          ${CMAKE_CURRENT_BINARY_DIR}/disk_full)
  set_tests_properties(harness.disk_full PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
# cmake --install into a temporary prefix: the installed command's --version and run.json name HEAD; the
# build-time identity header follows new commits and edits.
add_test(NAME harness.install_identity COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_identity.sh ${CMAKE_BINARY_DIR}
                                               ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_identity)
# The Slurm job script's shard numbering from any array range, run without Slurm.
add_test(NAME sweep.slurm_array_numbering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array.sh ${PROJECT_SOURCE_DIR}
                                                  ${CMAKE_CURRENT_BINARY_DIR}/slurm_array)
# One writer per sweep folder: a second sweep on a running sweep's folder is refused at once.
add_test(NAME sweep.one_writer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_lock.sh $<TARGET_FILE:clusterlab>
                                      ${CMAKE_CURRENT_BINARY_DIR}/sweep_lock)
add_test(NAME sweep.bad_grid_point COMMAND clusterlab sweep --min-size 64 --max-size 32,128
                                           --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad)
set_tests_properties(sweep.bad_grid_point PROPERTIES WILL_FAIL TRUE)
add_test(NAME sweep.bad_grid_point_reason COMMAND clusterlab sweep --min-size 64 --max-size 32,128
                                                  --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad)
set_tests_properties(sweep.bad_grid_point_reason PROPERTIES PASS_REGULAR_EXPRESSION
                     "grid point 0 \\(terrain clusterlib .*\\): --min-size must not exceed --max-size" TIMEOUT 20)

# Every built-in scene and every shared scene present, small (in the sanitizer
# build: the command under ASan+UBSan, scripts/build.sh sanitize).
if(CLUSTERLAB_IMAGES)  # writes images
  add_test(NAME harness.every_scene_small COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/every_scene_small.sh
                                                  $<TARGET_FILE:clusterlab> ${CMAKE_CURRENT_BINARY_DIR}/every_scene
                                                  ${PROJECT_SOURCE_DIR}/../shared/scenes)
  set_tests_properties(harness.every_scene_small PROPERTIES TIMEOUT 1200)
endif()
# The catalogue of bad inputs (hostile_inputs.sh): each is refused with
# its exit code and one line, none ends by a signal.
add_test(NAME harness.hostile_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs.sh
                                             $<TARGET_FILE:clusterlab> ${CMAKE_CURRENT_BINARY_DIR}/hostile)
set_tests_properties(harness.hostile_inputs PROPERTIES TIMEOUT 900)
# Scale: the harness on a 4-million-triangle built-in scene, kept quick (tiny
# image, one AO ray, one method); release only (ASan makes it minutes).
if(NOT CLUSTERLAB_SANITIZE AND NOT CLUSTERLAB_TSAN)
  add_test(NAME harness.scale_4m
           COMMAND clusterlab run --scene terrain --triangles 4000000 --method clusterlib --width 16 --height 12
                   --ao-samples 1 --views 1 --no-images --out ${CMAKE_CURRENT_BINARY_DIR}/scale_4m)
  # Alone: it holds about 2 GB and its time doubles beside another heavy test.
  set_tests_properties(harness.scale_4m PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()
# The sweep pictures (scripts/plot_sweep.py) on synthetic points whose best point is known; skipped without matplotlib.
add_test(NAME plots.sweep_pictures COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_sweep.py
                                           ${PROJECT_SOURCE_DIR}/scripts/plot_sweep.py ${CMAKE_CURRENT_BINARY_DIR}/plots
                                           $<TARGET_FILE:clusterlab>)
set_tests_properties(plots.sweep_pictures PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# scripts/plot_sweep.py on hostile folders (damaged, binary, FIFOs, /dev/zero, huge grids): one line and exit 2, no traceback.
add_test(NAME plots.hostile_points COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_sweep_hostile.py
                                          ${PROJECT_SOURCE_DIR}/scripts/plot_sweep.py
                                          ${CMAKE_CURRENT_BINARY_DIR}/plots_hostile)
set_tests_properties(plots.hostile_points PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# clusterlab tune end to end on a small built-in scene: its folder, points and (with matplotlib) pictures.
add_test(NAME harness.tune_small COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tune_small.sh $<TARGET_FILE:clusterlab>
                                         ${CMAKE_CURRENT_BINARY_DIR}/tune_small)
# The floor plan of harness/src (CONTRIBUTING.md, "Harness layout"): the tree
# follows it, and each rule broken on purpose in a scratch copy is caught.
add_test(NAME floorplan.include_rules COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check-includes.py --self-test)
# The one map (doc/layout.md) names every folder and source file; a scratch copy with an unlisted one fails.
add_test(NAME floorplan.layout_map COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check-layout.py --self-test)

# doc/clu-format.md's Python writer, run as the page gives it: its chunks of 64 measure as index's at
# --max-size 64 do, cluster for cluster.
add_test(NAME harness.clu_python_writer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/clu_python_writer.sh $<TARGET_FILE:clusterlab>
                                                 ${PROJECT_SOURCE_DIR}/doc/clu-format.md ${CMAKE_CURRENT_BINARY_DIR})

# The build without OpenImageIO (scripts/build.sh noimages): a run that asks for images is refused
# with the reason before any work, nothing written; with --no-images it runs; --version says so; the
# command links no OpenImageIO.
if(NOT CLUSTERLAB_IMAGES)
  add_test(NAME harness.images_not_built COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/images_not_built.sh
                                   $<TARGET_FILE:clusterlab> ${CMAKE_CURRENT_BINARY_DIR})
endif()
