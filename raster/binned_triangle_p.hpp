// The fast z-buffer's data between its stages: set-up triangles as compact records, the work of
// one screen tile, and the per-instruction-set tile rasterizers.
//
// Everything here is plain data with no inline functions, because this header is included by
// translation units compiled with different instruction-set flags (tile_kernels_*.cpp): an inline
// function emitted by an AVX-512 unit could otherwise be picked by the linker for all callers.
#pragma once

#include <cstddef>
#include <cstdint>

#include "raster/depth_readout_p.hpp"

namespace sightline::raster {
class DepthTieResolver;  // raster/depth_tie.hpp
}  // namespace sightline::raster

namespace sightline::raster::binned {

inline constexpr int kTileSize = 64;  // pixels per tile side: 64 x 64 x (4 B depth + 4 B id) = 32 KiB, L1-sized
inline constexpr int kBlockSize = 8;  // pixels per block side, the unit of trivial reject and coarse depth
inline constexpr int kBlocksPerTileSide = kTileSize / kBlockSize;
inline constexpr int kBlocksPerTile = kBlocksPerTileSide * kBlocksPerTileSide;
inline constexpr int kPixelsPerBlock = kBlockSize * kBlockSize;

// Which lanes can hold every edge value the kernels compute for a triangle (see tier_of in
// zbuffer_renderer.cpp for the bound): 32-bit integers, integers exact in a double, or int64.
enum Tier : std::uint8_t { kTier32 = 0, kTier53 = 1, kTier64 = 2 };

// One set-up triangle (raster/triangle_setup.hpp) as binning stores it: one cache line. Edge i
// runs from vertex i + 1 to vertex i + 2: E_i(P) = a_i P.x + b_i P.y + c_i with a_i = -dy,
// b_i = dx, c_i = dy x_from - dx y_from, exact in int64 (binned_edges_p.hpp). A sample is covered
// when every E_i >= its top-left bias; its depth is
// (dw[0] * float(E_0) + dw[1] * float(E_1)) + dw[2] * float(E_2).
//
// head, for tier 32 (most triangles): E_0, E_1, E_2 at the sample of pixel (min_x, min_y), then
// a_0..2, b_0..2 (all fit int32 in tier 32), so the tile loop starts from them directly;
// other tiers: the snapped vertices x_0..2, y_0..2 (|.| <= 2^29), ordered so that area2 > 0.
//
// A point record (z_bound < 0) is a tier-32 triangle whose bounds hold at most 2 x 2 samples,
// already rasterized by the setup: head[k] (k = 0..3) is the float depth, as bits, of sample
// (min_x + k % 2, min_y + k / 2), and bit k of head[4] says whether it is covered; the tile loop
// only depth-tests those samples.
struct alignas(64) Triangle {
  std::int32_t head[9];
  float dw[3];                              // depth weights, >= 0
  float z_bound;                            // >= every depth the kernels can compute for a covered sample; -1: points
  std::uint32_t id;                         // primitive id
  std::uint16_t min_x_tier;                 // bits 0-13: min_x; bits 14-15: Tier (image sides <= 2^14)
  std::uint16_t max_x, min_y, max_y;        // inclusive pixel bounds, inside the image
};
static_assert(sizeof(Triangle) == 64);
inline constexpr int kTierShift = 14;
inline constexpr std::uint16_t kMinXMask = (1u << kTierShift) - 1;

// Counters of one tile, summed over tiles.
struct TileCounters {
  std::uint64_t triangles = 0;
  std::uint64_t tile_edge_rejected = 0;
  std::uint64_t tile_depth_rejected = 0;
  std::uint64_t blocks_visited = 0;
  std::uint64_t blocks_edge_rejected = 0;
  std::uint64_t blocks_depth_rejected = 0;
  std::uint64_t blocks_rasterized = 0;
  std::uint64_t pixels_tested = 0;
  std::uint64_t pixels_written = 0;
  std::uint64_t triangles_depth_rejected = 0;  // copied slots whose every block failed the coarse depth test
  std::uint64_t point_samples = 0;             // covered samples of point records depth-tested
  std::uint64_t exact_depth_ties = 0;          // depth tests within float32's tie bound, decided exactly
  std::uint64_t thin_rows = 0;                 // tile rows of thin triangles walked sample by sample (tile_loop_p.hpp)
};

// One tile's work: its bin, the triangles binned to it in drawing order as 64-byte slots. A
// triangle within one tile is copied into its slot (the tile reads its bin sequentially); a
// triangle over several tiles is a reference slot (tier kTierReference, head[0] = entry), naming
// record (entry & kLocalMask) of chunk (entry >> kChunkShift).
inline constexpr std::uint16_t kTierReference = 3;
inline constexpr int kChunkShift = 24;
inline constexpr std::uint32_t kLocalMask = (1u << kChunkShift) - 1;

// Flags of a triangle's fate in a tile: drawn (some block rasterized), hidden (some block or the
// whole tile rejected by the coarse depth test).
inline constexpr std::uint8_t kDrawn = 1, kHidden = 2;

struct TileJob {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;         // pixels [x0, x1) x [y0, y1), inside the image
  const Triangle* slots = nullptr;
  std::size_t slot_count = 0;
  const Triangle* const* chunk_records = nullptr;
  std::uint8_t* const* chunk_flags = nullptr;  // per record: kDrawn | kHidden bits, one byte each (see below)
  int width = 1, height = 1, subpixel_bits = 8;  // the screen mapping (raster/fixed_point.hpp)
  float* depth = nullptr;                      // frame buffers, row-major, width * height
  DepthReadout readout;                        // stored value -> the frame's linear depth
  std::uint32_t* id = nullptr;
  const DepthTieResolver* ties = nullptr;      // exact decisions of depth ties (raster/depth_tie.hpp); required
  // Occluders' pass (raster/occlusion.hpp): when set, depth and id are not written; instead
  // block_bound[(y / 8) * block_columns + x / 8] for each 8x8 block of the tile gets a lower bound
  // of the 1/w its pixels hold (0 unless every pixel of the block inside the image was drawn), and
  // the tile's contents are kept in *kept.
  float* block_bound = nullptr;
  int block_columns = 0;
  // Without block_bound: when set, the tile starts from these contents instead of empty.
  struct TileContents* kept = nullptr;
};

// A tile's depth and ids between two passes over it (same layout as TileScratch).
struct TileContents {
  std::uint64_t ready;  // blocks drawn into (the others are empty)
  float z[kBlocksPerTile * kPixelsPerBlock];
  std::uint32_t id[kBlocksPerTile * kPixelsPerBlock];
};
// chunk_flags[c] holds two bytes per record of chunk c: [2 k] drawn, [2 k + 1] hidden, set to 1 by
// any tile (several threads may store 1 concurrently; relaxed atomic stores).

// A worker's tile buffers: block-major (64 blocks of 8 x 8, each row-major), reversed 1/w depth.
struct alignas(64) TileScratch {
  float z[kBlocksPerTile * kPixelsPerBlock];
  std::uint32_t id[kBlocksPerTile * kPixelsPerBlock];
  float block_min[kBlocksPerTile];             // lower bound of z in the block (0 until every pixel is written)
  std::uint64_t block_written[kBlocksPerTile];  // pixels written at least once
  std::uint64_t block_valid[kBlocksPerTile];    // pixels inside the image
  // The plane group (raster/plane_groups.hpp) of every triangle ever written in the block, when
  // they share one: kNoGroupYet before any, kMixedGroups once two differ (left at kNoGroupYet when
  // the frame's ties have no groups). Lets a tie skip looking up the groups of the stored ids.
  std::uint32_t block_group[kBlocksPerTile];
};
inline constexpr std::uint32_t kNoGroupYet = 0xFFFFFFFFu, kMixedGroups = 0xFFFFFFFEu;

using TileFunction = void (*)(const TileJob& job, TileScratch& scratch, TileCounters& counters);

// The tile rasterizers, one per instruction set; each fills job's pixels of the frame with depth
// (linear, +inf for no hit) and id. The AVX2 and AVX-512 ones may only be called on CPUs that
// have those instructions (raster/raster_isa.hpp).
TileFunction tile_function_scalar();
TileFunction tile_function_avx2();
TileFunction tile_function_avx512();

}  // namespace sightline::raster::binned
