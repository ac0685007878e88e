// The tile loop every instruction set shares: for each triangle binned to a tile, in drawing
// order, visit the 8x8 blocks its pixel bounds overlap, reject blocks wholly outside an edge or
// behind everything already drawn there (coarse depth), and hand the rest to the kernel K.
// Hierarchy: tile (binning skipped the tiles a triangle misses) -> block -> pixel.
//
// Included only by tile_kernels_*.cpp. Everything is in an anonymous namespace, so each of those
// translation units gets its own copy, compiled with its own instruction-set flags.
//
// Kernel interface (K): for each tier T of K::Tier32, K::Tier53, K::Tier64 (binned::Tier: which
// lanes hold the triangle's edge values exactly)
//   T::Prepared T::prepare(t, step)   per-triangle constants, made once per (triangle, tile)
//   T::raster(prepared, e, lanes, r0, r1, z, id, ties) -> BlockResult: depth-test the pixels of
//       one block whose bit is set in `lanes` (bit 8 * row + column), all in rows r0..r1; e[i] = E_i
//       at the block's first sample; lanes within float32's tie bound go to decide_ties

//   K::clear_block(z, id)
//   K::block_min(z, valid)            min of z over the pixels set in `valid`
//   K::write_tile(job, scratch, ready)  linear depth and id of the tile into the frame
//   K::thin_rows(edges, k_first, k_last, rx0, rx1)  thin_rows_scalar's rows, as it computes them
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "raster/binned_edges_p.hpp"
#include "raster/binned_triangle_p.hpp"
#include "raster/depth_tie.hpp"
#include "raster/row_span.hpp"

namespace sightline::raster::binned {
namespace {

struct BlockResult {
  std::uint32_t tested = 0, written = 0;
  std::uint64_t written_mask = 0;
  std::uint64_t exact_ties = 0;  // depth tests decided exactly (raster/depth_tie.hpp)
};

// Where a block lies in the frame, for the exact decision of depth ties.
struct TieContext {
  const DepthTieResolver* resolver = nullptr;
  int x = 0, y = 0;  // frame pixel of the block's first sample
  // The scene's plane groups (DepthTieResolver::group_table), or null: the vector kernels give a
  // tie within one group to the id rule themselves, as candidate_wins would, and count it.
  const std::uint32_t* groups = nullptr;
  // With groups: the candidate's group, and what the block's record (TileScratch::block_group)
  // says of the stored triangles' groups, so the kernels look them up only in mixed blocks.
  bool exact = true;  // false (a benchmark's switch): no tie lanes at all, float32's > decides everywhere
  std::uint32_t candidate_group = 0;
  enum class Stored : std::uint8_t { look_up, all_in_group, none_in_group } stored = Stored::look_up;
};

// Of the tie lanes whose stored sample holds a triangle (`drawn`), those whose stored triangle is
// in the candidate's plane group: all or none of them as the block's record says, or in a mixed
// block what `look_up` (the kernel's gather of the stored ids' groups) finds. Every kernel's mask
// type (a bit mask, or a vector of all-ones lanes; Mask{} is no lane).
template <class Mask, class LookUp>
Mask same_group_lanes(const TieContext& ties, Mask drawn, LookUp&& look_up) {
  switch (ties.stored) {
    case TieContext::Stored::all_in_group: return drawn;
    case TieContext::Stored::look_up: return look_up();
    case TieContext::Stored::none_in_group: break;
  }
  return Mask{};
}

// The reference's depth test (depth_test_wins) for the lanes set in `tie`, one sample at a time:
// lane l is block pixel first_p + l, depth[l] its candidate depth. Returns the lanes it wins.
// Only lanes whose depth is within the tie bound of the stored one come here (rare), so the
// vector kernels keep their plain > for the rest, which equals depth_test_wins there.
inline std::uint32_t decide_ties(std::uint32_t tie, const float* depth, const float* z, const std::uint32_t* id,
                                 int first_p, std::uint32_t candidate, const TieContext& c, BlockResult& r) {
  std::uint32_t won = 0;
  for (; tie != 0; tie &= tie - 1) {
    const int l = __builtin_ctz(tie), p = first_p + l;
    if (depth_test_wins(depth[l], z[p], candidate, id[p], c.x + p % kBlockSize, c.y + p / kBlockSize, *c.resolver,
                        &r.exact_ties))
      won |= 1u << l;
  }
  return won;
}

inline constexpr std::uint32_t kNoHitId = 0xFFFFFFFFu;  // sightline::kNoHit (mesh/scene.hpp)
inline constexpr std::size_t kPrefetchAhead = 16;       // slots
inline constexpr int kSmallBlocks = 4;                  // triangles over more blocks get the finer tests

inline std::int64_t min_i64(std::int64_t a, std::int64_t b) { return a < b ? a : b; }
inline std::int64_t max_i64(std::int64_t a, std::int64_t b) { return a > b ? a : b; }
inline int min_int(int a, int b) { return a < b ? a : b; }
inline int max_int(int a, int b) { return a > b ? a : b; }

// Bit 8 * row + column for the pixels [c0, c1] x [r0, r1] of a block (0 <= c0 <= c1 <= 7, rows alike).
inline std::uint64_t rect_mask(int c0, int c1, int r0, int r1) {
  const std::uint64_t row = (0xFFu >> (7 - c1)) & (0xFFu << c0);
  const std::uint64_t rows = (~std::uint64_t{0} >> (8 * (7 - r1))) & (~std::uint64_t{0} << (8 * r0));
  return row * 0x0101010101010101ull & rows;
}

// Trivial reject of a rectangle of samples, and its coarse depth bound. e[i] is E_i at the
// rectangle's first sample, dx and dy its extent in fixed units. Returns false when no sample can
// be covered: some edge is below its bias everywhere, or above area2 everywhere (the three edge
// functions sum to area2, so then another one is negative). Otherwise *bound is an upper bound
// of every depth a kernel can compute at a covered sample of the rectangle.
inline bool classify_rect(const Edges& t, const std::int64_t e[3], std::int64_t dx, std::int64_t dy, double* bound) {
  double z = 0.0;
  for (int i = 0; i < 3; ++i) {
    const std::int64_t ex = t.a[i] * dx, ey = t.b[i] * dy;  // |.| <= 2^30 * 2^22
    const std::int64_t lo = e[i] + min_i64(ex, 0) + min_i64(ey, 0);
    const std::int64_t hi = e[i] + max_i64(ex, 0) + max_i64(ey, 0);
    if (hi < ((t.bias >> i) & 1) || lo > t.area2) return false;
    // A covered sample has bias_i <= E_i <= min(hi, area2), and dw_i >= 0.
    z += static_cast<double>(t.dw[i]) * static_cast<double>(min_i64(hi, t.area2));
  }
  // z is within 2^-50 of sum dw_i * max E_i (non-negative terms, 8 roundings); a kernel's float
  // result is within (1 + 2^-24)^4 of the exact sum dw_i * E_i, plus 2^-148 for subnormals.
  const double margin_bound = z * (1.0 + 0x1p-18) + 0x1p-125;
  const double triangle_bound = t.z_bound;
  *bound = margin_bound < triangle_bound ? margin_bound : triangle_bound;
  return true;
}

// The exact per-pixel kernel: the reference's arithmetic on one block (every tier).
struct ScalarTier {
  struct Prepared {
    const Edges* t;
    std::int64_t step;
  };
  static Prepared prepare(const Edges& t, std::int64_t step) { return {&t, step}; }
  static BlockResult raster(const Prepared& prepared, const std::int64_t e[3], std::uint64_t lanes, int r0, int r1,
                            float* z, std::uint32_t* id, const TieContext& ties) {
    const Edges& t = *prepared.t;
    const std::int64_t step = prepared.step;
    BlockResult result;
    const std::int64_t bias0 = t.bias & 1, bias1 = (t.bias >> 1) & 1, bias2 = (t.bias >> 2) & 1;
    for (int row = r0; row <= r1; ++row) {
      const unsigned row_lanes = static_cast<unsigned>(lanes >> (kBlockSize * row)) & 0xFFu;
      if (row_lanes == 0) continue;
      const std::int64_t w0 = e[0] + t.b[0] * step * row, w1 = e[1] + t.b[1] * step * row,
                         w2 = e[2] + t.b[2] * step * row;
      for (int column = 0; column < kBlockSize; ++column) {
        if (!((row_lanes >> column) & 1u)) continue;
        const std::int64_t e0 = w0 + t.a[0] * step * column, e1 = w1 + t.a[1] * step * column,
                           e2 = w2 + t.a[2] * step * column;
        if (e0 < bias0 || e1 < bias1 || e2 < bias2) continue;
        ++result.tested;
        const float depth = (t.dw[0] * static_cast<float>(e0) + t.dw[1] * static_cast<float>(e1)) +
                            t.dw[2] * static_cast<float>(e2);
        const int p = kBlockSize * row + column;
        if (depth_test_wins(depth, z[p], t.id, id[p], ties.x + column, ties.y + row, *ties.resolver, &result.exact_ties)) {
          z[p] = depth;
          id[p] = t.id;
          ++result.written;
          result.written_mask |= std::uint64_t{1} << p;
        }
      }
    }
    return result;
  }
};

// What became of a triangle in this tile: drawn (some block rasterized), hidden (some block or
// the whole tile rejected by the coarse depth test). A triangle over several tiles (a reference
// slot) records it in its record's flags: its tiles run on several threads, which only ever
// store 1, and a relaxed atomic store is a plain move on x86.
struct Fate {
  std::uint8_t* record_flags = nullptr;
  std::uint8_t seen = 0;
  void mark(std::uint8_t what) {
    if ((seen & what) != 0) return;
    seen = static_cast<std::uint8_t>(seen | what);
    if (record_flags) __atomic_store_n(&record_flags[what == kDrawn ? 0 : 1], std::uint8_t{1}, __ATOMIC_RELAXED);
  }
};

// Sets valid masks and an empty coarse depth for a tile of tw x th pixels.
inline void begin_tile(int tw, int th, TileScratch& s) {
  for (int b = 0; b < kBlocksPerTile; ++b) {
    const int columns = min_int(max_int(tw - (b % kBlocksPerTileSide) * kBlockSize, 0), kBlockSize);
    const int rows = min_int(max_int(th - (b / kBlocksPerTileSide) * kBlockSize, 0), kBlockSize);
    const bool inside = columns > 0 && rows > 0;
    s.block_valid[b] = inside ? rect_mask(0, columns - 1, 0, rows - 1) : 0;
    s.block_min[b] = inside ? 0.0f : __builtin_inff();  // outside blocks never hold anything back
    s.block_written[b] = 0;
    s.block_group[b] = kNoGroupYet;
  }
}

// State of one tile while its triangles are drawn.
struct TileState {
  std::uint64_t ready = 0;      // blocks cleared and drawn into
  float tile_min = 0.0f;        // min of block_min: nothing nearer is hidden anywhere in the tile
  bool tile_min_stale = false;
  TileCounters n;
};

// The block's group record after a triangle of group `group` has written into it.
inline std::uint32_t merged_group(std::uint32_t record, std::uint32_t group) {
  return record == kNoGroupYet || record == group ? group : kMixedGroups;
}

// Depth-tests one block of triangle `candidate` (the pixels set in `lanes`, in rows r0..r1) and
// keeps the coarse depth and the block's group record up to date.
template <class K, class T>
inline void raster_block(const TileJob& job, const typename T::Prepared& prepared, std::uint32_t candidate,
                         const std::int64_t e_block[3], std::uint64_t lanes, int r0, int r1, int b, TileScratch& s,
                         TileState& state) {
  if (!((state.ready >> b) & 1)) {
    K::clear_block(s.z + b * kPixelsPerBlock, s.id + b * kPixelsPerBlock);
    state.ready |= std::uint64_t{1} << b;
  }
  ++state.n.blocks_rasterized;
  TieContext ties{job.ties, job.x0 + (b % kBlocksPerTileSide) * kBlockSize, job.y0 + (b / kBlocksPerTileSide) * kBlockSize,
                  job.ties->group_table(), job.ties->exact()};
  if (ties.groups) {
    ties.candidate_group = ties.groups[candidate];
    const std::uint32_t record = s.block_group[b];
    ties.stored = record == ties.candidate_group ? TieContext::Stored::all_in_group
                  : record == kMixedGroups       ? TieContext::Stored::look_up
                                                 : TieContext::Stored::none_in_group;
  }
  const BlockResult r =
      T::raster(prepared, e_block, lanes, r0, r1, s.z + b * kPixelsPerBlock, s.id + b * kPixelsPerBlock, ties);
  state.n.pixels_tested += r.tested;
  state.n.exact_depth_ties += r.exact_ties;
  state.n.pixels_written += r.written;
  if (r.written == 0) return;
  if (ties.groups) s.block_group[b] = merged_group(s.block_group[b], ties.candidate_group);
  // Depths only grow, so a stale block_min stays a valid lower bound; refresh it once the block
  // is full (before that it is 0).
  s.block_written[b] |= r.written_mask;
  if ((s.block_written[b] & s.block_valid[b]) == s.block_valid[b]) {
    s.block_min[b] = K::block_min(s.z + b * kPixelsPerBlock, s.block_valid[b]);
    state.tile_min_stale = true;
  }
}

// Depth-tests one covered sample, tile pixel (x, y), of triangle `id` at `depth`, as a kernel's
// lane would, and keeps the coarse depth up to date.
template <class K>
inline void depth_test_sample(const TileJob& job, int x, int y, float depth, std::uint32_t id, TileScratch& s,
                              TileState& state) {
  const int b = (y / kBlockSize) * kBlocksPerTileSide + x / kBlockSize, p = (y % kBlockSize) * kBlockSize + x % kBlockSize;
  if (!((state.ready >> b) & 1)) {
    K::clear_block(s.z + b * kPixelsPerBlock, s.id + b * kPixelsPerBlock);
    state.ready |= std::uint64_t{1} << b;
  }
  ++state.n.pixels_tested;
  float& z = s.z[b * kPixelsPerBlock + p];
  std::uint32_t& stored = s.id[b * kPixelsPerBlock + p];
  if (!depth_test_wins(depth, z, id, stored, job.x0 + x, job.y0 + y, *job.ties, &state.n.exact_depth_ties)) return;
  z = depth;
  stored = id;
  ++state.n.pixels_written;
  if (const std::uint32_t* groups = job.ties->group_table()) s.block_group[b] = merged_group(s.block_group[b], groups[id]);
  s.block_written[b] |= std::uint64_t{1} << p;
  if ((s.block_written[b] & s.block_valid[b]) == s.block_valid[b]) {
    s.block_min[b] = K::block_min(s.z + b * kPixelsPerBlock, s.block_valid[b]);
    state.tile_min_stale = true;
  }
}

// A point record (binned_triangle_p.hpp): depth-test its covered samples inside the tile.
template <class K>
void draw_points(const TileJob& job, const Triangle& record, Fate& fate, TileScratch& s, TileState& state) {
  const int x0 = (record.min_x_tier & kMinXMask) - job.x0, y0 = record.min_y - job.y0;
  const auto covered = static_cast<std::uint32_t>(record.head[4]);
  for (int k = 0; k < 4; ++k) {
    const int x = x0 + k % 2, y = y0 + k / 2;
    if (!((covered >> k) & 1) || x < 0 || y < 0 || x >= job.x1 - job.x0 || y >= job.y1 - job.y0) continue;
    fate.mark(kDrawn);
    float depth;
    __builtin_memcpy(&depth, &record.head[k], sizeof depth);
    ++state.n.point_samples;
    depth_test_sample<K>(job, x, y, depth, record.id, s, state);
  }
}

// Narrows [*bx0, *bx1] to the blocks of a block row (tile pixel rows y0..y1) where every edge may
// reach its bias: block bx (columns 8 bx .. 8 bx + 7) is left out only when some edge i has
// E_i < bias_i at all of its samples, that is when max over the block of E_i = E_i(row where b_i y
// is largest, column where a_i x is largest) is below it. Worked in doubles (|E| < 2^62: an error
// far below one pixel) and widened by a block on each side, so the span only ever holds more
// blocks than the exact one; classify_rect still decides each block in it.
inline void block_row_span(const Edges& t, const std::int64_t e0[3], std::int64_t step, int y0, int y1, int* bx0, int* bx1) {
  constexpr double kLimit = 1 << 20;  // beyond any tile: keeps the casts defined
  double lo = *bx0, hi = *bx1;
  for (int i = 0; i < 3; ++i) {
    if (t.a[i] == 0) continue;  // constant along the row: classify_rect decides
    const double b_step = static_cast<double>(t.b[i]) * static_cast<double>(step);
    const double base = static_cast<double>(e0[i]) + b_step * (t.b[i] > 0 ? y1 : y0);
    const double need = static_cast<double>((t.bias >> i) & 1) - base;  // a_i step x must reach this
    const double x = need / (static_cast<double>(t.a[i]) * static_cast<double>(step));
    if (t.a[i] > 0) {
      lo = std::max(lo, std::floor(std::max(std::min((x - (kBlockSize - 1)) / kBlockSize, kLimit), -kLimit)) - 1.0);
    } else {
      hi = std::min(hi, std::floor(std::max(std::min(x / kBlockSize, kLimit), -kLimit)) + 1.0);
    }
  }
  *bx0 = static_cast<int>(lo);
  *bx1 = static_cast<int>(hi);
}

// The tile-level tests of a triangle over several blocks: false when its bounds in the tile,
// [rx0, rx1] x [ry0, ry1], hold no sample it covers or when everything drawn there is nearer
// than it can be. e0[i] is E_i at tile pixel (0, 0).
template <class K>
bool passes_tile_tests(Fate& fate, const Edges& t, const std::int64_t e0[3], std::int64_t step, int rx0, int rx1,
                       int ry0, int ry1, TileScratch& s, TileState& state) {
  if (state.tile_min_stale) {
    state.tile_min = K::block_min(s.block_min, ~std::uint64_t{0});
    state.tile_min_stale = false;
  }
  std::int64_t e_rect[3];
  for (int i = 0; i < 3; ++i) e_rect[i] = e0[i] + t.a[i] * step * rx0 + t.b[i] * step * ry0;
  double rect_bound = 0.0;
  if (!classify_rect(t, e_rect, step * (rx1 - rx0), step * (ry1 - ry0), &rect_bound)) {
    ++state.n.tile_edge_rejected;
    return false;
  }
  if (rect_bound * kCoarseTieMargin <= static_cast<double>(state.tile_min)) {  // margin: ties are decided exactly
    ++state.n.tile_depth_rejected;
    fate.mark(kHidden);
    return false;
  }
  return true;
}

// At most a pixel across (twice its area at most its longest edge's extent along x or y, in
// pixels): a needle or a sliver. Crossing a tile it passes through blocks where it covers few
// samples or none, so it is drawn row by row instead.
inline bool is_thin(const Edges& t, std::int64_t step) {
  std::int64_t extent = 0;
  for (int i = 0; i < 3; ++i) extent = max_i64(extent, max_i64(t.a[i] < 0 ? -t.a[i] : t.a[i], t.b[i] < 0 ? -t.b[i] : t.b[i]));
  return t.area2 <= extent * step;  // area2 / extent: the height over that edge, in fixed units
}

// A thin triangle in one tile, row by row: edge i bounds the columns x of tile row ry0 + k by
// x0[i] + slope[i] k, from below where lower[i] (else from above), give or take slack[i]. The
// kernels' thin_rows and thin_row_columns below do the same arithmetic, so they agree on every
// row; either one only ever holds more columns than the exact ones.
struct ThinEdges {
  double x0[3], slope[3], slack[3];
  bool lower[3];
};

// The columns [*lo, *hi] of row k that may hold covered samples (none when *lo > *hi).
inline void thin_row_columns(const ThinEdges& t, int k, int rx0, int rx1, double* lo, double* hi) {
  double l = rx0, h = rx1;
  for (int i = 0; i < 3; ++i) {
    const double x = t.x0[i] + t.slope[i] * k;
    if (t.lower[i])
      l = std::max(l, std::ceil(x - t.slack[i]));
    else
      h = std::min(h, std::floor(x + t.slack[i]));
  }
  *lo = l;
  *hi = h;
}

// Bit k set for each row k in [k_first, k_last] (<= 63) where thin_row_columns finds columns.
inline std::uint64_t thin_rows_scalar(const ThinEdges& t, int k_first, int k_last, int rx0, int rx1) {
  std::uint64_t rows = 0;
  for (int k = k_first; k <= k_last; ++k) {
    double lo, hi;
    thin_row_columns(t, k, rx0, rx1, &lo, &hi);
    if (lo <= hi) rows |= std::uint64_t{1} << k;
  }
  return rows;
}

// A thin triangle over several blocks, row by row: in each tile row only the columns between its
// edges are tested (K::thin_rows finds the rows that have any, several rows at a time). Those
// columns are bounded in doubles, with a slack that leaves no covered sample out, and each is then
// decided on the integer edge values, with the kernels' float depth, so the frame is the same bit
// for bit.
template <class K>
void raster_thin(const TileJob& job, Fate& fate, const Edges& t, const std::int64_t e0[3], int rx0, int rx1, int ry0,
                 int ry1, TileScratch& s, TileState& state) {
  const std::int64_t step = std::int64_t{1} << job.subpixel_bits;
  if (!passes_tile_tests<K>(fate, t, e0, step, rx0, rx1, ry0, ry1, s, state)) return;
  fate.mark(kDrawn);
  std::int64_t across[3], down[3], bias[3], first_e[3];
  // Edge i holds in row ry0 + k where across_i x >= need_i - down_i k, need_i = bias_i - E_i(0, ry0):
  // x >= (need_i - down_i k) / across_i when across_i > 0 (a lower bound), x <= it when across_i < 0.
  ThinEdges edges;
  int k_first = 0, k_last = ry1 - ry0;
  for (int i = 0; i < 3; ++i) {
    across[i] = t.a[i] * step;
    down[i] = t.b[i] * step;
    bias[i] = (t.bias >> i) & 1;
    first_e[i] = e0[i] + down[i] * ry0;
    const std::int64_t need = bias[i] - first_e[i];
    if (across[i] == 0) {
      // Constant along rows: the rows where it holds, exactly (down_i != 0: no edge is a point),
      // clamped to the tile first so that the casts stay defined.
      if (down[i] > 0)
        k_first = max_int(k_first, static_cast<int>(std::min<std::int64_t>(ceil_div(need, down[i]), k_last + 1)));
      else
        k_last = min_int(k_last, static_cast<int>(std::max<std::int64_t>(floor_div(-need, -down[i]), -1)));
      edges.x0[i] = -1e300;  // a lower bound far below the tile: no bound on x
      edges.slope[i] = edges.slack[i] = 0.0;
      edges.lower[i] = true;
      continue;
    }
    const double inverse = 1.0 / static_cast<double>(across[i]);
    edges.x0[i] = static_cast<double>(need) * inverse;
    edges.slope[i] = -static_cast<double>(down[i]) * inverse;
    edges.lower[i] = across[i] > 0;
    // x0 and slope are within 2^-51 of themselves (three roundings each), x0 + slope k within
    // 2^-53 |x| more, so within 2^-49 (|x0| + 64 |slope|) of the exact bound: 4x under the slack,
    // which is also more than 32 ulps of x, so x -+ slack moves x.
    edges.slack[i] = 0x1p-47 * (std::fabs(edges.x0[i]) + kTileSize * std::fabs(edges.slope[i])) + 0x1p-40;
  }
  if (k_first > k_last) return;
  state.n.thin_rows += static_cast<std::uint64_t>(k_last - k_first + 1);
  constexpr double kLimit = 1 << 20;  // beyond any tile: keeps the casts defined
  for (std::uint64_t rows = K::thin_rows(edges, k_first, k_last, rx0, rx1); rows != 0; rows &= rows - 1) {
    const int k = __builtin_ctzll(rows), y = ry0 + k;
    double lo, hi;
    thin_row_columns(edges, k, rx0, rx1, &lo, &hi);
    for (int x = static_cast<int>(std::min(lo, kLimit)); x <= static_cast<int>(std::max(hi, -kLimit)); ++x) {
      std::int64_t e[3];
      for (int i = 0; i < 3; ++i) e[i] = first_e[i] + down[i] * k + across[i] * x;
      if (e[0] < bias[0] || e[1] < bias[1] || e[2] < bias[2]) continue;
      const float depth = (t.dw[0] * static_cast<float>(e[0]) + t.dw[1] * static_cast<float>(e[1])) +
                          t.dw[2] * static_cast<float>(e[2]);
      depth_test_sample<K>(job, x, y, depth, t.id, s, state);
    }
  }
}

// A triangle whose pixel bounds in the tile span several blocks: tile-level reject, then block
// by block. e0[i] is E_i at tile pixel (0, 0); [rx0, rx1] x [ry0, ry1] its bounds in the tile.
template <class K, class T>
void raster_blocks(const TileJob& job, Fate& fate, const Edges& t, const typename T::Prepared& prepared,
                   const std::int64_t e0[3], int rx0, int rx1, int ry0, int ry1, TileScratch& s, TileState& state) {
  const std::int64_t step = std::int64_t{1} << job.subpixel_bits;
  TileCounters& n = state.n;
  if (!passes_tile_tests<K>(fate, t, e0, step, rx0, rx1, ry0, ry1, s, state)) return;
  const int bx_first = rx0 / kBlockSize, bx_last = rx1 / kBlockSize;
  for (int by = ry0 / kBlockSize; by <= ry1 / kBlockSize; ++by) {
    const int r0 = max_int(ry0 - by * kBlockSize, 0), r1 = min_int(ry1 - by * kBlockSize, kBlockSize - 1);
    // Only the blocks of this row the edges let through are visited (a needle crossing the tile
    // touches one or two of each row); the ones skipped are counted as edge-rejected, which
    // classify_rect below would also have found.
    int bx0 = bx_first, bx1 = bx_last;
    block_row_span(t, e0, step, by * kBlockSize + r0, by * kBlockSize + r1, &bx0, &bx1);
    const int row_blocks = bx_last - bx_first + 1, spanned = bx1 >= bx0 ? bx1 - bx0 + 1 : 0;
    n.blocks_visited += static_cast<std::uint64_t>(row_blocks - spanned);
    n.blocks_edge_rejected += static_cast<std::uint64_t>(row_blocks - spanned);
    for (int bx = bx0; bx <= bx1; ++bx) {
      ++n.blocks_visited;
      const int b = by * kBlocksPerTileSide + bx;
      const int c0 = max_int(rx0 - bx * kBlockSize, 0), c1 = min_int(rx1 - bx * kBlockSize, kBlockSize - 1);
      std::int64_t e_block[3], e_sub[3];
      for (int i = 0; i < 3; ++i) {
        e_block[i] = e0[i] + t.a[i] * step * (bx * kBlockSize) + t.b[i] * step * (by * kBlockSize);
        e_sub[i] = e_block[i] + t.a[i] * step * c0 + t.b[i] * step * r0;
      }
      // Trivial reject, then coarse depth: skip when nothing can beat what the block holds.
      double bound = 0.0;
      if (!classify_rect(t, e_sub, step * (c1 - c0), step * (r1 - r0), &bound)) {
        ++n.blocks_edge_rejected;
        continue;
      }
      if (bound * kCoarseTieMargin <= static_cast<double>(s.block_min[b])) {
        ++n.blocks_depth_rejected;
        fate.mark(kHidden);
        continue;
      }
      fate.mark(kDrawn);
      raster_block<K, T>(job, prepared, t.id, e_block, rect_mask(c0, c1, r0, r1), r0, r1, b, s, state);
    }
  }
}

// One triangle in the tile: [rx0, rx1] x [ry0, ry1] its bounds there, e0[i] = E_i at the tile's
// pixel (0, 0).
template <class K, class T>
void draw_triangle(const TileJob& job, Fate& fate, const Edges& t, const std::int64_t e0[3], int rx0, int rx1, int ry0,
                   int ry1, TileScratch& s, TileState& state) {
  const std::int64_t step = std::int64_t{1} << job.subpixel_bits;
  const int bx0 = rx0 / kBlockSize, bx1 = rx1 / kBlockSize, by0 = ry0 / kBlockSize, by1 = ry1 / kBlockSize;
  const bool small = (bx1 - bx0 + 1) * (by1 - by0 + 1) <= kSmallBlocks;
  if (!small && is_thin(t, step)) {
    raster_thin<K>(job, fate, t, e0, rx0, rx1, ry0, ry1, s, state);
    return;
  }
  const typename T::Prepared prepared = T::prepare(t, step);
  if (!small) {
    raster_blocks<K, T>(job, fate, t, prepared, e0, rx0, rx1, ry0, ry1, s, state);
    return;
  }
  // A small triangle (most of a mesh's): its bounds are the trivial reject, z_bound the coarse
  // depth test, block by block; finer tests would cost more than the kernel.
  std::int64_t across[3], down[3];  // E steps of one block
  for (int i = 0; i < 3; ++i) {
    across[i] = t.a[i] * step * kBlockSize;
    down[i] = t.b[i] * step * kBlockSize;
  }
  for (int by = by0; by <= by1; ++by)
    for (int bx = bx0; bx <= bx1; ++bx) {
      const int b = by * kBlocksPerTileSide + bx;
      ++state.n.blocks_visited;
      if (t.z_bound * kCoarseTieMargin <= s.block_min[b]) {  // floats; the rounded product still leaves > 2^-20
        ++state.n.blocks_depth_rejected;
        fate.mark(kHidden);
        continue;
      }
      fate.mark(kDrawn);
      const std::int64_t e_block[3] = {e0[0] + across[0] * bx + down[0] * by, e0[1] + across[1] * bx + down[1] * by,
                                       e0[2] + across[2] * bx + down[2] * by};
      const int c0 = max_int(rx0 - bx * kBlockSize, 0), c1 = min_int(rx1 - bx * kBlockSize, kBlockSize - 1);
      const int r0 = max_int(ry0 - by * kBlockSize, 0), r1 = min_int(ry1 - by * kBlockSize, kBlockSize - 1);
      raster_block<K, T>(job, prepared, t.id, e_block, rect_mask(c0, c1, r0, r1), r0, r1, b, s, state);
    }
}

template <class K>
void rasterize_tile(const TileJob& job, TileScratch& s, TileCounters& counters) {
  const int tw = job.x1 - job.x0, th = job.y1 - job.y0;
  const std::int64_t step = std::int64_t{1} << job.subpixel_bits;
  begin_tile(tw, th, s);
  TileState state;
  if (job.kept && !job.block_bound) {
    // Resume from an earlier pass: its depths and ids, and the coarse depth they allow.
    const TileContents& kept = *job.kept;
    state.ready = kept.ready;
    for (int b = 0; b < kBlocksPerTile; ++b) {
      if (!((state.ready >> b) & 1)) continue;
      const int first = b * kPixelsPerBlock;
      __builtin_memcpy(s.z + first, kept.z + first, kPixelsPerBlock * sizeof(float));
      __builtin_memcpy(s.id + first, kept.id + first, kPixelsPerBlock * sizeof(std::uint32_t));
      std::uint64_t written = 0;
      for (int p = 0; p < kPixelsPerBlock; ++p) written |= std::uint64_t{kept.id[first + p] != kNoHitId} << p;
      s.block_written[b] = written;
      s.block_group[b] = kMixedGroups;  // not recorded between passes: the kernels look the groups up
      if ((written & s.block_valid[b]) == s.block_valid[b]) s.block_min[b] = K::block_min(s.z + first, s.block_valid[b]);
    }
    state.tile_min_stale = true;
  }
  for (std::size_t k = 0; k < job.slot_count; ++k) {
    // The records of reference slots are scattered over the frame's set-up output: fetch ahead.
    if (k + kPrefetchAhead < job.slot_count) {
      const Triangle& ahead = job.slots[k + kPrefetchAhead];
      if ((ahead.min_x_tier >> kTierShift) == kTierReference) {
        const auto entry = static_cast<std::uint32_t>(ahead.head[0]);
        __builtin_prefetch(&job.chunk_records[entry >> kChunkShift][entry & kLocalMask]);
      }
    }
    const Triangle* record = &job.slots[k];
    Fate fate;
    if ((record->min_x_tier >> kTierShift) == kTierReference) {
      const auto entry = static_cast<std::uint32_t>(record->head[0]);
      record = &job.chunk_records[entry >> kChunkShift][entry & kLocalMask];
      fate.record_flags = &job.chunk_flags[entry >> kChunkShift][2 * (entry & kLocalMask)];
    }
    if (record->z_bound < 0.0f) {
      draw_points<K>(job, *record, fate, s, state);
      continue;
    }
    const Edges t = expand(*record, job.width, job.height, job.subpixel_bits);
    ++state.n.triangles;
    // The triangle's pixel bounds in tile coordinates (binning made them non-empty), and E_i at
    // the tile's pixel (0, 0).
    const int rx0 = max_int(t.min_x - job.x0, 0), rx1 = min_int(t.max_x - job.x0, tw - 1);
    const int ry0 = max_int(t.min_y - job.y0, 0), ry1 = min_int(t.max_y - job.y0, th - 1);
    std::int64_t e0[3];
    for (int i = 0; i < 3; ++i)
      e0[i] = t.e_first[i] + t.a[i] * step * (job.x0 - t.min_x) + t.b[i] * step * (job.y0 - t.min_y);
    switch (t.tier) {
      case kTier32: draw_triangle<K, typename K::Tier32>(job, fate, t, e0, rx0, rx1, ry0, ry1, s, state); break;
      case kTier53: draw_triangle<K, typename K::Tier53>(job, fate, t, e0, rx0, rx1, ry0, ry1, s, state); break;
      default: draw_triangle<K, typename K::Tier64>(job, fate, t, e0, rx0, rx1, ry0, ry1, s, state);
    }
    if (!fate.record_flags && fate.seen == kHidden) ++state.n.triangles_depth_rejected;
  }
  if (job.block_bound) {
    // block_min is 0 until a block is full, then a lower bound of its depths (tile_min's reasoning).
    for (int by = 0; by * kBlockSize < th; ++by)
      for (int bx = 0; bx * kBlockSize < tw; ++bx) {
        const int b = by * kBlocksPerTileSide + bx;
        job.block_bound[(job.y0 / kBlockSize + by) * job.block_columns + job.x0 / kBlockSize + bx] =
            ((state.ready >> b) & 1) ? s.block_min[b] : 0.0f;
      }
    if (job.kept) {
      job.kept->ready = state.ready;
      for (int b = 0; b < kBlocksPerTile; ++b) {
        if (!((state.ready >> b) & 1)) continue;
        const int first = b * kPixelsPerBlock;
        __builtin_memcpy(job.kept->z + first, s.z + first, kPixelsPerBlock * sizeof(float));
        __builtin_memcpy(job.kept->id + first, s.id + first, kPixelsPerBlock * sizeof(std::uint32_t));
      }
    }
  } else {
    K::write_tile(job, s, state.ready);
  }
  counters = state.n;
}

}  // namespace
}  // namespace sightline::raster::binned
