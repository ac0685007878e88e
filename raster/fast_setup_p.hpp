// The fast z-buffer's front end: every vertex transformed once (in parallel), then primitives
// set up chunk by chunk, in id order within a chunk, into binned records with their tile counts.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/camera.hpp"
#include "mesh/scene.hpp"
#include "raster/binned_triangle_p.hpp"
#include "raster/binning_p.hpp"
#include "raster/primitive_setup.hpp"

namespace sightline::raster {

// The set-up triangles of primitives [begin, end), in drawing order, and their tile counts.
struct SetupChunk {
  std::uint32_t begin = 0, end = 0;
  std::vector<binned::Triangle> records;
  std::vector<std::uint8_t> drawn, hidden;  // per record, set by the tile loop
  std::vector<std::uint32_t> tile_count;    // per tile: records binned there; then the bin write cursor
  PrimitiveStats primitives;
  std::uint64_t tile_edge_rejected = 0;
};

// prepare_view (raster/primitive_setup.hpp) into `out`, reusing its buffers, vertices in parallel.
void prepare_view_into(const Scene& scene, const Camera& camera, int subpixel_bits, CullMode cull, PreparedView& out);

// Sets up primitives [chunk.begin, chunk.end) exactly as setup_primitive does, appends their
// records and counts the tiles each is binned to. Clears the chunk's previous contents.
void setup_chunk(const Scene& scene, const PreparedView& prepared, const TileGrid& grid, SetupChunk& chunk);

}  // namespace sightline::raster
