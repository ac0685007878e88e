// RAII for Embree handles and the translation of Embree errors into sightline::Error.
#pragma once

#include <embree3/rtcore.h>

#include <mutex>
#include <string>

namespace sightline::raycast {

// Collects errors reported through Embree's callback (which must not throw across C frames);
// check() throws the first one as Error("embree", ...).
class EmbreeErrors {
 public:
  static void callback(void* self, RTCError code, const char* message);
  void check(const char* during);

 private:
  std::mutex mutex_;
  std::string first_;
};

struct DeviceHandle {
  RTCDevice device = nullptr;
  ~DeviceHandle() {
    if (device) rtcReleaseDevice(device);
  }
};

struct SceneHandle {
  RTCScene scene = nullptr;
  ~SceneHandle() {
    if (scene) rtcReleaseScene(scene);
  }
};

// A new device with the error callback installed. Throws Error when Embree cannot start.
void create_device(DeviceHandle& handle, EmbreeErrors& errors);

}  // namespace sightline::raycast
