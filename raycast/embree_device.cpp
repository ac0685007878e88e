#include "raycast/embree_device_p.hpp"

#include <fmt/format.h>

#include <sightline/error.hpp>

namespace sightline::raycast {
namespace {

const char* error_name(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "unrecognised error";
}

}  // namespace

void EmbreeErrors::callback(void* self, RTCError code, const char* message) {
  auto* errors = static_cast<EmbreeErrors*>(self);
  std::lock_guard lock(errors->mutex_);
  if (errors->first_.empty()) errors->first_ = fmt::format("{}: {}", error_name(code), message ? message : "");
}

void EmbreeErrors::check(const char* during) {
  std::lock_guard lock(mutex_);
  if (first_.empty()) return;
  const std::string message = fmt::format("{} failed: {}", during, first_);
  first_.clear();
  throw Error("embree", message);
}

void create_device(DeviceHandle& handle, EmbreeErrors& errors) {
  handle.device = rtcNewDevice(nullptr);
  if (!handle.device)
    throw Error("embree", fmt::format("cannot create a device: {}", error_name(rtcGetDeviceError(nullptr))));
  rtcSetDeviceErrorFunction(handle.device, &EmbreeErrors::callback, &errors);
}

}  // namespace sightline::raycast
