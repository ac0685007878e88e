// The AVX-512 tile rasterizer (F, DQ, VL, BW; compiled with those flags, chosen at run time).
//
// Tier 32 (binning.cpp: area2 + R < 2^31): 16 int32 lanes cover two rows of a block; exact,
// because every edge value in a surviving block lies in [-R, area2 + R]. int32 -> float is the
// same single rounding as the reference's int64 -> float for these values.
// Tiers 53 and 64: 8 int64 lanes cover one row; vcvtqq2ps rounds int64 -> float once, exactly as
// static_cast<float>(int64). Depth: (dw0 * f0 + dw1 * f1) + dw2 * f2 in float, never fused
// (-ffp-contract=off), then the strict > test, masked stores of depth and id.
// GCC 12 reports the _mm512_undefined_* placeholders inside its own intrinsics (cvtepi32_ps,
// reduce_min_ps) as maybe-uninitialized; the warning is about the header, not this code.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include "raster/tile_loop_p.hpp"

namespace sightline::raster::binned {
namespace {

// Tier 32: 16 int32 lanes, two block rows per vector.
struct Lanes32 {
  struct Prepared {
    __m512i offset[3];       // a * step * column + b * step * (lane / 8); |a| step, 2 |b| step <= reach < 2^31
    std::int32_t pair_step[3];  // 2 * b * step
    __m512 dw[3];
    __m512i bias[3];
    __m512i ids;
    std::uint32_t id;
  };

  static Prepared prepare(const Edges& t, std::int64_t step) {
    Prepared p;
    const __m512i column = _mm512_set_epi32(7, 6, 5, 4, 3, 2, 1, 0, 7, 6, 5, 4, 3, 2, 1, 0);
    for (int i = 0; i < 3; ++i) {
      const auto a_step = static_cast<std::int32_t>(t.a[i] * step), b_step = static_cast<std::int32_t>(t.b[i] * step);
      const __m512i across = _mm512_mullo_epi32(_mm512_set1_epi32(a_step), column);
      p.offset[i] = _mm512_mask_add_epi32(across, 0xFF00, across, _mm512_set1_epi32(b_step));
      p.pair_step[i] = 2 * b_step;
      p.dw[i] = _mm512_set1_ps(t.dw[i]);
      p.bias[i] = _mm512_set1_epi32((t.bias >> i) & 1);
    }
    p.ids = _mm512_set1_epi32(static_cast<int>(t.id));
    p.id = t.id;
    return p;
  }

  static BlockResult raster(const Prepared& p, const std::int64_t e[3], std::uint64_t lanes, int r0, int r1, float* z,
                            std::uint32_t* id, const TieContext& ties) {
    BlockResult r;
    // E at the block's first sample: an edge value of the block, so it fits int32 in tier 32.
    const auto e0 = static_cast<std::int32_t>(e[0]), e1 = static_cast<std::int32_t>(e[1]),
               e2 = static_cast<std::int32_t>(e[2]);
    for (int pair = r0 / 2; pair <= r1 / 2; ++pair) {  // no branch on masks: small triangles mispredict
      __mmask16 m = static_cast<__mmask16>(lanes >> (16 * pair));
      const __m512i v0 = _mm512_add_epi32(_mm512_set1_epi32(e0 + pair * p.pair_step[0]), p.offset[0]);
      const __m512i v1 = _mm512_add_epi32(_mm512_set1_epi32(e1 + pair * p.pair_step[1]), p.offset[1]);
      const __m512i v2 = _mm512_add_epi32(_mm512_set1_epi32(e2 + pair * p.pair_step[2]), p.offset[2]);
      m = _mm512_mask_cmpge_epi32_mask(m, v0, p.bias[0]);
      m = _mm512_mask_cmpge_epi32_mask(m, v1, p.bias[1]);
      m = _mm512_mask_cmpge_epi32_mask(m, v2, p.bias[2]);
      const __m512 depth = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(p.dw[0], _mm512_cvtepi32_ps(v0)),
                                                       _mm512_mul_ps(p.dw[1], _mm512_cvtepi32_ps(v1))),
                                         _mm512_mul_ps(p.dw[2], _mm512_cvtepi32_ps(v2)));
      float* zp = z + 16 * pair;
      const __m512 old = _mm512_load_ps(zp);
      // Lanes within float32's tie bound (within_depth_tie) are decided exactly, the rest by >.
      const __mmask16 tie = _mm512_mask_cmp_ps_mask(
          ties.exact ? m : 0, _mm512_abs_ps(_mm512_sub_ps(depth, old)),
          _mm512_mul_ps(_mm512_max_ps(depth, old), _mm512_set1_ps(kDepthTieRelative)), _CMP_LE_OQ);
      __mmask16 w = _mm512_mask_cmp_ps_mask(static_cast<__mmask16>(m & ~tie), depth, old, _CMP_GT_OQ);
      if (tie != 0) {
        __mmask16 rest = tie;
        if (ties.groups) {  // ties within one plane group: the id rule (ids < 2^31, so the gather's indices are right)
          const __m512i stored = _mm512_load_si512(id + 16 * pair);
          const __mmask16 drawn = _mm512_mask_cmpneq_epi32_mask(tie, stored, _mm512_set1_epi32(-1));
          const __mmask16 same = same_group_lanes(ties, drawn, [&] {
            const __m512i group = _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), drawn, stored, ties.groups, 4);
            return _mm512_mask_cmpeq_epi32_mask(drawn, group, _mm512_set1_epi32(static_cast<int>(ties.candidate_group)));
          });
          w = static_cast<__mmask16>(w | _mm512_mask_cmplt_epu32_mask(same, p.ids, stored));
          r.exact_ties += static_cast<std::uint64_t>(__builtin_popcount(same));
          rest = static_cast<__mmask16>(tie & ~same);
        }
        if (rest != 0) {
          alignas(64) float depth_lanes[16];
          _mm512_store_ps(depth_lanes, depth);
          w = static_cast<__mmask16>(w | decide_ties(rest, depth_lanes, z, id, 16 * pair, p.id, ties, r));
        }
      }
      _mm512_mask_store_ps(zp, w, depth);
      _mm512_mask_store_epi32(id + 16 * pair, w, p.ids);
      r.tested += static_cast<std::uint32_t>(__builtin_popcount(m));
      r.written += static_cast<std::uint32_t>(__builtin_popcount(w));
      r.written_mask |= std::uint64_t{w} << (16 * pair);
    }
    return r;
  }
};

// Tiers 53 and 64: 8 int64 lanes, one block row per vector.
struct Lanes64 {
  struct Prepared {
    __m512i offset[3];  // a * step * column
    std::int64_t row_step[3];
    __m256 dw[3];
    __m512i bias[3];
    __m256i ids;
    std::uint32_t id;
  };

  static Prepared prepare(const Edges& t, std::int64_t step) {
    Prepared p;
    const __m512i column = _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0);
    for (int i = 0; i < 3; ++i) {
      p.offset[i] = _mm512_mullo_epi64(_mm512_set1_epi64(t.a[i] * step), column);
      p.row_step[i] = t.b[i] * step;
      p.dw[i] = _mm256_set1_ps(t.dw[i]);
      p.bias[i] = _mm512_set1_epi64((t.bias >> i) & 1);
    }
    p.ids = _mm256_set1_epi32(static_cast<int>(t.id));
    p.id = t.id;
    return p;
  }

  static BlockResult raster(const Prepared& p, const std::int64_t e[3], std::uint64_t lanes, int r0, int r1, float* z,
                            std::uint32_t* id, const TieContext& ties) {
    BlockResult r;
    for (int row = r0; row <= r1; ++row) {
      __mmask8 m = static_cast<__mmask8>(lanes >> (8 * row));
      const __m512i v0 = _mm512_add_epi64(_mm512_set1_epi64(e[0] + row * p.row_step[0]), p.offset[0]);
      const __m512i v1 = _mm512_add_epi64(_mm512_set1_epi64(e[1] + row * p.row_step[1]), p.offset[1]);
      const __m512i v2 = _mm512_add_epi64(_mm512_set1_epi64(e[2] + row * p.row_step[2]), p.offset[2]);
      m = _mm512_mask_cmpge_epi64_mask(m, v0, p.bias[0]);
      m = _mm512_mask_cmpge_epi64_mask(m, v1, p.bias[1]);
      m = _mm512_mask_cmpge_epi64_mask(m, v2, p.bias[2]);
      // Tiers 53 and 64 are large triangles: a row is mostly all in or all out (a needle misses
      // nearly every row of the blocks it crosses), so the branch predicts and skips the depth.
      if (m == 0) continue;
      const __m256 depth = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(p.dw[0], _mm512_cvtepi64_ps(v0)),
                                                       _mm256_mul_ps(p.dw[1], _mm512_cvtepi64_ps(v1))),
                                         _mm256_mul_ps(p.dw[2], _mm512_cvtepi64_ps(v2)));
      float* zp = z + 8 * row;
      const __m256 old = _mm256_load_ps(zp);
      const __mmask8 tie = _mm256_mask_cmp_ps_mask(
          ties.exact ? m : 0, _mm256_andnot_ps(_mm256_set1_ps(-0.0f), _mm256_sub_ps(depth, old)),
          _mm256_mul_ps(_mm256_max_ps(depth, old), _mm256_set1_ps(kDepthTieRelative)), _CMP_LE_OQ);
      __mmask8 w = _mm256_mask_cmp_ps_mask(static_cast<__mmask8>(m & ~tie), depth, old, _CMP_GT_OQ);
      if (tie != 0) {
        __mmask8 rest = tie;
        if (ties.groups) {  // ties within one plane group: the id rule
          const __m256i stored = _mm256_load_si256(reinterpret_cast<const __m256i*>(id + 8 * row));
          const __mmask8 drawn = _mm256_mask_cmpneq_epi32_mask(tie, stored, _mm256_set1_epi32(-1));
          const __mmask8 same = same_group_lanes(ties, drawn, [&] {
            const __m256i group = _mm256_mmask_i32gather_epi32(_mm256_setzero_si256(), drawn, stored, ties.groups, 4);
            return _mm256_mask_cmpeq_epi32_mask(drawn, group, _mm256_set1_epi32(static_cast<int>(ties.candidate_group)));
          });
          w = static_cast<__mmask8>(w | _mm256_mask_cmplt_epu32_mask(same, p.ids, stored));
          r.exact_ties += static_cast<std::uint64_t>(__builtin_popcount(same));
          rest = static_cast<__mmask8>(tie & ~same);
        }
        if (rest != 0) {
          alignas(32) float depth_lanes[8];
          _mm256_store_ps(depth_lanes, depth);
          w = static_cast<__mmask8>(w | decide_ties(rest, depth_lanes, z, id, 8 * row, p.id, ties, r));
        }
      }
      _mm256_mask_store_ps(zp, w, depth);
      _mm256_mask_store_epi32(id + 8 * row, w, p.ids);
      r.tested += static_cast<std::uint32_t>(__builtin_popcount(m));
      r.written += static_cast<std::uint32_t>(__builtin_popcount(w));
      r.written_mask |= std::uint64_t{w} << (8 * row);
    }
    return r;
  }
};

struct Avx512Kernels {
  using Tier32 = Lanes32;
  using Tier53 = Lanes64;
  using Tier64 = Lanes64;

  // thin_rows_scalar eight rows at a time (the same operations lane by lane).
  static std::uint64_t thin_rows(const ThinEdges& t, int k_first, int k_last, int rx0, int rx1) {
    std::uint64_t rows = 0;
    for (int k = k_first; k <= k_last; k += 8) {
      const __m512d row = _mm512_add_pd(_mm512_set1_pd(k), _mm512_setr_pd(0, 1, 2, 3, 4, 5, 6, 7));
      __m512d lo = _mm512_set1_pd(rx0), hi = _mm512_set1_pd(rx1);
      for (int i = 0; i < 3; ++i) {
        const __m512d x = _mm512_add_pd(_mm512_set1_pd(t.x0[i]), _mm512_mul_pd(_mm512_set1_pd(t.slope[i]), row));
        if (t.lower[i])
          lo = _mm512_max_pd(lo, _mm512_roundscale_pd(_mm512_sub_pd(x, _mm512_set1_pd(t.slack[i])), _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC));
        else
          hi = _mm512_min_pd(hi, _mm512_roundscale_pd(_mm512_add_pd(x, _mm512_set1_pd(t.slack[i])), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
      }
      rows |= std::uint64_t{_mm512_cmp_pd_mask(lo, hi, _CMP_LE_OQ)} << k;
    }
    return rows & (~std::uint64_t{0} >> (63 - k_last));
  }

  static void clear_block(float* z, std::uint32_t* id) {
    for (int q = 0; q < 4; ++q) {
      _mm512_store_ps(z + 16 * q, _mm512_setzero_ps());
      _mm512_store_si512(id + 16 * q, _mm512_set1_epi32(-1));
    }
  }

  static float block_min(const float* z, std::uint64_t valid) {
    __m512 m = _mm512_set1_ps(__builtin_inff());
    for (int q = 0; q < 4; ++q)
      m = _mm512_mask_min_ps(m, static_cast<__mmask16>(valid >> (16 * q)), m, _mm512_loadu_ps(z + 16 * q));
    return _mm512_reduce_min_ps(m);
  }

  static void write_tile(const TileJob& job, const TileScratch& s, std::uint64_t ready) {
    const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps(), inf = _mm256_set1_ps(__builtin_inff());
    const __m256 far = _mm256_set1_ps(job.readout.far), range = _mm256_set1_ps(job.readout.range);
    const __m256i no_hit = _mm256_set1_epi32(-1);
    for (int y = job.y0; y < job.y1; ++y) {
      const int ty = y - job.y0;
      const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(job.width);
      for (int x = job.x0; x < job.x1; x += kBlockSize) {
        const int b = (ty / kBlockSize) * kBlocksPerTileSide + (x - job.x0) / kBlockSize;
        const auto columns = static_cast<__mmask8>(job.x1 - x >= 8 ? 0xFF : (1u << (job.x1 - x)) - 1);
        __m256 depth = inf;
        __m256i ids = no_hit;
        if ((ready >> b) & 1) {
          const int p = b * kPixelsPerBlock + (ty % kBlockSize) * kBlockSize;
          const __m256 inv_w = _mm256_load_ps(s.z + p);
          // fixed_point.hpp linear_depth, lane by lane.
          const __m256 linear = job.readout.orthographic
                                    ? _mm256_sub_ps(far, _mm256_mul_ps(_mm256_sub_ps(inv_w, one), range))
                                    : _mm256_div_ps(one, inv_w);
          depth = _mm256_mask_blend_ps(_mm256_cmp_ps_mask(inv_w, zero, _CMP_GT_OQ), inf, linear);
          ids = _mm256_load_si256(reinterpret_cast<const __m256i*>(s.id + p));
        }
        _mm256_mask_storeu_ps(job.depth + row + x, columns, depth);
        _mm256_mask_storeu_epi32(job.id + row + x, columns, ids);
      }
    }
  }
};

void rasterize_tile_avx512(const TileJob& job, TileScratch& scratch, TileCounters& counters) {
  rasterize_tile<Avx512Kernels>(job, scratch, counters);
}

}  // namespace

TileFunction tile_function_avx512() { return &rasterize_tile_avx512; }

}  // namespace sightline::raster::binned
