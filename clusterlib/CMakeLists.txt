# clusterlib: the nvcluster-compatible clustering library.
find_package(TBB REQUIRED)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CLUSTERLIB_SOURCES
  src/api.cpp
  src/bisection.cpp
  src/presort.cpp
  src/split_sweep.cpp
  src/sweep_plan.cpp
  src/connectivity.cpp
  src/connection_costs.cpp
  src/cost_model.cpp
  src/stable_partition.cpp
)
if(NVCLUSTER_BUILDER_SHARED)
  add_library(clusterlib SHARED ${CLUSTERLIB_SOURCES})
  target_compile_definitions(clusterlib PUBLIC NVCLUSTER_BUILDER_SHARED)
  set_target_properties(clusterlib PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
else()
  add_library(clusterlib STATIC ${CLUSTERLIB_SOURCES})
endif()
add_library(clusterlib::clusterlib ALIAS clusterlib)
# Drop-in name for projects written against nv_cluster_builder.
add_library(nv_cluster_builder ALIAS clusterlib)

target_compile_features(clusterlib PUBLIC cxx_std_20)
set_target_properties(clusterlib PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON
                                            EXPORT_NAME clusterlib)
target_include_directories(clusterlib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# common/: headers the library and the harness share privately (tsan_sync.hpp).
target_include_directories(clusterlib PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_compile_definitions(clusterlib PRIVATE NVCLUSTER_BUILDER_COMPILING)
# The invariant checks of src/debug_assert.hpp: on in the sanitizer build even
# though it defines NDEBUG (RelWithDebInfo), off in release.
if(CLUSTERLAB_SANITIZE)
  target_compile_definitions(clusterlib PRIVATE NVCLUSTER_ENABLE_ASSERTS)
endif()
# Costs must round the same in every build of the sweep: no contraction into FMA.
target_compile_options(clusterlib PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
# Hot loops at fixed alignments: with GCC's defaults (functions at 16 bytes,
# loops at 16 when 10 bytes of padding or fewer do it) a change to one file
# moved the other files' loops and slowed untouched code by 5% on the AMD EPYC
# we measure on (bench_clustering, identical callgrind counts).
target_compile_options(clusterlib PRIVATE $<$<CXX_COMPILER_ID:GNU>:-falign-functions=64 -falign-loops=32>)
target_link_libraries(clusterlib PRIVATE TBB::tbb)
clusterlab_set_warnings(clusterlib)

# Installation and the package config: find_package(clusterlib CONFIG).
install(TARGETS clusterlib EXPORT clusterlibTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/nvcluster DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT clusterlibTargets NAMESPACE clusterlib:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/clusterlib)
configure_package_config_file(cmake/clusterlibConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/clusterlibConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/clusterlib)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/clusterlibConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/clusterlibConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/clusterlibConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/clusterlib)

if(CLUSTERLAB_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# The libFuzzer target of the C API (CLUSTERLAB_LIBFUZZER, in the root CMakeLists.txt).
if(CLUSTERLAB_LIBFUZZER)
  add_executable(clusterlib_fuzz fuzz/libfuzzer_main.cpp fuzz/fuzz_api.cpp)
  target_compile_options(clusterlib_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(clusterlib_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(clusterlib_fuzz PRIVATE clusterlib)
endif()
