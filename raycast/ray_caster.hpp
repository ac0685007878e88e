// The Embree 3 primary-ray caster: one ray per pixel centre, the per-pixel visibility reference.
//
// Rays leave the eye through pixel centres along ViewTransform::pixel_ray_direction (forward
// component 1), so the hit distance t is the linear view depth and [near, far] is [tnear, tfar].
// Vertices are handed to Embree as float32 relative to the scene's bounding-box centre (the
// "local origin"), so a scene far from the world origin keeps its float precision.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/frame.hpp>
#include <sightline/options.hpp>
#include <sightline/stats.hpp>

#include "core/memory_budget.hpp"
#include "core/pixel_ray_table.hpp"

namespace sightline::raycast {

struct RayHit {
  std::uint32_t id = kNoHit;  // global primitive id
  double t = 0.0;             // ray parameter at the hit
  double u = 0.0, v = 0.0;    // Embree barycentrics of vertices 1 and 2
};

// A BVH build's progress, for a caller that reports it: Embree's share done so far, and a flag
// that cancels the build (the constructor then throws Cancelled).
struct BuildMonitor {
  std::atomic<double> fraction{0.0};
  const std::atomic<bool>* cancel = nullptr;
};

// Owns an Embree device and a committed scene; immutable after construction, so render() and
// intersect() may be called from several threads. Embree errors become sightline::Error(Internal,
// "embree", ...), or BudgetExceeded when Embree runs out of memory.
class RayCaster {
 public:
  // Builds the BVH; with a ledger, its memory is counted there (throws Error(BudgetExceeded,
  // "memory budget", ...) past the budget). Throws Error(InvalidArgument, ...) for a bad packet size,
  // and Cancelled when the monitor's cancel flag is set during the build.
  RayCaster(const Scene& scene, const RayCastOptions& options = {}, MemoryLedger* ledger = nullptr,
            BuildMonitor* monitor = nullptr);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // One ray per pixel centre, over 4x4 tiles on all threads (TBB). Deterministic: each pixel's
  // result depends on its own ray only. Without `color` the frame's colour is left empty.
  // Precondition: validate_camera(camera) passed.
  Frame render(const Camera& camera, RayCastStats* stats = nullptr, MemoryLedger* ledger = nullptr, bool color = true) const;

  // Nearest hit of one ray (world space) with t in [t_near, t_far].
  std::optional<RayHit> intersect(const glm::dvec3& origin, const glm::dvec3& direction, double t_near,
                                  double t_far) const;

  // The undistorted pixel points of a distorted view's lens, kept for the last few lenses cast
  // through (computed here when new); nullptr for a view without distortion. Thread-safe.
  std::shared_ptr<const LensPoints> lens_points(const ViewTransform& view) const;

  double build_ms() const;
  // The point vertices and rays are made relative to before conversion to float32.
  glm::dvec3 local_origin() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// Builds a ray caster and renders one frame (build time included in stats->build_ms).
Frame render_raycast(const Scene& scene, const Camera& camera, const RayCastOptions& options = {},
                     RayCastStats* stats = nullptr);

}  // namespace sightline::raycast
