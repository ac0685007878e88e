// The z-buffer renderer: exact fixed-point rasterization with a reversed float32 1/w depth test.
//
// Pipeline (raster/primitive_setup.hpp): transform -> back-face cull -> outcodes -> homogeneous
// clip (only when needed) -> snap -> top-left edge functions -> perspective-correct 1/w ->
// depth test. Depth precision: the buffer holds float32 1/w with larger = nearer, so every depth
// keeps ~1e-7 relative precision (a standard z/w buffer with near = 0.01 loses three to four
// digits far away). Ties keep the triangle drawn first (strict >), triangles are drawn in
// primitive-id order, so the result is a pure function of the scene and camera.
#pragma once

#include <cstdint>

#include "mesh/camera.hpp"
#include "mesh/scene.hpp"
#include "raster/backface.hpp"
#include "raster/fixed_point.hpp"
#include "raster/frame.hpp"
#include "raster/primitive_setup.hpp"

namespace sightline::raster {

struct ZBufferOptions {
  int subpixel_bits = kDefaultSubpixelBits;  // 1..16
  CullMode cull = CullMode::Auto;
};

struct ZBufferStats {
  PrimitiveStats primitives;
  std::uint64_t pixels_tested = 0;   // covered samples that reached the depth test
  std::uint64_t pixels_written = 0;  // samples that passed it
  double transform_ms = 0.0;         // vertex transform, outcodes, culling decisions
  double raster_ms = 0.0;            // clip, setup, rasterize, depth test
  double resolve_ms = 0.0;           // 1/w -> linear depth, shading
};

// Renders scene from camera into a new frame. Throws Error for options out of range.
// Precondition: validate_camera(camera) passed.
Frame render_zbuffer_reference(const Scene& scene, const Camera& camera, const ZBufferOptions& options,
                               ZBufferStats* stats = nullptr);

// Converts a reversed 1/w buffer into linear depth (+inf where nothing was drawn).
void inverse_depth_to_linear(const std::vector<float>& inv_w, std::vector<float>& depth);

}  // namespace sightline::raster
