// The fast z-buffer's front end: every vertex transformed once (threads, SIMD), then primitives
// set up in chunks of consecutive ids (threads), 64 at a time in SIMD lanes, into binned records
// with their tile counts. Triangles that cross the near/far planes or leave the guard band take
// the scalar clipping path of raster/primitive_setup.hpp, so every primitive is set up exactly as
// setup_primitive does it.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include "raster/binned_triangle_p.hpp"
#include "raster/binning_p.hpp"
#include "raster/primitive_setup.hpp"
#include "raster/setup_lanes_p.hpp"

namespace sightline::raster {

// Per-vertex results of the vertex pass, structure of arrays.
struct FrontEnd {
  PreparedView prepared;  // view, mapping, clip volume, culling decisions (clip/outcodes unused)
  lanes::Functions kernels{};
  std::vector<lanes::ScreenVertex> screen;
  std::vector<std::uint8_t> outcode;
};

// The set-up triangles of primitives [begin, end), in drawing order, and their tile counts.
struct SetupChunk {
  std::uint32_t begin = 0, end = 0;
  std::vector<binned::Triangle> records;  // the first record_count are this frame's (the rest: capacity)
  std::size_t record_count = 0;
  std::vector<std::uint8_t> flags;          // per record: drawn, hidden (binned::TileJob::chunk_flags)
  std::vector<std::uint32_t> tile_count;    // per tile: records binned there; then the bin write cursor
  std::vector<std::uint32_t> referenced;    // records over several tiles (bins hold references to them)
  PrimitiveStats primitives;
  std::uint64_t tile_edge_rejected = 0;
  std::uint64_t tier_count[3] = {0, 0, 0};  // records per binned::Tier
  std::uint64_t point_count = 0;            // point records among them
  std::uint64_t no_sample_count = 0;        // triangles between sample centres, dropped before the lanes
  std::unique_ptr<lanes::SetupLanes> lanes;  // scratch
};

// Transforms every vertex (in parallel) into `front`, reusing its buffers.
void prepare_front_end(const Scene& scene, const Camera& camera, int subpixel_bits, CullMode cull,
                       const lanes::Functions& kernels, FrontEnd& front);

// The view and the culling decisions alone (sized buffers, no vertex transformed), for a frame
// that transforms only what it draws. The decisions are decide_culling's without outcodes:
// callers check culling_needs_outcodes (raster/backface.hpp) first.
void prepare_front_end_view(const Scene& scene, const Camera& camera, int subpixel_bits, CullMode cull,
                            const lanes::Functions& kernels, FrontEnd& front);

// Transforms the vertices of the blocks (kVertexBlock vertices each, raster/clusters.hpp) set in
// `blocks` and not in `done`, with the same results as prepare_front_end's pass, and sets them
// in `done` (resized; all clear for a new frame).
void transform_vertex_blocks(const Scene& scene, FrontEnd& front, const std::vector<std::uint64_t>& blocks,
                             std::vector<std::uint64_t>& done);

// Sets up primitives [chunk.begin, chunk.end) exactly as setup_primitive does, replaces the
// chunk's records with theirs and counts the tiles each is binned to. With drawn_bits (one bit per
// primitive id, raster/clusters.hpp: cull_clusters), only the primitives whose bit is set are
// set up and counted, and those set in facing_bits skip the facing test (they would not be
// culled); chunk.begin is then a multiple of 64.
void setup_chunk(const Scene& scene, const FrontEnd& front, const TileGrid& grid, const std::uint64_t* drawn_bits,
                 const std::uint64_t* facing_bits, SetupChunk& chunk);

}  // namespace sightline::raster
