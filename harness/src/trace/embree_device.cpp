#include "trace/embree_device.hpp"

#include <embree3/rtcore.h>

#include <stdexcept>

namespace clusterlab {
namespace {

// The first error of a step is kept; takeError hands it over.
void recordError(void* user, RTCError code, const char* message)
{
  auto* monitor = static_cast<EmbreeDevice::Monitor*>(user);
  if(monitor->error.empty())
    monitor->error =
        "Embree error " + std::to_string(int(code)) + (message ? std::string(": ") + message : std::string());
}

// Embree's memory monitor: every allocation and release, from any thread.
bool countBytes(void* user, ssize_t bytes, bool)
{
  static_cast<EmbreeDevice::Monitor*>(user)->bytes.fetch_add(int64_t(bytes), std::memory_order_relaxed);
  return true;
}

}  // namespace

EmbreeDevice::EmbreeDevice(int threads, const std::string& extra)
{
  std::string config = threads > 0 ? "threads=" + std::to_string(threads) : std::string();
  if(!extra.empty())
    config += (config.empty() ? "" : ",") + extra;
  m_device = rtcNewDevice(config.c_str());
  if(m_device == nullptr)
    throw std::runtime_error("Embree could not create a device (error " +
                             std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceErrorFunction(m_device, &recordError, &m_monitor);
  rtcSetDeviceMemoryMonitorFunction(m_device, &countBytes, &m_monitor);
}

EmbreeDevice::~EmbreeDevice()
{
  rtcReleaseDevice(m_device);
}

std::string EmbreeDevice::takeError()
{
  std::string error;
  std::swap(error, m_monitor.error);
  return error;
}

std::string embreeVersion()
{
  return RTC_VERSION_STRING;
}

}  // namespace clusterlab
