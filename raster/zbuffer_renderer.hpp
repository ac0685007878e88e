// The fast z-buffer, bit-identical to render_zbuffer_reference (raster/render_zbuffer.hpp).
//
// Pipeline: vertices transformed once (threads) -> primitives set up in chunks of consecutive ids
// (threads): cull, outcode reject, clip only across near/far or the guard band, snap, edge
// functions, depth weights -> binned into 64 x 64 screen tiles, each tile's list in primitive-id
// order -> tiles rasterized in parallel, each by one thread into an L1-sized buffer: 8 x 8 blocks
// trivially rejected per edge and by a coarse depth bound (the block's farthest written depth),
// SIMD edge functions and depth per block (AVX-512, AVX2 or scalar, chosen at run time).
// Why the result equals the reference: every pixel sees the same triangles in the same order with
// the same integer edge values and the same float operations; the strict depth test keeps ties
// for the triangle drawn first; and a skipped block or triangle is one that could not have
// written a pixel.
//
// A renderer keeps its buffers between frames: fresh multi-megabyte allocations cost more in page
// faults than a whole frame of rendering.
#pragma once

#include <memory>

#include "mesh/camera.hpp"
#include "mesh/scene.hpp"
#include "raster/frame.hpp"
#include "raster/render_zbuffer.hpp"

namespace sightline::raster {

class ZBufferRenderer {
 public:
  ZBufferRenderer();
  ~ZBufferRenderer();
  ZBufferRenderer(const ZBufferRenderer&) = delete;
  ZBufferRenderer& operator=(const ZBufferRenderer&) = delete;

  // Renders into `frame` (resized to the camera; its buffers reused when they fit). Uses TBB for
  // threads; the result does not depend on the number of threads. options.path is ignored.
  // Throws Error for options out of range or an instruction set this CPU lacks.
  // Precondition: validate_camera(camera) passed. Not to be called concurrently on one renderer.
  void render(const Scene& scene, const Camera& camera, const ZBufferOptions& options, Frame& frame,
              ZBufferStats* stats = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sightline::raster
