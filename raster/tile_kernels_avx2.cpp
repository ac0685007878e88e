// The AVX2 tile rasterizer (compiled with -mavx2, chosen at run time). One block row per vector.
//
// Tier 32 (binning.cpp: area2 + R < 2^31): 8 int32 lanes, exact because every edge value in a
// surviving block lies in [-R, area2 + R]; int32 -> float rounds once, as the reference does.
// Tier 53 (area2 + R < 2^53): doubles hold every edge value exactly, so the sums stay exact and
// double -> float rounds once, which equals the reference's int64 -> float. AVX2 has no
// int64 -> float conversion, so tier 64 (edge values beyond 2^53, only for huge triangles at
// high sub-pixel precision) uses the exact scalar kernel.
#include <immintrin.h>

#include "raster/tile_loop_p.hpp"

namespace sightline::raster::binned {
namespace {

// All-ones in lane i when bit i of `bits` is set.
inline __m256i lanes_of(unsigned bits) {
  const __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  return _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(static_cast<int>(bits)), bit), bit);
}

// Depth test and store of one block row: `covered` lanes whose depth beats the buffer, by >
// where float32 can tell and exactly (decide_ties) where the depths are within its tie bound.
inline void depth_test_row(__m256 depth, __m256i covered, __m256i ids, float* z, std::uint32_t* id, int row,
                           const TieContext& ties, BlockResult& r) {
  float* zp = z + 8 * row;
  auto* ip = reinterpret_cast<__m256i*>(id + 8 * row);
  const __m256 old = _mm256_load_ps(zp);
  // within_depth_tie, lane by lane: |depth - old| <= max(depth, old) * 2^-20.
  const __m256 gap = _mm256_andnot_ps(_mm256_set1_ps(-0.0f), _mm256_sub_ps(depth, old));
  const __m256 tie_bound = _mm256_mul_ps(_mm256_max_ps(depth, old), _mm256_set1_ps(kDepthTieRelative));
  const __m256 tie = ties.exact ? _mm256_and_ps(_mm256_castsi256_ps(covered), _mm256_cmp_ps(gap, tie_bound, _CMP_LE_OQ))
                                : _mm256_setzero_ps();
  __m256 w = _mm256_andnot_ps(tie, _mm256_and_ps(_mm256_castsi256_ps(covered), _mm256_cmp_ps(depth, old, _CMP_GT_OQ)));
  if (auto tie_lanes = static_cast<unsigned>(_mm256_movemask_ps(tie)); tie_lanes != 0) {
    const auto candidate = static_cast<std::uint32_t>(_mm256_extract_epi32(ids, 0));
    if (ties.groups) {  // ties within one plane group: the id rule (ids < 2^31, so the gather's indices are right)
      const __m256i stored = _mm256_load_si256(ip);
      const __m256i drawn = _mm256_andnot_si256(_mm256_cmpeq_epi32(stored, _mm256_set1_epi32(-1)), _mm256_castps_si256(tie));
      const __m256i same = same_group_lanes(ties, drawn, [&] {
        const __m256i group = _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), reinterpret_cast<const int*>(ties.groups),
                                                          stored, drawn, 4);
        return _mm256_and_si256(drawn, _mm256_cmpeq_epi32(group, _mm256_set1_epi32(static_cast<int>(ties.candidate_group))));
      });
      const __m256i flip = _mm256_set1_epi32(static_cast<int>(0x80000000u));  // unsigned < as signed <
      const __m256i smaller = _mm256_cmpgt_epi32(_mm256_xor_si256(stored, flip), _mm256_xor_si256(ids, flip));
      w = _mm256_or_ps(w, _mm256_castsi256_ps(_mm256_and_si256(same, smaller)));
      const auto same_lanes = static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(same)));
      r.exact_ties += static_cast<std::uint64_t>(__builtin_popcount(same_lanes));
      tie_lanes &= ~same_lanes;
    }
    if (tie_lanes != 0) {
      alignas(32) float lanes[8];
      _mm256_store_ps(lanes, depth);
      const std::uint32_t won = decide_ties(tie_lanes, lanes, z, id, 8 * row, candidate, ties, r);
      w = _mm256_or_ps(w, _mm256_castsi256_ps(lanes_of(won)));
    }
  }
  const auto written = static_cast<unsigned>(_mm256_movemask_ps(w));
  r.tested += static_cast<std::uint32_t>(__builtin_popcount(static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(covered)))));
  _mm256_store_ps(zp, _mm256_blendv_ps(old, depth, w));
  _mm256_store_si256(ip, _mm256_castps_si256(_mm256_blendv_ps(_mm256_castsi256_ps(_mm256_load_si256(ip)),
                                                              _mm256_castsi256_ps(ids), w)));
  r.written += static_cast<std::uint32_t>(__builtin_popcount(written));
  r.written_mask |= std::uint64_t{written} << (8 * row);
}

inline __m256 depth_of(const __m256 dw[3], __m256 f0, __m256 f1, __m256 f2) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dw[0], f0), _mm256_mul_ps(dw[1], f1)), _mm256_mul_ps(dw[2], f2));
}

// Tier 32: 8 int32 lanes, one block row per vector.
struct Lanes32 {
  struct Prepared {
    __m256i offset[3];          // a * step * column; |a| step, |b| step <= reach / 7 < 2^31
    std::int32_t row_step[3];   // b * step
    __m256 dw[3];
    __m256i below[3];           // bias - 1: E >= bias as E > bias - 1
    __m256i ids;
  };

  static Prepared prepare(const Edges& t, std::int64_t step) {
    Prepared p;
    const __m256i column = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    for (int i = 0; i < 3; ++i) {
      p.offset[i] = _mm256_mullo_epi32(_mm256_set1_epi32(static_cast<std::int32_t>(t.a[i] * step)), column);
      p.row_step[i] = static_cast<std::int32_t>(t.b[i] * step);
      p.dw[i] = _mm256_set1_ps(t.dw[i]);
      p.below[i] = _mm256_set1_epi32(((t.bias >> i) & 1) - 1);
    }
    p.ids = _mm256_set1_epi32(static_cast<int>(t.id));
    return p;
  }

  static BlockResult raster(const Prepared& p, const std::int64_t e[3], std::uint64_t lanes, int r0, int r1, float* z,
                            std::uint32_t* id, const TieContext& ties) {
    BlockResult r;
    // E at the block's first sample: an edge value of the block, so it fits int32 in tier 32.
    const auto e0 = static_cast<std::int32_t>(e[0]), e1 = static_cast<std::int32_t>(e[1]),
               e2 = static_cast<std::int32_t>(e[2]);
    for (int row = r0; row <= r1; ++row) {
      const auto bits = static_cast<unsigned>(lanes >> (8 * row)) & 0xFFu;
      const __m256i v0 = _mm256_add_epi32(_mm256_set1_epi32(e0 + row * p.row_step[0]), p.offset[0]);
      const __m256i v1 = _mm256_add_epi32(_mm256_set1_epi32(e1 + row * p.row_step[1]), p.offset[1]);
      const __m256i v2 = _mm256_add_epi32(_mm256_set1_epi32(e2 + row * p.row_step[2]), p.offset[2]);
      const __m256i covered = _mm256_and_si256(
          _mm256_and_si256(_mm256_cmpgt_epi32(v0, p.below[0]), _mm256_cmpgt_epi32(v1, p.below[1])),
          _mm256_and_si256(_mm256_cmpgt_epi32(v2, p.below[2]), lanes_of(bits)));
      const __m256 depth = depth_of(p.dw, _mm256_cvtepi32_ps(v0), _mm256_cvtepi32_ps(v1), _mm256_cvtepi32_ps(v2));
      depth_test_row(depth, covered, p.ids, z, id, row, ties, r);
    }
    return r;
  }
};

// Tier 53: doubles hold every edge value exactly; two vectors of 4 per block row.
struct Lanes53 {
  struct Prepared {
    __m256d offset[3][2];       // a * step * column, columns 0-3 and 4-7: exact (|a| step < 2^47)
    std::int64_t row_step[3];   // b * step
    __m256 dw[3];
    __m256d bias[3];
    __m256i ids;
  };

  static Prepared prepare(const Edges& t, std::int64_t step) {
    Prepared p;
    for (int i = 0; i < 3; ++i) {
      const auto a_step = static_cast<double>(t.a[i] * step);
      p.offset[i][0] = _mm256_mul_pd(_mm256_set1_pd(a_step), _mm256_setr_pd(0, 1, 2, 3));
      p.offset[i][1] = _mm256_mul_pd(_mm256_set1_pd(a_step), _mm256_setr_pd(4, 5, 6, 7));
      p.row_step[i] = t.b[i] * step;
      p.dw[i] = _mm256_set1_ps(t.dw[i]);
      p.bias[i] = _mm256_set1_pd((t.bias >> i) & 1);
    }
    p.ids = _mm256_set1_epi32(static_cast<int>(t.id));
    return p;
  }

  static BlockResult raster(const Prepared& p, const std::int64_t e[3], std::uint64_t lanes, int r0, int r1, float* z,
                            std::uint32_t* id, const TieContext& ties) {
    BlockResult r;
    for (int row = r0; row <= r1; ++row) {
      unsigned inside = static_cast<unsigned>(lanes >> (8 * row)) & 0xFFu;
      __m256d lo[3], hi[3];
      for (int i = 0; i < 3; ++i) {
        // An edge value in the block: |.| < 2^53, so the conversion and the sums are exact.
        const __m256d base = _mm256_set1_pd(static_cast<double>(e[i] + row * p.row_step[i]));
        lo[i] = _mm256_add_pd(base, p.offset[i][0]);
        hi[i] = _mm256_add_pd(base, p.offset[i][1]);
        inside &= static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(lo[i], p.bias[i], _CMP_GE_OQ))) |
                  static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(hi[i], p.bias[i], _CMP_GE_OQ))) << 4;
      }
      // Tier 53 holds large triangles: a row is mostly all in or all out (a needle misses nearly
      // every row of the blocks it crosses), so the branch predicts and skips the depth.
      if (inside == 0) continue;
      __m256 f[3];
      for (int i = 0; i < 3; ++i) f[i] = _mm256_set_m128(_mm256_cvtpd_ps(hi[i]), _mm256_cvtpd_ps(lo[i]));
      depth_test_row(depth_of(p.dw, f[0], f[1], f[2]), lanes_of(inside), p.ids, z, id, row, ties, r);
    }
    return r;
  }
};

struct Avx2Kernels {
  using Tier32 = Lanes32;
  using Tier53 = Lanes53;
  using Tier64 = ScalarTier;  // AVX2 has no int64 -> float: the exact scalar kernel

  // thin_rows_scalar four rows at a time (the same operations lane by lane).
  static std::uint64_t thin_rows(const ThinEdges& t, int k_first, int k_last, int rx0, int rx1) {
    std::uint64_t rows = 0;
    for (int k = k_first; k <= k_last; k += 4) {
      const __m256d row = _mm256_add_pd(_mm256_set1_pd(k), _mm256_setr_pd(0, 1, 2, 3));
      __m256d lo = _mm256_set1_pd(rx0), hi = _mm256_set1_pd(rx1);
      for (int i = 0; i < 3; ++i) {
        const __m256d x = _mm256_add_pd(_mm256_set1_pd(t.x0[i]), _mm256_mul_pd(_mm256_set1_pd(t.slope[i]), row));
        if (t.lower[i])
          lo = _mm256_max_pd(lo, _mm256_round_pd(_mm256_sub_pd(x, _mm256_set1_pd(t.slack[i])), _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC));
        else
          hi = _mm256_min_pd(hi, _mm256_round_pd(_mm256_add_pd(x, _mm256_set1_pd(t.slack[i])), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
      }
      rows |= std::uint64_t(_mm256_movemask_pd(_mm256_cmp_pd(lo, hi, _CMP_LE_OQ))) << k;
    }
    return rows & (~std::uint64_t{0} >> (63 - k_last));
  }

  static void clear_block(float* z, std::uint32_t* id) {
    for (int q = 0; q < 8; ++q) {
      _mm256_store_ps(z + 8 * q, _mm256_setzero_ps());
      _mm256_store_si256(reinterpret_cast<__m256i*>(id + 8 * q), _mm256_set1_epi32(-1));
    }
  }

  static float block_min(const float* z, std::uint64_t valid) {
    const __m256 inf = _mm256_set1_ps(__builtin_inff());
    __m256 m = inf;
    for (int q = 0; q < 8; ++q) {
      const __m256 v = _mm256_loadu_ps(z + 8 * q);
      m = _mm256_min_ps(m, _mm256_blendv_ps(inf, v, _mm256_castsi256_ps(lanes_of(static_cast<unsigned>(valid >> (8 * q)) & 0xFFu))));
    }
    __m128 h = _mm_min_ps(_mm256_castps256_ps128(m), _mm256_extractf128_ps(m, 1));
    h = _mm_min_ps(h, _mm_movehl_ps(h, h));
    h = _mm_min_ss(h, _mm_shuffle_ps(h, h, 1));
    return _mm_cvtss_f32(h);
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
        __m256 depth = inf;
        __m256i ids = no_hit;
        if ((ready >> b) & 1) {
          const int p = b * kPixelsPerBlock + (ty % kBlockSize) * kBlockSize;
          const __m256 inv_w = _mm256_load_ps(s.z + p);
          // fixed_point.hpp linear_depth, lane by lane.
          const __m256 linear = job.readout.orthographic
                                    ? _mm256_sub_ps(far, _mm256_mul_ps(_mm256_sub_ps(inv_w, one), range))
                                    : _mm256_div_ps(one, inv_w);
          depth = _mm256_blendv_ps(inf, linear, _mm256_cmp_ps(inv_w, zero, _CMP_GT_OQ));
          ids = _mm256_load_si256(reinterpret_cast<const __m256i*>(s.id + p));
        }
        if (job.x1 - x >= 8) {
          _mm256_storeu_ps(job.depth + row + x, depth);
          _mm256_storeu_si256(reinterpret_cast<__m256i*>(job.id + row + x), ids);
        } else {
          const __m256i columns = lanes_of((1u << (job.x1 - x)) - 1);
          _mm256_maskstore_ps(job.depth + row + x, columns, depth);
          _mm256_maskstore_epi32(reinterpret_cast<int*>(job.id + row + x), columns, ids);
        }
      }
    }
  }
};

void rasterize_tile_avx2(const TileJob& job, TileScratch& scratch, TileCounters& counters) {
  rasterize_tile<Avx2Kernels>(job, scratch, counters);
}

}  // namespace

TileFunction tile_function_avx2() { return &rasterize_tile_avx2; }

}  // namespace sightline::raster::binned
