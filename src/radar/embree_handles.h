#pragma once
// RAII for Embree's C handles, a device and scenes released when they go (docs/contributing.md).
#include <embree3/rtcore.h>

#include <memory>
#include <stdexcept>
#include <type_traits>

namespace vw::radar {

struct DeviceReleaser {
  void operator()(RTCDevice d) const { rtcReleaseDevice(d); }
};
struct SceneReleaser {
  void operator()(RTCScene s) const { rtcReleaseScene(s); }
};
using DeviceHandle = std::unique_ptr<std::remove_pointer_t<RTCDevice>, DeviceReleaser>;
using SceneHandle = std::unique_ptr<std::remove_pointer_t<RTCScene>, SceneReleaser>;

// One device for the process: Embree's thread pool and allocator are shared by all radars.
inline RTCDevice shared_device() {
  static DeviceHandle device = [] {
    RTCDevice d = rtcNewDevice("threads=1");
    if (d == nullptr) throw std::runtime_error("Embree: rtcNewDevice failed");
    return DeviceHandle(d);
  }();
  return device.get();
}

}  // namespace vw::radar
