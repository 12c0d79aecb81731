#include "base/cpu_pin.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <stdexcept>
#include <system_error>

#if defined(__linux__)
#include <sched.h>
#endif

namespace clusterlab {
namespace {

int cpuNumber(const std::string& text, const std::string& whole)
{
  int        value     = -1;
  const auto end       = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if(text.empty() || ec != std::errc() || ptr != end || value < 0)
    throw std::runtime_error("--pin '" + whole + "': '" + text + "' is not a CPU number");
  if(value > kMaxPinCpu)
    throw std::runtime_error("--pin '" + whole + "': CPU " + text + " is beyond " + std::to_string(kMaxPinCpu));
  return value;
}

#if defined(__linux__)
std::vector<int> currentAffinity()
{
  cpu_set_t set;
  CPU_ZERO(&set);
  if(sched_getaffinity(0, sizeof(set), &set) != 0)
    return {};
  std::vector<int> cpus;
  for(int c = 0; c <= kMaxPinCpu; ++c)
    if(CPU_ISSET(c, &set))
      cpus.push_back(c);
  return cpus;
}

bool setAffinity(const std::vector<int>& cpus)
{
  cpu_set_t set;
  CPU_ZERO(&set);
  for(int c : cpus)
    CPU_SET(c, &set);
  return sched_setaffinity(0, sizeof(set), &set) == 0;
}
#endif

}  // namespace

std::vector<int> parseCpuList(const std::string& text)
{
  if(text.empty())
    throw std::runtime_error("--pin needs CPU numbers, e.g. 0,1 or 2-3");
  std::vector<int> cpus;
  size_t           start = 0;
  while(start <= text.size())
  {
    const size_t      comma = std::min(text.find(',', start), text.size());
    const std::string part  = text.substr(start, comma - start);
    const size_t      dash  = part.find('-');
    const int         first = cpuNumber(part.substr(0, dash), text);
    const int         last  = dash == std::string::npos ? first : cpuNumber(part.substr(dash + 1), text);
    if(last < first)
      throw std::runtime_error("--pin '" + text + "': the range " + part + " runs backwards");
    for(int c = first; c <= last; ++c)
      cpus.push_back(c);
    start = comma + 1;
  }
  std::sort(cpus.begin(), cpus.end());
  cpus.erase(std::unique(cpus.begin(), cpus.end()), cpus.end());
  return cpus;
}

std::string cpuListText(const std::vector<int>& cpus)
{
  std::string text;
  for(int c : cpus)
  {
    if(!text.empty())
      text += ',';
    text += std::to_string(c);
  }
  return text;
}

std::string allowedCpus()
{
#if defined(__linux__)
  return cpuListText(currentAffinity());
#else
  return "";
#endif
}

CpuPin::CpuPin(const std::vector<int>& cpus)
{
  if(cpus.empty())
    return;
#if defined(__linux__)
  std::vector<int> previous = currentAffinity();
  // The kernel takes a set with at least one usable CPU and drops the rest
  // in silence: a CPU this process may not use is refused here instead.
  std::vector<int> unusable;
  for(int c : cpus)
    if(!previous.empty() && !std::binary_search(previous.begin(), previous.end(), c))
      unusable.push_back(c);
  if(!unusable.empty())
    throw std::runtime_error("--pin " + cpuListText(cpus) + ": CPU(s) " + cpuListText(unusable) +
                             " are not ones this process may use (it may use CPUs " + cpuListText(previous) + ")");
  if(!setAffinity(cpus))
    throw std::runtime_error("--pin " + cpuListText(cpus) + ": the system refused (" +
                             std::system_category().message(errno) + "); this process may use CPUs " +
                             cpuListText(previous));
  m_previous = std::move(previous);
#else
  throw std::runtime_error("--pin is supported on Linux only");
#endif
}

CpuPin::~CpuPin()
{
#if defined(__linux__)
  if(!m_previous.empty())
    setAffinity(m_previous);
#endif
}

}  // namespace clusterlab
