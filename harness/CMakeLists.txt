# The clusterlab command and the modules it is made of.
#
# Link units are folders: each folder of src/ is one static library,
# clusterlab_FOLDER, made of every .cpp in it, which links the libraries of
# exactly the folders its row of the floor plan lets it include
# (CONTRIBUTING.md, "Harness layout"). scripts/check-includes.py reads the
# clusterlab_folder() calls below and checks them against that table, so an
# include the checker allows always links.
#
#   core (no Embree, no OpenImageIO; built whenever this folder is added: for
#   the benchmarks, clusterlib's scene tests, the fuzzers, the Python module)
#     base <- scene <- cluster <- records        base <- compare
#   harness (with CLUSTERLAB_BUILD_HARNESS)
#     cluster <- trace <- measure <- report <- run, sweep (+ records), tune
#     cli/: the command, main() and the command line
find_package(TBB REQUIRED)
find_package(nlohmann_json REQUIRED)
find_library(MESHOPTIMIZER_LIBRARY meshoptimizer REQUIRED)

# clusterlab_folder(NAME [CORE] USES folder... [LINKS target...] [EXCLUDE file...])
# The library clusterlab_NAME of src/NAME/*.cpp (but the EXCLUDEd files),
# linking clusterlab_USES and the third-party LINKS.
function(clusterlab_folder name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "CORE" "" "USES;LINKS;EXCLUDE")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  foreach(excluded IN LISTS arg_EXCLUDE)
    list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/${excluded})
  endforeach()
  list(TRANSFORM arg_USES PREPEND clusterlab_)
  add_library(clusterlab_${name} STATIC ${sources})
  target_include_directories(clusterlab_${name} PUBLIC src)
  target_link_libraries(clusterlab_${name} PUBLIC ${arg_USES} ${arg_LINKS})
  target_compile_features(clusterlab_${name} PUBLIC cxx_std_20)
  # Position-independent, as clusterlib is: the Python module links the core
  # into a shared object.
  set_target_properties(clusterlab_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  clusterlab_set_warnings(clusterlab_${name})
endfunction()

# base/: OS plumbing, JSON text, statistics, the metric catalogue.
clusterlab_folder(base CORE USES LINKS nlohmann_json::nlohmann_json TBB::tbb)
target_include_directories(clusterlab_base PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_compile_definitions(clusterlab_base PUBLIC CLUSTERLAB_IMAGES=$<BOOL:${CLUSTERLAB_IMAGES}>)
# scene/: built-in scenes, glTF files, the shared scenes.
clusterlab_folder(scene CORE USES base LINKS clusterlib nlohmann_json::nlohmann_json)
target_compile_definitions(clusterlab_scene PRIVATE CLUSTERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# tinygltf's header is not clean under our warnings; only its one file is relaxed.
set_source_files_properties(src/scene/gltf_loader.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-pedantic;-Wno-unused-parameter")
# cluster/: clusterings, clusterlib and the baseline methods, their statistics.
clusterlab_folder(cluster CORE USES base scene LINKS ${MESHOPTIMIZER_LIBRARY})
# records/: the result files read back (points.jsonl, sweep.json, grids, keys).
clusterlab_folder(records CORE USES base scene cluster LINKS nlohmann_json::nlohmann_json)
# compare/: result sets read back and judged.
clusterlab_folder(compare CORE USES base LINKS nlohmann_json::nlohmann_json)

# The fuzz targets of the readers: the glTF loader, the .clu reader, the
# sweep files (points.jsonl, sweep.json: resume and merge) and compare's
# input, no Embree (scripts/fuzz.sh runs them; the seeds are in fuzz/corpus/).
if(CLUSTERLAB_LIBFUZZER)
  add_library(clusterlab_fuzz_support STATIC fuzz/fuzz_files.cpp fuzz/scene_guarantees.cpp)
  target_link_libraries(clusterlab_fuzz_support PUBLIC clusterlab_cluster)
  clusterlab_set_warnings(clusterlab_fuzz_support)
  foreach(reader gltf_glb gltf_text clu points compare_input)
    add_executable(${reader}_fuzz fuzz/fuzz_${reader}.cpp)
    target_link_libraries(${reader}_fuzz PRIVATE clusterlab_fuzz_support clusterlab_records clusterlab_compare)
    target_link_options(${reader}_fuzz PRIVATE -fsanitize=fuzzer)
    clusterlab_set_warnings(${reader}_fuzz)
  endforeach()
  # Writes the seed corpus of every fuzz target (fuzz/corpus/, committed).
  add_executable(make_fuzz_seeds fuzz/make_fuzz_seeds.cpp)
  target_link_libraries(make_fuzz_seeds PRIVATE clusterlab_records clusterlab_compare nlohmann_json::nlohmann_json)
  clusterlab_set_warnings(make_fuzz_seeds)
endif()

if(NOT CLUSTERLAB_BUILD_HARNESS)
  return()
endif()

find_package(embree 3 REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(CLI11 REQUIRED)
# Debian 12's OpenImageIO CMake config is broken (missing OpenCV headers):
# pkg-config finds it instead. Without it (CLUSTERLAB_IMAGES=OFF) the
# image functions throw and the command refuses to run without --no-images.
if(CLUSTERLAB_IMAGES)
  pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
  set(CLUSTERLAB_IMAGES_LEFT_OUT images_unavailable.cpp)
  set(CLUSTERLAB_IMAGE_LIBRARIES PkgConfig::OIIO)
else()
  set(CLUSTERLAB_IMAGES_LEFT_OUT images.cpp)
  set(CLUSTERLAB_IMAGE_LIBRARIES)
endif()

# The commit and whether the tree was dirty, taken at every build into a
# generated header (cmake/BuildIdentity.cmake), which changes only when
# HEAD or the tree's state does: `clusterlab --version` and run.json say
# what was built, not what was configured.
set(CLUSTERLAB_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(clusterlab_build_identity
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CLUSTERLAB_GENERATED_DIR}/build_identity.hpp
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/BuildIdentity.cmake
  BYPRODUCTS ${CLUSTERLAB_GENERATED_DIR}/build_identity.hpp
  COMMENT "" VERBATIM)

# trace/: Embree and the rays (the environment records the build's identity).
clusterlab_folder(trace USES base scene cluster LINKS embree TBB::tbb)
target_include_directories(clusterlab_trace PRIVATE ${CLUSTERLAB_GENERATED_DIR})
add_dependencies(clusterlab_trace clusterlab_build_identity)
# measure/: the stages of a run.
clusterlab_folder(measure USES base scene cluster trace)
# report/: what a run writes and reads back; OpenImageIO in images.cpp alone.
clusterlab_folder(report USES base scene cluster trace measure LINKS ${CLUSTERLAB_IMAGE_LIBRARIES}
                  EXCLUDE ${CLUSTERLAB_IMAGES_LEFT_OUT})
# plot_sweep.py is found in the source tree when no copy sits next to the executable.
set_source_files_properties(src/report/plots.cpp PROPERTIES COMPILE_DEFINITIONS CLUSTERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# OpenImageIO's headers are not clean under -Wconversion.
set_source_files_properties(src/report/images.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-sign-conversion")
# run/, sweep/, tune/: the commands' work, without the command line.
clusterlab_folder(run USES base scene cluster trace measure report)
clusterlab_folder(sweep USES base scene cluster trace measure report records)
clusterlab_folder(tune USES base scene cluster trace measure report)

# Everything of the command but main(), so tests and benchmarks link the
# same code: a name for the set, holding no sources of its own.
add_library(clusterlab_harness INTERFACE)
target_link_libraries(clusterlab_harness INTERFACE clusterlab_run clusterlab_sweep clusterlab_tune clusterlab_compare)

# cli/: the command line, the only layer that includes CLI11 and prints.
file(GLOB CLUSTERLAB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(clusterlab ${CLUSTERLAB_CLI_SOURCES})
target_link_libraries(clusterlab PRIVATE clusterlab_harness CLI11::CLI11)
target_include_directories(clusterlab PRIVATE ${CLUSTERLAB_GENERATED_DIR})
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
