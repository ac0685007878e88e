// The portable tile rasterizer: the shared tile loop with one pixel at a time, int64 edge
// functions and the reference's depth expression. Used where the CPU has no AVX2.
#include "raster/tile_loop_p.hpp"

namespace sightline::raster::binned {
namespace {

struct ScalarKernels {
  using Tier32 = ScalarTier;
  using Tier53 = ScalarTier;
  using Tier64 = ScalarTier;

  static std::uint64_t thin_rows(const ThinEdges& t, int k_first, int k_last, int rx0, int rx1) {
    return thin_rows_scalar(t, k_first, k_last, rx0, rx1);
  }

  static void clear_block(float* z, std::uint32_t* id) {
    for (int p = 0; p < kPixelsPerBlock; ++p) {
      z[p] = 0.0f;  // reversed depth: 0 is infinitely far
      id[p] = kNoHitId;
    }
  }

  static float block_min(const float* z, std::uint64_t valid) {
    float m = __builtin_inff();
    for (int p = 0; p < kPixelsPerBlock; ++p)
      if (((valid >> p) & 1) && z[p] < m) m = z[p];
    return m;
  }

  static void write_tile(const TileJob& job, const TileScratch& s, std::uint64_t ready) {
    for (int y = job.y0; y < job.y1; ++y) {
      const int ty = y - job.y0;
      float* depth = job.depth + static_cast<std::size_t>(y) * job.width;
      std::uint32_t* id = job.id + static_cast<std::size_t>(y) * job.width;
      for (int x = job.x0; x < job.x1; ++x) {
        const int tx = x - job.x0;
        const int b = (ty / kBlockSize) * kBlocksPerTileSide + tx / kBlockSize;
        if ((ready >> b) & 1) {
          const int p = b * kPixelsPerBlock + (ty % kBlockSize) * kBlockSize + tx % kBlockSize;
          const float inv_w = s.z[p];
          // fixed_point.hpp linear_depth (not called: this unit keeps to plain data headers).
          const float linear = job.readout.orthographic ? job.readout.far - (inv_w - 1.0f) * job.readout.range : 1.0f / inv_w;
          depth[x] = inv_w > 0.0f ? linear : __builtin_inff();
          id[x] = s.id[p];
        } else {
          depth[x] = __builtin_inff();
          id[x] = kNoHitId;
        }
      }
    }
  }
};

void rasterize_tile_scalar(const TileJob& job, TileScratch& scratch, TileCounters& counters) {
  rasterize_tile<ScalarKernels>(job, scratch, counters);
}

}  // namespace

TileFunction tile_function_scalar() { return &rasterize_tile_scalar; }

}  // namespace sightline::raster::binned
