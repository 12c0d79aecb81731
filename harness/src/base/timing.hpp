// Wall-clock seconds for the harness's and the benchmarks' timed sections.
#pragma once

#include <chrono>

namespace clusterlab {

inline double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace clusterlab
