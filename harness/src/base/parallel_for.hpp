// tbb::parallel_for for the harness, with the happens-before edges that
// ThreadSanitizer cannot see inside Debian's uninstrumented TBB
// (common/tsan_sync.hpp): what the caller wrote before the loop happens before
// every body, and every body happens before the code after the loop.
#pragma once

#include "tsan_sync.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace clusterlab {

// Calls body(i) for i in [0, count), in parallel.
template <class Index, class Body> void parallelFor(Index count, const Body& body)
{
  char join = 0;  // only its address matters
  tbb::parallel_for(Index(0), count, tsan::HandedOff([&](Index i) { body(i); }, &join));
  tsan::acquire(&join);
}

// Runs work() in an arena of `threads` threads. execute() may hand work to
// another thread when the caller cannot join the arena, so it gets the same
// edges.
template <class Work> void runInArena(int threads, const Work& work)
{
  char            leave = 0;  // only its address matters
  tbb::task_arena arena(threads);
  arena.execute(tsan::HandedOff([&] { work(); }, &leave));
  tsan::acquire(&leave);
}

}  // namespace clusterlab
