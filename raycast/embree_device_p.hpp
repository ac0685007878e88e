// RAII for Embree handles, the translation of Embree errors into sightline::Error, and the one
// way a scene becomes an Embree scene (shared by the primary and the all-hits casters), with
// Embree's memory counted in the work's MemoryLedger while it builds.
#pragma once

#include <atomic>
#include <embree3/rtcore.h>
#include <glm/vec3.hpp>
#include <mutex>
#include <string>
#include <vector>

#include <sightline/scene.hpp>

#include "core/memory_budget.hpp"

namespace sightline::raycast {

// Collects errors reported through Embree's callback (which must not throw across C frames);
// check() throws the first one as Error(Internal, "embree", ...) (BudgetExceeded when Embree ran
// out of memory).
class EmbreeErrors {
 public:
  static void callback(void* self, RTCError code, const char* message);
  void check(const char* during);

 private:
  std::mutex mutex_;
  std::string first_;
  RTCError first_code_ = RTC_ERROR_NONE;
};

// Embree's allocations, counted in a ledger while one is attached (during builds). Embree asks
// before it allocates; a request past the budget is refused, which fails the build.
struct EmbreeMemory {
  std::atomic<MemoryLedger*> ledger{nullptr};
  std::atomic<bool> refused{false};
  static bool monitor(void* self, ssize_t bytes, bool post);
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

// A new device with the error callback and the memory monitor installed. Throws Error(Internal,
// "embree", ...) when Embree cannot start (BudgetExceeded when it is out of memory).
void create_device(DeviceHandle& handle, EmbreeErrors& errors, EmbreeMemory& memory);

struct BuildMonitor;  // raycast/ray_caster.hpp

// The scene as an Embree scene: one triangle geometry per mesh (geomID = mesh index), float
// vertices relative to local_origin, `filter` as every geometry's intersection filter when not
// null. first_id_of_geometry receives each geometry's first primitive id. With a ledger, the
// buffers are counted first and Embree's own allocations while it builds; throws
// Error(BudgetExceeded, "memory budget", ...) when they would pass the budget, and what
// EmbreeErrors::check throws for other Embree failures. With a monitor, Embree's progress is
// stored in it and its cancel flag stops the build (Cancelled("BVH build")).
void build_embree_scene(const Scene& scene, const glm::dvec3& local_origin, RTCBuildQuality quality, RTCSceneFlags flags,
                        RTCFilterFunctionN filter, DeviceHandle& device, EmbreeErrors& errors, EmbreeMemory& memory,
                        SceneHandle& out, std::vector<std::uint32_t>& first_id_of_geometry, MemoryLedger* ledger,
                        BuildMonitor* monitor = nullptr);

// Lane k of a ray packet (RTCRayHit4, 8 or 16): origin (already relative to the local origin) and
// direction rounded to float32, [t_near, t_far], ray id k, no hit yet.
template <class RayHitN>
void set_packet_lane(RayHitN& packet, int k, const glm::dvec3& origin, const glm::dvec3& direction, double t_near,
                     double t_far) {
  packet.ray.org_x[k] = static_cast<float>(origin.x);
  packet.ray.org_y[k] = static_cast<float>(origin.y);
  packet.ray.org_z[k] = static_cast<float>(origin.z);
  packet.ray.dir_x[k] = static_cast<float>(direction.x);
  packet.ray.dir_y[k] = static_cast<float>(direction.y);
  packet.ray.dir_z[k] = static_cast<float>(direction.z);
  packet.ray.tnear[k] = static_cast<float>(t_near);
  packet.ray.tfar[k] = static_cast<float>(t_far);
  packet.ray.time[k] = 0.0f;
  packet.ray.mask[k] = 0xFFFFFFFFu;
  packet.ray.id[k] = static_cast<unsigned>(k);
  packet.ray.flags[k] = 0;
  packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
  packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
}

}  // namespace sightline::raycast
