// How busy the machine is, read from the kernel: recorded at the start and
// end of every timed stage so that a reader of the results can tell a
// measurement made on a quiet machine from one made beside another job.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace clusterlab {

// Negative where the system does not say (no /proc/loadavg, no pressure
// stall information before Linux 4.20 or with it disabled).
struct MachineLoad
{
  double loadAverage1  = -1.0;  // runnable tasks, 1-minute average (/proc/loadavg)
  double cpuPressure10 = -1.0;  // % of the last 10 s some task waited for a CPU (/proc/pressure/cpu)
  // CPUs' worth of work other processes did in a short window while this
  // one slept (/proc/stat); measured before a run only (loadBeforeRun).
  double otherBusyCpus = -1.0;
};

MachineLoad currentLoad();

// currentLoad() and otherBusyCpus over kIdleWindowMs, which this process
// sleeps through. The 1-minute load average alone still counts, for a
// minute, a job that has just ended: back-to-back runs of a script warned
// of a busy machine when nothing else ran.
inline constexpr int kIdleWindowMs = 200;
MachineLoad          loadBeforeRun();

// Parses the files' text; exposed for the tests.
MachineLoad parseLoad(const std::string& loadavg, const std::string& pressure);

// The first line of /proc/stat: every CPU's time in ticks, all of it and
// the busy part (not idle, not waiting for I/O). Zero when unreadable.
struct CpuTimes
{
  uint64_t total = 0, busy = 0;
};
CpuTimes parseCpuTimes(const std::string& stat);
// The CPUs' worth of busy time between two readings on `cores` CPUs; -1
// when no time passed or a reading is missing.
double busyCpusBetween(const CpuTimes& before, const CpuTimes& after, int cores);

// A warning when other work already occupies CPUs the run wants: the other
// processes' busy CPUs before the run (else, where that was not measured,
// the 1-minute load average) plus its threads exceed the cores by more than
// half a core. None when the load is unknown.
std::optional<std::string> busyMachineWarning(const MachineLoad& before, int threads, int cores);
// The same for this machine's cores.
std::optional<std::string> busyMachineWarning(const MachineLoad& before, int threads);

}  // namespace clusterlab
