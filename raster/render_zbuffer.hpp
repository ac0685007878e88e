// The z-buffer renderer: exact fixed-point rasterization with a reversed float32 1/w depth test.
//
// Pipeline (raster/primitive_setup.hpp): transform -> back-face cull -> outcodes -> homogeneous
// clip (only when needed) -> snap -> top-left edge functions -> perspective-correct 1/w ->
// depth test. Depth precision: the buffer holds float32 1/w with larger = nearer, so every depth
// keeps ~1e-7 relative precision (a standard z/w buffer with near = 0.01 loses three to four
// digits far away). Ties keep the triangle drawn first (strict >), triangles are drawn in
// primitive-id order, so the result is a pure function of the scene and camera.
//
// Two paths compute exactly the same id and depth buffers, bit for bit: the scalar reference
// (raster/zbuffer_reference.cpp, one triangle at a time over the whole image) and the fast path
// (raster/zbuffer_renderer.hpp: SIMD setup, binning into screen tiles, SIMD edge functions,
// hierarchical block rejection, a per-block coarse depth bound, threads over tiles).
#pragma once

#include <cstdint>
#include <string>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include "raster/backface.hpp"
#include "raster/depth_format.hpp"
#include "raster/fixed_point.hpp"
#include <sightline/frame.hpp>
#include "raster/primitive_setup.hpp"
#include "core/memory_budget.hpp"
#include "raster/raster_isa.hpp"
#include <sightline/options.hpp>
#include <sightline/stats.hpp>

namespace sightline::raster {

struct ClusterSet;   // raster/clusters.hpp
struct PlaneGroups;  // raster/plane_groups.hpp

// Occlusion culling of clusters (raster/occlusion.hpp): never; when the drawn clusters overlap
// enough for the occluders' pass to pay; always (tests).
enum class OcclusionMode : std::uint8_t { Off, Auto, Always };

struct ZBufferOptions {
  int subpixel_bits = kDefaultSubpixelBits;  // 1..16
  CullMode cull = CullMode::Auto;
  RasterPath path = RasterPath::Fast;
  RasterIsa isa = RasterIsa::Auto;           // fast path only (raster/raster_isa.hpp)
  bool resolve_colors = true;                // false: id and depth only, frame.color left empty
  // What the depth buffer stores (raster/depth_format.hpp). Formats other than the engine's
  // float32 1/w are experiments, run by the reference path whichever path is asked for.
  DepthFormat depth_format = DepthFormat::InverseW;
  MemoryLedger* ledger = nullptr;            // counts what the frame allocates (null: its own, default budget)
  // The scene's clusters (fast path only; null or built from another scene: every triangle is set
  // up). Culled clusters are skipped whole; the frame is the same either way.
  const ClusterSet* clusters = nullptr;
  // With clusters: drawn clusters hidden behind the nearest ones are skipped too (raster/occlusion.hpp).
  OcclusionMode occlusion = OcclusionMode::Auto;
  bool exact_depth_ties = true;  // false: ties by float32's > alone (benchmarks; ExperimentalRenderOptions)
  const PlaneGroups* planes = nullptr;  // the scene's plane groups, when built: faster ties, the same frame
};

// Renders scene from camera with options.path (the fast path by default) into a new frame.
// Both paths give bit-identical id and depth buffers. Throws InvalidArgument errors for options
// out of range, or when options.isa names an instruction set this CPU lacks.
// Precondition: validate_camera(camera) passed.
Frame render_zbuffer(const Scene& scene, const Camera& camera, const ZBufferOptions& options = {},
                     ZBufferStats* stats = nullptr);

// Renders scene from camera into a new frame. Throws Error(InvalidArgument, ...) for options out
// of range.
// Precondition: validate_camera(camera) passed.
Frame render_zbuffer_reference(const Scene& scene, const Camera& camera, const ZBufferOptions& options,
                               ZBufferStats* stats = nullptr);

// Converts a reversed 1/w buffer (or an orthographic view's stored depth, `readout`) into linear
// depth (+inf where nothing was drawn). inv_w and depth may be one vector: it is converted in place.
void inverse_depth_to_linear(const std::vector<float>& inv_w, std::vector<float>& depth, const DepthReadout& readout = {});

}  // namespace sightline::raster
