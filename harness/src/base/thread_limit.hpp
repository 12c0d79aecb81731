// The one thread limit of a run: clustering, Embree's builds and tracing all
// run on TBB, so one tbb::global_control bounds them all.
#pragma once

#include <memory>

namespace clusterlab {

// Limits every parallel step to `threads` while it lives; 0: no limit.
// runClusterlab, a sweep and a tune each hold one; a caller of the stages
// holds its own.
class ThreadLimit
{
public:
  explicit ThreadLimit(int threads);

private:
  std::shared_ptr<void> m_control;
};

// The threads parallel steps may use now: the hardware's, under a
// ThreadLimit's limit.
int usedThreads();

}  // namespace clusterlab
