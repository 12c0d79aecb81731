#include "base/machine_load.hpp"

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

std::optional<std::string> busyMachineWarning(const MachineLoad& before, int threads, int cores)
{
  if(before.loadAverage1 < 0.0 || cores <= 0 || before.loadAverage1 + double(threads) <= double(cores) + 0.5)
    return std::nullopt;
  char text[256];
  std::snprintf(text, sizeof(text),
                "the machine is busy: load average %.2f before the run, which asks for %d of %d CPU(s); its times "
                "will be slower and noisier (see their spread in the results)",
                before.loadAverage1, threads, cores);
  return std::string(text);
}

std::optional<std::string> busyMachineWarning(const MachineLoad& before, int threads)
{
  return busyMachineWarning(before, threads, int(std::thread::hardware_concurrency()));
}

}  // namespace clusterlab
