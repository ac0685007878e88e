// The per-view front end shared by the rasterizing renderers: transform every vertex once, decide
// back-face culling per mesh, then turn a primitive into set-up triangles ready for
// for_each_covered_pixel: cull, reject by outcodes, clip only when a plane is crossed, fan, snap.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include "core/memory_budget.hpp"
#include "raster/backface.hpp"
#include "raster/clip_homogeneous.hpp"
#include "raster/fixed_point.hpp"
#include "raster/triangle_setup.hpp"
#include "core/view_transform.hpp"
#include <sightline/stats.hpp>

namespace sightline::raster {

struct PreparedView {
  ViewTransform view;
  ScreenMapping mapping;
  ClipVolume volume;
  std::vector<ClipPoint> clip;            // per scene vertex
  std::vector<std::uint8_t> outcodes;     // per scene vertex
  std::vector<CulledFaces> culling;       // per mesh
};

// Precondition: validate_camera(camera) passed; 1 <= subpixel_bits <= kMaxSubpixelBits.
// Counts its per-vertex arrays in `ledger` first, when given.
PreparedView prepare_view(const Scene& scene, const Camera& camera, int subpixel_bits, CullMode cull,
                          MemoryLedger* ledger = nullptr);

// Up to kMaxClippedVertices - 2 set-up triangles from one primitive.
using SetupBatch = std::array<TriangleSetup, kMaxClippedVertices - 2>;

// Sets up scene triangle `id`; returns how many triangles were written to out (0 when culled,
// rejected or degenerate) and counts the outcome in stats.
std::size_t setup_primitive(const Scene& scene, const PreparedView& prepared, std::uint32_t id, SetupBatch& out,
                            PrimitiveStats& stats);

// Same for a triangle given by clip-space points and its outcodes (no culling): used for polygons
// that are not scene triangles, such as BSP fragments.
std::size_t setup_clip_triangle(const std::array<ClipPoint, 3>& clip, std::uint32_t outcode_or,
                                std::uint32_t outcode_and, const PreparedView& prepared, SetupBatch& out,
                                PrimitiveStats& stats);

}  // namespace sightline::raster
