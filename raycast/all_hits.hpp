// The ray-cast reference for transparency: every hit along each pixel's ray, gathered with an
// Embree intersection filter that records the candidate hit and rejects it (so traversal goes on
// to the next one), sorted by depth (ties by primitive id), and composited back to front with the
// renderers' shading (raster/shading.hpp) and straight-alpha "over" (raster/composite.hpp).
//
// Ties in depth go to the lower primitive id as the nearer layer, the order in which the BSP
// painter draws coplanar fragments. Hits are deduplicated per primitive (Embree may report a
// primitive once per BVH leaf that references it).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/frame.hpp>
#include "core/memory_budget.hpp"
#include "core/view_transform.hpp"
#include <sightline/stats.hpp>

namespace sightline::raycast {

struct LayerHit {
  std::uint32_t id = kNoHit;
  double depth = 0.0;  // linear view depth, from the triangle's plane in double
};

struct AllHitsStats {
  double build_ms = 0.0, trace_ms = 0.0;
  std::uint64_t rays = 0, hits = 0;
  std::uint64_t max_layers = 0;  // most hits on one ray
};

// Owns its own Embree device and scene (the filter needs a scene of its own); immutable after
// construction. Embree errors become sightline::Error(Internal, "embree", ...), or BudgetExceeded
// when Embree runs out of memory.
class AllHitsCaster {
 public:
  // Builds its BVH; with a ledger, its memory is counted there.
  explicit AllHitsCaster(const Scene& scene, MemoryLedger* ledger = nullptr);
  ~AllHitsCaster();
  AllHitsCaster(const AllHitsCaster&) = delete;
  AllHitsCaster& operator=(const AllHitsCaster&) = delete;

  // Every hit with near <= depth <= far on the ray through pixel (x, y), nearest first.
  std::vector<LayerHit> hits(const ViewTransform& view, int x, int y) const;
  // Every hit with t_near <= t <= t_far (float32) on the ray eye + t * direction (its forward
  // component 1: t is the depth), nearest first.
  std::vector<LayerHit> hits(const ViewTransform& view, const glm::dvec3& direction, double t_near, double t_far) const;
  // The same on the ray origin + t * direction (an orthographic view's pixel ray starts off the eye).
  std::vector<LayerHit> hits(const ViewTransform& view, const glm::dvec3& origin, const glm::dvec3& direction, double t_near,
                             double t_far) const;

  // Sixteen rays at once (a 4x4 tile's, as one rtcIntersect16): for each ray k with valid[k], the
  // ids of every triangle hit with t_near[k] <= t <= t_far[k] (float32), each once, into ids[k].
  // `origins`: each ray's start, or null for the eye. `skipped`: for each ray, a triangle left out
  // of its ids (the hit whose window it is: most windows hold nothing else), or null.
  void ids_in_windows16(const ViewTransform& view, const glm::dvec3 (&directions)[16], const double (&t_near)[16],
                        const double (&t_far)[16], const bool (&valid)[16], std::vector<std::uint32_t> (&ids)[16],
                        const glm::dvec3* origins = nullptr, const std::uint32_t* skipped = nullptr) const;

  // The composited frame: colour from all layers, id and depth of the nearest hit. Rows run in
  // parallel; each pixel depends on its own ray only. Precondition: validate_camera(camera) passed.
  Frame render(const Camera& camera, AllHitsStats* stats = nullptr, MemoryLedger* ledger = nullptr) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sightline::raycast
