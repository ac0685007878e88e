#include "raycast/embree_device_p.hpp"

#include <fmt/format.h>

#include <sightline/error.hpp>

#include "core/invariant.hpp"
#include "raycast/ray_caster.hpp"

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

// Embree running out of memory is the budget's kind of error; any other Embree error is Internal
// (Sightline called it wrongly, or Embree cannot run on this machine).
ErrorKind error_kind(RTCError code) {
  return code == RTC_ERROR_OUT_OF_MEMORY ? ErrorKind::BudgetExceeded : ErrorKind::Internal;
}

}  // namespace

void EmbreeErrors::callback(void* self, RTCError code, const char* message) {
  auto* errors = static_cast<EmbreeErrors*>(self);
  std::lock_guard lock(errors->mutex_);
  if (errors->first_.empty()) {
    errors->first_ = fmt::format("{}: {}", error_name(code), message ? message : "");
    errors->first_code_ = code;
  }
}

void EmbreeErrors::check(const char* during) {
  std::lock_guard lock(mutex_);
  if (first_.empty()) return;
  const std::string message = fmt::format("{} failed: {}", during, first_);
  first_.clear();
  throw Error(error_kind(first_code_), "embree", message);
}

bool EmbreeMemory::monitor(void* self, ssize_t bytes, bool post) {
  auto* memory = static_cast<EmbreeMemory*>(self);
  MemoryLedger* ledger = memory->ledger.load();
  if (!ledger) return true;
  // Frees and reports of allocations already made are counted; only a request can be refused.
  if (bytes <= 0 || post) {
    ledger->try_add(bytes);
    return true;
  }
  if (ledger->try_add(bytes)) return true;
  memory->refused = true;
  return false;
}

void create_device(DeviceHandle& handle, EmbreeErrors& errors, EmbreeMemory& memory) {
  handle.device = rtcNewDevice(nullptr);
  if (!handle.device) {
    const RTCError code = rtcGetDeviceError(nullptr);
    throw Error(error_kind(code), "embree", fmt::format("cannot create a device: {}", error_name(code)));
  }
  rtcSetDeviceErrorFunction(handle.device, &EmbreeErrors::callback, &errors);
  rtcSetDeviceMemoryMonitorFunction(handle.device, &EmbreeMemory::monitor, &memory);
}

// Embree's progress callback: the share done, and false to cancel the build.
bool report_build_progress(void* monitor, double fraction) {
  auto* m = static_cast<BuildMonitor*>(monitor);
  m->fraction.store(fraction, std::memory_order_relaxed);
  return m->cancel == nullptr || !m->cancel->load(std::memory_order_relaxed);
}

void build_embree_scene(const Scene& scene, const glm::dvec3& local_origin, RTCBuildQuality quality, RTCSceneFlags flags,
                        RTCFilterFunctionN filter, DeviceHandle& device, EmbreeErrors& errors, EmbreeMemory& memory,
                        SceneHandle& out, std::vector<std::uint32_t>& first_id_of_geometry, MemoryLedger* ledger,
                        BuildMonitor* monitor) {
  // Count Embree's allocations only while building: afterwards the ledger may be gone.
  struct Attached {
    EmbreeMemory& memory;
    ~Attached() { memory.ledger = nullptr; }
  } attached{memory};
  memory.ledger = ledger;
  memory.refused = false;
  const auto check = [&](const char* during) {
    if (memory.refused)
      throw Error(ErrorKind::BudgetExceeded, "memory budget",
                  fmt::format("needs more than the {} MiB budget for the Embree BVH of {} triangles "
                              "({} MiB counted when Embree asked for more)",
                              ledger->limit() >> 20, scene.triangles.size(), ledger->used() >> 20));
    errors.check(during);
  };
  out.scene = rtcNewScene(device.device);
  check("rtcNewScene");
  rtcSetSceneFlags(out.scene, flags);
  rtcSetSceneBuildQuality(out.scene, quality);
  if (monitor) rtcSetSceneProgressMonitorFunction(out.scene, &report_build_progress, monitor);
  for (const SceneMesh& mesh : scene.meshes) {
    RTCGeometry geometry = rtcNewGeometry(device.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), std::max<std::size_t>(mesh.vertex_count, 1)));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(unsigned), mesh.triangle_count));
    if (!vertices || !indices) rtcReleaseGeometry(geometry);
    check("allocating Embree geometry buffers");
    for (std::uint32_t v = 0; v < mesh.vertex_count; ++v) {
      const glm::dvec3 p = scene.vertices[mesh.first_vertex + v] - local_origin;
      vertices[3 * v + 0] = static_cast<float>(p.x);
      vertices[3 * v + 1] = static_cast<float>(p.y);
      vertices[3 * v + 2] = static_cast<float>(p.z);
    }
    for (std::uint32_t t = 0; t < mesh.triangle_count; ++t)
      for (int k = 0; k < 3; ++k) indices[3 * t + k] = scene.triangles[mesh.first_triangle + t][k] - mesh.first_vertex;
    if (filter) rtcSetGeometryIntersectFilterFunction(geometry, filter);
    rtcCommitGeometry(geometry);
    const unsigned geom_id = rtcAttachGeometry(out.scene, geometry);
    rtcReleaseGeometry(geometry);
    SL_CHECK(geom_id == first_id_of_geometry.size());
    first_id_of_geometry.push_back(mesh.first_triangle);
  }
  rtcCommitScene(out.scene);
  // A cancelled build is Embree's RTC_ERROR_CANCELLED: the caller asked for it, not an error.
  if (monitor && monitor->cancel && monitor->cancel->load()) throw Cancelled("BVH build");
  check("building the Embree scene");
}

}  // namespace sightline::raycast
