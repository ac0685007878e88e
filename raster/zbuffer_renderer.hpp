// The fast z-buffer, bit-identical to render_zbuffer_reference (raster/render_zbuffer.hpp).
//
// Pipeline (sort-middle, as in tiled GPU and software rasterizers):
// 1. Vertex pass (threads, SIMD lanes): clip coordinates, outcodes, snapped and unsnapped screen
//    positions, 1/w (raster/setup_lanes_impl_p.hpp).
// 2. Setup in chunks of consecutive primitive ids (threads): back-face culling and outcode reject,
//    then 64 triangles at a time in SIMD lanes (AVX-512 / AVX2 / SSE2 vector extensions) the
//    reference's snapping, bounds, edge functions and depth weights; the scalar clipper only for
//    triangles crossing near/far or leaving the guard band. Triangles with at most 2x2 samples in
//    their bounds are rasterized exactly right there ("point records").
// 3. Binning into 64x64 tiles (two passes, prefix sums): each bin lists its triangles in
//    primitive-id order; a triangle within one tile is copied into the bin, one over several is
//    referenced.
// 4. Tiles in parallel, each by one thread, in an L1-sized buffer of float 1/w and ids: 8x8 blocks
//    trivially rejected per edge and by a coarse depth bound (the block's farthest written depth),
//    SIMD edge functions in int32, double or int64 lanes as the triangle's edge values require
//    (binning.cpp: tier_of), then linear depth and ids into the frame.
// With the scene's clusters (ZBufferOptions::clusters), whole clusters outside the view or turned
// away are skipped before step 2 (raster/clusters.hpp), step 1 transforms only the drawn ones'
// vertex blocks when the culling decisions allow, and under ZBufferOptions::occlusion the nearest
// clusters go through steps 2-4 first, alone; those hidden behind them are skipped and the rest
// are drawn into the tiles that pass kept (raster/occlusion.hpp).
// Why the result equals the reference: every pixel sees the same triangles in the same order with
// the same integer edge values and the same float operations; the strict depth test keeps ties
// for the triangle drawn first; and a skipped block or triangle is one that could not have
// written a pixel (every skip compares a proven upper bound of its depths with a lower bound of
// the buffer's).
//
// A renderer keeps its buffers between frames: fresh multi-megabyte allocations cost more in page
// faults than a whole frame of rendering.
#pragma once

#include <memory>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/frame.hpp>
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
  // Throws InvalidArgument errors for options out of range or an instruction set this CPU lacks,
  // BudgetExceeded when the memory budget refuses.
  // Precondition: validate_camera(camera) passed. Not to be called concurrently on one renderer.
  void render(const Scene& scene, const Camera& camera, const ZBufferOptions& options, Frame& frame,
              ZBufferStats* stats = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sightline::raster
