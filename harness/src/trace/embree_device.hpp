// The Embree device: its handle, its memory monitor and its errors; its
// version. Embree's own header stays out of
// this one, so code that only holds a device (a run, a sweep, a tune) does
// not see it: structures.hpp and ray_queries.hpp are the layer's Embree
// headers.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

struct RTCDeviceTy;  // Embree's device (rtcore_device.h: RTCDevice)

namespace clusterlab {

// `config` is appended to the device configuration after "threads=N" (for
// example "isa=avx2" or "verbose=1"; Embree's syntax, see rtcNewDevice).
class EmbreeDevice
{
public:
  explicit EmbreeDevice(int threads, const std::string& config = "");
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&)            = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDeviceTy* handle() const { return m_device; }
  int64_t      bytesInUse() const { return m_monitor.bytes.load(); }
  std::string  takeError();  // the last error Embree reported, or empty

  // What Embree's callbacks report (embree_device.cpp).
  struct Monitor
  {
    std::atomic<int64_t> bytes{0};
    std::string          error;
  };

private:
  RTCDeviceTy* m_device = nullptr;
  Monitor      m_monitor;
};

std::string embreeVersion();

}  // namespace clusterlab
