// `--pin CPUS`: keeps a run's threads on chosen CPUs, so that runs on a
// shared machine are compared on the same cores (and away from another
// job's). Linux only: elsewhere pinning is refused with a clear error.
//
// The calling thread's affinity is set before any worker starts: TBB's and
// Embree's threads, created later, inherit it, and TBB sizes its default
// arena from it.
#pragma once

#include <string>
#include <vector>

namespace clusterlab {

// "0,2-3" -> {0, 2, 3}: comma-separated CPU numbers and inclusive ranges,
// sorted, each once. Throws std::runtime_error naming what is wrong (empty,
// not a number, a range backwards, a CPU beyond kMaxPinCpu).
std::vector<int> parseCpuList(const std::string& text);

// "0,2,3" for {0, 2, 3}: as run.json and a printed command line show it.
std::string cpuListText(const std::vector<int>& cpus);

// The CPUs the calling thread may run on now (under a CpuPin: the pinned
// ones), as cpuListText; "" where the system does not say.
std::string allowedCpus();

constexpr int kMaxPinCpu = 1023;  // CPU_SETSIZE on glibc

// Pins the calling thread (and every thread it starts from now on) to
// `cpus` while it lives and restores its previous affinity afterwards; no
// pin for an empty list. Throws std::runtime_error when the system refuses
// (a CPU that is offline or outside this process's cgroup).
class CpuPin
{
public:
  explicit CpuPin(const std::vector<int>& cpus);
  ~CpuPin();
  CpuPin(const CpuPin&)            = delete;
  CpuPin& operator=(const CpuPin&) = delete;

private:
  std::vector<int> m_previous;  // empty: nothing to restore
};

}  // namespace clusterlab
