#include "base/machine_load.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

namespace clusterlab {
namespace {

std::string fileText(const char* path)
{
  std::ifstream     file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace

MachineLoad parseLoad(const std::string& loadavg, const std::string& pressure)
{
  MachineLoad load;
  double      one = 0.0;
  if(std::sscanf(loadavg.c_str(), "%lf", &one) == 1 && one >= 0.0)
    load.loadAverage1 = one;
  // "some avg10=1.23 avg60=... total=..." on the first line
  double     avg10 = 0.0;
  const auto at    = pressure.find("some avg10=");
  if(at != std::string::npos && std::sscanf(pressure.c_str() + at, "some avg10=%lf", &avg10) == 1 && avg10 >= 0.0)
    load.cpuPressure10 = avg10;
  return load;
}

MachineLoad currentLoad()
{
  return parseLoad(fileText("/proc/loadavg"), fileText("/proc/pressure/cpu"));
}

CpuTimes parseCpuTimes(const std::string& stat)
{
  // "cpu  user nice system idle iowait irq softirq steal guest guest_nice"
  unsigned long long f[8] = {};
  CpuTimes           t;
  if(std::sscanf(stat.c_str(), "cpu %llu %llu %llu %llu %llu %llu %llu %llu", &f[0], &f[1], &f[2], &f[3], &f[4], &f[5],
                 &f[6], &f[7]) != 8)
    return t;
  for(unsigned long long v : f)
    t.total += v;
  t.busy = t.total - f[3] - f[4];
  return t;
}

double busyCpusBetween(const CpuTimes& before, const CpuTimes& after, int cores)
{
  if(before.total == 0 || after.total <= before.total || after.busy < before.busy || cores <= 0)
    return -1.0;
  return double(cores) * double(after.busy - before.busy) / double(after.total - before.total);
}

MachineLoad loadBeforeRun()
{
  const CpuTimes before = parseCpuTimes(fileText("/proc/stat"));
  std::this_thread::sleep_for(std::chrono::milliseconds(kIdleWindowMs));
  MachineLoad load = currentLoad();
  load.otherBusyCpus =
      busyCpusBetween(before, parseCpuTimes(fileText("/proc/stat")), int(std::thread::hardware_concurrency()));
  return load;
}

std::optional<std::string> busyMachineWarning(const MachineLoad& before, int threads, int cores)
{
  const bool   measured = before.otherBusyCpus >= 0.0;
  const double others   = measured ? before.otherBusyCpus : before.loadAverage1;
  if(others < 0.0 || cores <= 0 || others + double(threads) <= double(cores) + 0.5)
    return std::nullopt;
  char text[320];
  if(measured)
    std::snprintf(text, sizeof(text),
                  "the machine is busy: other processes kept %.2f CPU(s) busy in the %.1f s before the run, which "
                  "asks for %d of %d CPU(s); its times will be slower and noisier (see their spread in the results)",
                  others, kIdleWindowMs / 1000.0, threads, cores);
  else
    std::snprintf(text, sizeof(text),
                  "the machine is busy: load average %.2f before the run, which asks for %d of %d CPU(s); its times "
                  "will be slower and noisier (see their spread in the results)",
                  others, threads, cores);
  return std::string(text);
}

std::optional<std::string> busyMachineWarning(const MachineLoad& before, int threads)
{
  return busyMachineWarning(before, threads, int(std::thread::hardware_concurrency()));
}

}  // namespace clusterlab
