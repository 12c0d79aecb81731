#include "base/thread_limit.hpp"

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>

namespace clusterlab {

ThreadLimit::ThreadLimit(int threads)
{
  if(threads > 0)
    m_control = std::make_shared<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(threads));
}

int usedThreads()
{
  const size_t limit = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return int(std::min<size_t>(limit, size_t(tbb::this_task_arena::max_concurrency())));
}

}  // namespace clusterlab
