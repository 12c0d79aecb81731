// Threads for clusterlib: the only file in clusterlib/src that includes TBB.
//
// Every helper takes `parallel`: false runs the work on the calling thread, in
// order. Callers combine per-chunk results in chunk order, so the output never
// depends on the thread count or on scheduling. The tsan:: calls tell
// ThreadSanitizer about TBB's hand-offs (common/tsan_sync.hpp); they are empty
// in other builds.
#pragma once

#include "tsan_sync.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <cstddef>
#include <utility>

namespace nvcluster {

// Calls body(chunkIndex) for chunkIndex in [0, chunkCount).
template <class Body> void forEachChunk(bool parallel, size_t chunkCount, const Body& body)
{
  if(!parallel || chunkCount <= 1)
  {
    for(size_t c = 0; c < chunkCount; ++c)
      body(c);
    return;
  }
  char join = 0;  // only its address matters
  tbb::parallel_for(tbb::blocked_range<size_t>(0, chunkCount, 1),
                    clusterlab::tsan::HandedOff(
                        [&](const tbb::blocked_range<size_t>& r) {
                          for(size_t c = r.begin(); c != r.end(); ++c)
                            body(c);
                        },
                        &join),
                    tbb::simple_partitioner());
  clusterlab::tsan::acquire(&join);
}

// One chunk of [0, count) in forEachRange(): [begin, end), the index-th.
struct ChunkRange
{
  size_t index;
  size_t begin;
  size_t end;
};

inline size_t chunkCountOf(size_t count, size_t chunkSize)
{
  return (count + chunkSize - 1) / chunkSize;
}

// Cuts [0, count) into chunks of chunkSize (the last one shorter) and calls
// body(ChunkRange) for each, chunkCountOf(count, chunkSize) calls in all.
template <class Body> void forEachRange(bool parallel, size_t count, size_t chunkSize, const Body& body)
{
  forEachChunk(parallel, chunkCountOf(count, chunkSize), [&](size_t c) {
    const size_t begin = c * chunkSize;
    body(ChunkRange{c, begin, std::min(count, begin + chunkSize)});
  });
}

// One T per thread that asks for it, made on first use by that thread.
// local() must not be held across a task boundary; forEach() visits every T
// made, and is only called once the parallel work is over.
template <class T> class ThreadLocal
{
public:
  T& local() { return m_values.local(); }

  template <class F> void forEach(F&& f)
  {
    for(T& value : m_values)
      f(value);
  }

private:
  tbb::enumerable_thread_specific<T> m_values;
};

// Runs tasks spawned with run() on worker threads, or at once on the calling
// thread when not parallel. wait() returns when all have finished.
class TaskGroup
{
public:
  explicit TaskGroup(bool parallel) : m_parallel(parallel) {}
  TaskGroup(const TaskGroup&)            = delete;
  TaskGroup& operator=(const TaskGroup&) = delete;
  ~TaskGroup() { wait(); }

  template <class F> void run(F&& f)
  {
    if(!m_parallel)
    {
      f();
      return;
    }
    m_group.run(clusterlab::tsan::HandedOff(std::forward<F>(f), &m_join));
  }
  void wait()
  {
    if(m_parallel)
    {
      m_group.wait();
      clusterlab::tsan::acquire(&m_join);
    }
  }

private:
  bool            m_parallel;
  char            m_join = 0;  // only its address matters (tsan_sync.hpp)
  tbb::task_group m_group;
};

}  // namespace nvcluster
