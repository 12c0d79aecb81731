# CLUSTERLAB_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer for
# everything built here; UB reports abort, so tests fail on them.
if(CLUSTERLAB_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "CLUSTERLAB_SANITIZE needs GCC or Clang")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(_GLIBCXX_ASSERTIONS)
endif()

# CLUSTERLAB_TSAN: ThreadSanitizer for everything built here (not with
# CLUSTERLAB_SANITIZE: the two runtimes exclude each other). TBB, Embree and
# OpenImageIO come uninstrumented from Debian: scripts/tsan.supp says what
# that costs.
if(CLUSTERLAB_TSAN)
  if(CLUSTERLAB_SANITIZE)
    message(FATAL_ERROR "CLUSTERLAB_TSAN and CLUSTERLAB_SANITIZE exclude each other")
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "CLUSTERLAB_TSAN needs GCC or Clang")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=thread)
endif()

# CLUSTERLAB_LIBFUZZER: everything is built with libFuzzer's coverage
# instrumentation, so the fuzzers see inside the library and the loaders; the
# fuzz targets themselves link libFuzzer's main (-fsanitize=fuzzer).
if(CLUSTERLAB_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CLUSTERLAB_LIBFUZZER needs clang (scripts/build.sh fuzz uses clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
