// NVCLUSTER_ASSERT(condition): checks an invariant of the algorithm where the
// checks are on, and compiles to nothing (the condition is not evaluated)
// where they are off. On in the sanitizer build (CLUSTERLAB_SANITIZE defines
// NVCLUSTER_ENABLE_ASSERTS; it is RelWithDebInfo, so NDEBUG is set there) and
// in any build without NDEBUG; off in release, where the hot loops stay as they
// are. A failed check prints the condition and aborts, which fails the test.
#pragma once

#include <cstdio>
#include <cstdlib>

namespace nvcluster {

[[noreturn]] inline void assertFailed(const char* condition, const char* file, int line)
{
  std::fprintf(stderr, "%s:%d: clusterlib invariant failed: %s\n", file, line, condition);
  std::abort();
}

}  // namespace nvcluster

#if defined(NVCLUSTER_ENABLE_ASSERTS) || !defined(NDEBUG)
#define NVCLUSTER_ASSERT(condition) ((condition) ? void(0) : ::nvcluster::assertFailed(#condition, __FILE__, __LINE__))
#else
// sizeof keeps the names in the condition used without evaluating them.
#define NVCLUSTER_ASSERT(condition) ((void)sizeof(!(condition)))
#endif
