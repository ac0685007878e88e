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
#include "raster/raster_isa.hpp"

namespace sightline::raster {

enum class RasterPath { Fast, Reference };

struct ZBufferOptions {
  int subpixel_bits = kDefaultSubpixelBits;  // 1..16
  CullMode cull = CullMode::Auto;
  RasterPath path = RasterPath::Fast;
  RasterIsa isa = RasterIsa::Auto;           // fast path only (raster/raster_isa.hpp)
  bool resolve_colors = true;                // false: id and depth only, frame.color left empty
  // What the depth buffer stores (raster/depth_format.hpp). Formats other than the engine's
  // float32 1/w are experiments, run by the reference path whichever path is asked for.
  DepthFormat depth_format = DepthFormat::InverseW;
};

// What the fast path skipped and where its time went (all zero for the reference path).
struct BinningStats {
  std::uint64_t tiles = 0;                  // screen tiles (kTileSize^2 pixels)
  std::uint64_t tiles_untouched = 0;        // tiles no triangle was binned to
  std::uint64_t bin_entries = 0;            // (triangle, tile) pairs
  std::uint64_t setup_triangles = 0;        // set-up triangles binned (after clipping and fanning)
  std::uint64_t kernel_tier[3] = {0, 0, 0};  // ... whose edge values fit int32, a double, only int64
  std::uint64_t point_triangles = 0;        // ... with at most 2 x 2 samples, rasterized during setup
  std::uint64_t point_samples = 0;          // their covered samples depth-tested in the tiles
  std::uint64_t tile_edge_rejected = 0;     // tiles of a triangle's bounding box it misses, skipped in binning
  std::uint64_t tile_depth_rejected = 0;    // (triangle, tile) pairs skipped by the tile's coarse depth
  std::uint64_t blocks_visited = 0;         // 8x8 blocks of (triangle, tile) pairs
  std::uint64_t blocks_edge_rejected = 0;   // ... wholly outside one edge
  std::uint64_t blocks_depth_rejected = 0;  // ... behind everything drawn in the block (coarse depth)
  std::uint64_t blocks_rasterized = 0;
  std::uint64_t triangles_depth_rejected = 0;  // set-up triangles whose every block failed the coarse depth test
  std::uint64_t binning_bytes = 0;          // set-up records, bins and per-tile counts in use this frame
  std::string isa;                          // kernels used: "scalar", "avx2", "avx512"
};

struct ZBufferStats {
  PrimitiveStats primitives;
  std::uint64_t pixels_tested = 0;   // covered samples that reached the depth test
  std::uint64_t pixels_written = 0;  // samples that passed it
  BinningStats binning;              // fast path only
  double transform_ms = 0.0;         // vertex transform, outcodes, culling decisions
  double setup_ms = 0.0;             // fast path: clip, setup and binning (the reference counts it in raster_ms)
  double raster_ms = 0.0;            // rasterize and depth test (reference: also clip and setup); fast: id and depth written
  double resolve_ms = 0.0;           // reference: 1/w -> linear depth and shading; fast: shading
};

// Renders scene from camera with options.path (the fast path by default) into a new frame.
// Both paths give bit-identical id and depth buffers. Throws Error for options out of range, or
// when options.isa names an instruction set this CPU lacks.
// Precondition: validate_camera(camera) passed.
Frame render_zbuffer(const Scene& scene, const Camera& camera, const ZBufferOptions& options = {},
                     ZBufferStats* stats = nullptr);

// Renders scene from camera into a new frame. Throws Error for options out of range.
// Precondition: validate_camera(camera) passed.
Frame render_zbuffer_reference(const Scene& scene, const Camera& camera, const ZBufferOptions& options,
                               ZBufferStats* stats = nullptr);

// Converts a reversed 1/w buffer into linear depth (+inf where nothing was drawn).
void inverse_depth_to_linear(const std::vector<float>& inv_w, std::vector<float>& depth);

}  // namespace sightline::raster
