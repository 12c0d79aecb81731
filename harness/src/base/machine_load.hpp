// How busy the machine is, read from the kernel: recorded at the start and
// end of every timed stage so that a reader of the results can tell a
// measurement made on a quiet machine from one made beside another job.
#pragma once

#include <optional>
#include <string>

namespace clusterlab {

// Negative where the system does not say (no /proc/loadavg, no pressure
// stall information before Linux 4.20 or with it disabled).
struct MachineLoad
{
  double loadAverage1  = -1.0;  // runnable tasks, 1-minute average (/proc/loadavg)
  double cpuPressure10 = -1.0;  // % of the last 10 s some task waited for a CPU (/proc/pressure/cpu)
};

MachineLoad currentLoad();

// Parses the two files' text; exposed for the tests.
MachineLoad parseLoad(const std::string& loadavg, const std::string& pressure);

// A warning when other work already occupies CPUs the run wants: the
// 1-minute load average before the run starts plus its threads exceed the
// cores by more than half a core. None when the load is unknown.
std::optional<std::string> busyMachineWarning(const MachineLoad& before, int threads, int cores);
// The same for the load now and this machine's cores.
std::optional<std::string> busyMachineWarning(const MachineLoad& before, int threads);

}  // namespace clusterlab
