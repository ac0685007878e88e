#include "raster/zbuffer_renderer.hpp"
#include "core/clock.hpp"

#include <chrono>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <sightline/error.hpp>
#include "raster/binned_triangle_p.hpp"
#include "raster/binning_p.hpp"
#include "raster/clusters.hpp"
#include "raster/depth_tie.hpp"
#include "raster/fast_setup_p.hpp"
#include "raster/occlusion.hpp"
#include "core/large_buffer.hpp"
#include "core/shading.hpp"

namespace sightline::raster {
namespace {

using Clock = StageClock;


lanes::Functions setup_functions(RasterIsa isa) {
  switch (isa) {
    case RasterIsa::Avx512: return lanes::functions_avx512();
    case RasterIsa::Avx2: return lanes::functions_avx2();
    default: return lanes::functions_scalar();
  }
}

binned::TileFunction tile_function(RasterIsa isa) {
  switch (isa) {
    case RasterIsa::Avx512: return binned::tile_function_avx512();
    case RasterIsa::Avx2: return binned::tile_function_avx2();
    default: return binned::tile_function_scalar();
  }
}

// Consecutive primitive ids per chunk: at least 4096, at most 256 chunks (bin entries name the
// chunk in 8 bits and the record in 24), a multiple of 64 (a word of the clusters' drawn bits).
std::uint32_t chunk_size_for(std::size_t primitives) {
  const std::size_t by_count = (primitives + 255) / 256;
  return static_cast<std::uint32_t>((std::max<std::size_t>(4096, by_count) + 63) / 64 * 64);
}

void add(binned::TileCounters& sum, const binned::TileCounters& c) {
  sum.triangles += c.triangles;
  sum.tile_edge_rejected += c.tile_edge_rejected;
  sum.tile_depth_rejected += c.tile_depth_rejected;
  sum.blocks_visited += c.blocks_visited;
  sum.blocks_edge_rejected += c.blocks_edge_rejected;
  sum.blocks_depth_rejected += c.blocks_depth_rejected;
  sum.blocks_rasterized += c.blocks_rasterized;
  sum.pixels_tested += c.pixels_tested;
  sum.pixels_written += c.pixels_written;
  sum.triangles_depth_rejected += c.triangles_depth_rejected;
  sum.point_samples += c.point_samples;
  sum.thin_rows += c.thin_rows;
  sum.exact_depth_ties += c.exact_depth_ties;
}

// The Auto occlusion test pays when it hides this many times the triangles its occluders' pass
// draws (each hidden triangle saves its set-up; the pass costs the occluders' set-up and raster and
// a block bound over the image); after a test that did not, the next kOcclusionRest frames skip it.
// Measured at 640x480 on one thread: nefertiti, igea, the bunny, armadillo paid 10-22% of their
// frame for it (0-17 clusters hidden of ~700), the 4M-triangle city gains.
constexpr std::uint64_t kOcclusionPayback = 2;
constexpr int kOcclusionRest = 15;

}  // namespace

struct ZBufferRenderer::Impl {
  FrontEnd front;
  std::vector<SetupChunk> chunks;
  std::vector<const binned::Triangle*> chunk_records;
  std::vector<std::uint8_t*> chunk_flags;
  std::vector<std::uint32_t> tile_begin;  // bins: slots[tile_begin[t], tile_begin[t + 1])
  std::vector<binned::Triangle> slots;
  std::vector<binned::TileCounters> tile_counters;
  std::vector<std::uint64_t> drawn_bits;   // per primitive: its cluster passed (when clusters are used)
  std::vector<std::uint64_t> facing_bits;  // ... and faces the eye: no per-triangle facing test
  std::vector<ClusterFate> fates;          // per cluster
  ClusterCulling culling;
  ClusterStats occlusion;                  // its occlusion fields
  // With clusters, and when the culling decisions need no outcodes: only drawn clusters' vertex
  // blocks are transformed (raster/clusters.hpp: vertex_words).
  bool partial_vertices = false;
  std::vector<std::uint64_t> vertex_blocks, vertex_done;
  double vertex_ms = 0.0;
  std::vector<std::uint64_t> occluder_bits;
  std::vector<float> occluder_blocks;      // the occluders alone: per 8x8 block, a lower bound of 1/w
  std::vector<binned::TileContents> kept_tiles;  // ... and their tiles, where the frame's pass resumes
  OccluderDepth occluder_depth;
  OcclusionPlan plan;
  // Frames of this renderer that skip the Auto occlusion test because the last one did not pay:
  // it hid fewer triangles than kOcclusionPayback times the occluders it drew first (a lone scan
  // from outside, whose box-based estimate says otherwise). Frames are the same either way.
  int occlusion_rest = 0;
  // What the occluders' pass counted (the frame's pass adds the rest).
  PrimitiveStats occluder_primitives;
  binned::TileCounters occluder_counters;
  std::uint64_t occluder_records = 0, occluder_points = 0, occluder_no_sample = 0;
  tbb::enumerable_thread_specific<std::unique_ptr<binned::TileScratch>> scratch;

  void set_up(const Scene& scene, const TileGrid& grid, const std::uint64_t* drawn, const std::uint64_t* facing);
  void bin(const TileGrid& grid, MemoryLedger& ledger);
  // Into frame's depth and id; or, with block_bound, only each 8x8 block's lower bound of 1/w,
  // keeping the tiles in *kept. Without block_bound, a given `kept` is where each tile starts.
  void rasterize(const TileGrid& grid, binned::TileFunction tile, const DepthTieResolver& ties, Frame& frame,
                 std::vector<float>* block_bound = nullptr, std::vector<binned::TileContents>* kept = nullptr);
  void collect_stats(const TileGrid& grid, ZBufferStats& s) const;
  void cull_hidden_clusters(const Scene& scene, const ClusterSet& set, const TileGrid& grid, binned::TileFunction tile,
                            const DepthTieResolver& ties, OcclusionMode mode, MemoryLedger& ledger);
  // In the partial mode: transforms the vertex blocks of the clusters keep(k) selects, if not yet.
  template <class Keep>
  void transform_clusters(const Scene& scene, const ClusterSet& set, Keep keep) {
    if (!partial_vertices) return;
    const auto start = Clock::now();
    mark_vertex_blocks(set, keep, vertex_blocks);
    transform_vertex_blocks(scene, front, vertex_blocks, vertex_done);
    vertex_ms += elapsed_ms(start);
  }
};

// Draws the nearest drawn clusters alone, keeping their tiles, then marks the others hidden behind
// them Occluded and leaves in drawn_bits only the rest, to be drawn over the kept tiles
// (raster/occlusion.hpp: the order does not change a pixel).
void ZBufferRenderer::Impl::cull_hidden_clusters(const Scene& scene, const ClusterSet& set, const TileGrid& grid,
                                                 binned::TileFunction tile, const DepthTieResolver& ties,
                                                 OcclusionMode mode, MemoryLedger& ledger) {
  const auto start = Clock::now();
  if (mode == OcclusionMode::Auto && occlusion_rest > 0) {
    --occlusion_rest;
    occlusion.occlusion_ms = elapsed_ms(start);
    return;
  }
  plan_occlusion(set, fates, front.prepared.view, mode, plan);
  occlusion.hidden_estimate = plan.hidden_share;
  if (!plan.run) {
    occlusion.occlusion_ms = elapsed_ms(start);
    return;
  }
  const std::vector<std::uint8_t>& is_occluder = plan.is_occluder;
  mark_clusters(set, [&](std::size_t k) { return is_occluder[k] != 0; }, occluder_bits);
  transform_clusters(scene, set, [&](std::size_t k) { return is_occluder[k] != 0; });
  ledger.reserve(static_cast<std::uint64_t>(grid.count()) * sizeof(binned::TileContents) +
                     static_cast<std::uint64_t>(grid.width) * grid.height / 64 * (sizeof(float) + 2 * sizeof(double)) +
                     plan.reach.size() * sizeof(ClusterReach),
                 "the occlusion test's tiles");
  set_up(scene, grid, occluder_bits.data(), facing_bits.data());
  // The frame's pass reuses these bins: count them in a ledger of their own, against what is left.
  MemoryLedger pass_ledger(std::max<std::uint64_t>(1, ledger.available()));
  bin(grid, pass_ledger);
  resize_large(kept_tiles, static_cast<std::size_t>(grid.count()));
  Frame unused;  // the pass writes block bounds and kept tiles, no frame
  rasterize(grid, tile, ties, unused, &occluder_blocks, &kept_tiles);
  occluder_depth_from_blocks(grid.width, grid.height, occluder_blocks, occluder_depth);
  for (const SetupChunk& chunk : chunks) {
    occluder_primitives += chunk.primitives;
    occluder_records += chunk.record_count;
    occluder_points += chunk.point_count;
    occluder_no_sample += chunk.no_sample_count;
  }
  for (const binned::TileCounters& c : tile_counters) add(occluder_counters, c);
  occlusion.occluders = plan.occluders.size();
  occlusion.occlusion_culled = cull_occluded(set, plan, occluder_depth, fates, &occlusion.occluded_triangles);
  std::uint64_t occluder_triangles = 0;
  for (const std::uint32_t k : plan.occluders) occluder_triangles += set.clusters[k].triangle_count;
  if (mode == OcclusionMode::Auto && occlusion.occluded_triangles < kOcclusionPayback * occluder_triangles)
    occlusion_rest = kOcclusionRest;
  mark_clusters(set, [&](std::size_t k) { return is_drawn(fates[k]) && !is_occluder[k]; }, drawn_bits);
  occlusion.occlusion_ms = elapsed_ms(start);
}

void ZBufferRenderer::Impl::set_up(const Scene& scene, const TileGrid& grid, const std::uint64_t* drawn,
                                   const std::uint64_t* facing) {
  const std::size_t primitives = scene.triangles.size();
  const std::uint32_t size = chunk_size_for(primitives);
  const std::size_t count = (primitives + size - 1) / size;
  if (count > 256 || std::size_t{size} * (kMaxClippedVertices - 2) >= (std::size_t{1} << binned::kChunkShift))
    throw Error(ErrorKind::InvalidArgument, "z-buffer",
                fmt::format("{} triangles are more than the fast path's bins can name", primitives));
  chunks.resize(count);
  for (std::size_t c = 0; c < count; ++c) {
    chunks[c].begin = static_cast<std::uint32_t>(c * size);
    chunks[c].end = static_cast<std::uint32_t>(std::min(primitives, (c + 1) * size));
  }
  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t c) {
    SetupChunk& chunk = chunks[c];
    setup_chunk(scene, front, grid, drawn, facing, chunk);
    chunk.flags.assign(2 * chunk.record_count, 0);
  });
}

void ZBufferRenderer::Impl::bin(const TileGrid& grid, MemoryLedger& ledger) {
  // Prefix sums, tile by tile and within a tile chunk by chunk, so that each bin lists its
  // triangles in id order: totals per tile, their prefix, then each chunk's write cursor.
  const auto tiles = static_cast<std::size_t>(grid.count());
  tile_begin.resize(tiles + 1);
  tbb::parallel_for(std::size_t{0}, tiles, [&](std::size_t t) {
    std::uint64_t total = 0;
    for (const SetupChunk& chunk : chunks) total += chunk.tile_count[t];
    tile_begin[t + 1] = static_cast<std::uint32_t>(std::min<std::uint64_t>(total, ~std::uint32_t{0}));
  });
  std::uint64_t running = 0;
  tile_begin[0] = 0;
  for (std::size_t t = 0; t < tiles; ++t) {
    running += tile_begin[t + 1];
    if (running >= (std::uint64_t{1} << 32))
      throw Error(ErrorKind::InvalidArgument, "z-buffer", "more than 2^32 (triangle, tile) pairs in one frame");
    tile_begin[t + 1] = static_cast<std::uint32_t>(running);
  }
  tbb::parallel_for(std::size_t{0}, tiles, [&](std::size_t t) {
    std::uint32_t cursor = tile_begin[t];
    for (SetupChunk& chunk : chunks) {
      const std::uint32_t n = chunk.tile_count[t];
      chunk.tile_count[t] = cursor;
      cursor += n;
    }
  });
  // The bins' size is known exactly here, before they are allocated.
  ledger.reserve(running * sizeof(binned::Triangle), fmt::format("the z-buffer's bins ({} triangle-tile pairs)", running));
  // Grown with a quarter to spare: the next view of a scene bins about as many pairs, and growing
  // by exactly what it needs would move (and fault in afresh) the whole bin array for a few more
  // (igea at 1080p: 13.8 MB again for 0.1% more pairs, 17 ms of a 7 ms frame).
  if (running > slots.capacity()) slots.reserve(running + running / 4);
  slots.resize(running);
  // A triangle within one tile is copied into its slot, one over several tiles is referenced.
  tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t c) {
    SetupChunk& chunk = chunks[c];
    chunk.referenced.clear();
    const std::uint32_t tag = static_cast<std::uint32_t>(c) << binned::kChunkShift;
    for (std::size_t k = 0; k < chunk.record_count; ++k) {
      const binned::Triangle& r = chunk.records[k];
      const int min_x = r.min_x_tier & binned::kMinXMask;
      if (min_x / binned::kTileSize == r.max_x / binned::kTileSize && r.min_y / binned::kTileSize == r.max_y / binned::kTileSize) {
        slots[chunk.tile_count[(r.min_y / binned::kTileSize) * grid.columns + min_x / binned::kTileSize]++] = r;
        continue;
      }
      chunk.referenced.push_back(static_cast<std::uint32_t>(k));
      for_each_binned_tile(r, grid, [&](int tile) {
        binned::Triangle& slot = slots[chunk.tile_count[tile]++];
        slot.head[0] = static_cast<std::int32_t>(tag | static_cast<std::uint32_t>(k));
        slot.min_x_tier = binned::kTierReference << binned::kTierShift;
      });
    }
  });
  chunk_records.resize(chunks.size());
  chunk_flags.resize(chunks.size());
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    chunk_records[c] = chunks[c].records.data();
    chunk_flags[c] = chunks[c].flags.data();
  }
}

void ZBufferRenderer::Impl::rasterize(const TileGrid& grid, binned::TileFunction tile, const DepthTieResolver& ties,
                                      Frame& frame, std::vector<float>* block_bound,
                                      std::vector<binned::TileContents>* kept) {
  const int block_columns = (grid.width + binned::kBlockSize - 1) / binned::kBlockSize;
  if (block_bound)
    block_bound->assign(static_cast<std::size_t>(block_columns) * ((grid.height + binned::kBlockSize - 1) / binned::kBlockSize), 0.0f);
  const auto tiles = static_cast<std::size_t>(grid.count());
  tile_counters.assign(tiles, {});
  const DepthReadout readout = depth_readout(front.prepared.mapping);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles, 1), [&](const tbb::blocked_range<std::size_t>& range) {
    std::unique_ptr<binned::TileScratch>& s = scratch.local();
    if (!s) s = std::make_unique<binned::TileScratch>();
    for (std::size_t t = range.begin(); t < range.end(); ++t) {
      binned::TileJob job;
      const int tx = static_cast<int>(t % grid.columns), ty = static_cast<int>(t / grid.columns);
      job.x0 = tx * binned::kTileSize;
      job.y0 = ty * binned::kTileSize;
      job.x1 = std::min(job.x0 + binned::kTileSize, grid.width);
      job.y1 = std::min(job.y0 + binned::kTileSize, grid.height);
      job.slots = slots.data() + tile_begin[t];
      job.slot_count = tile_begin[t + 1] - tile_begin[t];
      job.chunk_records = chunk_records.data();
      job.chunk_flags = chunk_flags.data();
      job.width = grid.width;
      job.height = grid.height;
      job.subpixel_bits = grid.subpixel_bits;
      job.depth = frame.depth.data();
      job.readout = readout;
      job.id = frame.id.data();
      job.ties = &ties;
      if (block_bound) {
        job.block_bound = block_bound->data();
        job.block_columns = block_columns;
      }
      if (kept) job.kept = &(*kept)[t];
      tile(job, *s, tile_counters[t]);
    }
  });
}

void ZBufferRenderer::Impl::collect_stats(const TileGrid& grid, ZBufferStats& s) const {
  binned::TileCounters sum = occluder_counters;  // zero unless the occluders had a pass of their own
  for (const binned::TileCounters& c : tile_counters) add(sum, c);
  BinningStats& b = s.binning;
  b.tiles = static_cast<std::uint64_t>(grid.count());
  for (int t = 0; t < grid.count(); ++t)
    if (tile_begin[t + 1] == tile_begin[t]) ++b.tiles_untouched;
  b.bin_entries = slots.size();
  b.tile_depth_rejected = sum.tile_depth_rejected;
  b.blocks_visited = sum.blocks_visited;
  b.blocks_edge_rejected = sum.blocks_edge_rejected;
  b.blocks_depth_rejected = sum.blocks_depth_rejected;
  b.blocks_rasterized = sum.blocks_rasterized;
  b.tile_edge_rejected = sum.tile_edge_rejected;
  b.triangles_depth_rejected = sum.triangles_depth_rejected;  // within one tile
  b.point_samples = sum.point_samples;
  b.thin_rows = sum.thin_rows;
  std::uint64_t records = occluder_records;
  s.primitives += occluder_primitives;
  b.point_triangles += occluder_points;
  b.no_sample_triangles += occluder_no_sample;
  for (const SetupChunk& chunk : chunks) {
    s.primitives += chunk.primitives;
    b.tile_edge_rejected += chunk.tile_edge_rejected;
    records += chunk.record_count;
    for (int t = 0; t < 3; ++t) b.kernel_tier[t] += chunk.tier_count[t];
    b.point_triangles += chunk.point_count;
    b.no_sample_triangles += chunk.no_sample_count;
    for (const std::uint32_t k : chunk.referenced)  // over several tiles: their record's fate
      if (chunk.flags[2 * k + 1] && !chunk.flags[2 * k]) ++b.triangles_depth_rejected;
  }
  b.setup_triangles = records;
  // Triangles of culled clusters: turned away ones are back-face culled, a cluster at a time.
  s.primitives.triangles_in += culling.triangles_frustum + culling.triangles_backface + occlusion.occluded_triangles;
  s.primitives.culled_frustum += culling.triangles_frustum;
  s.primitives.culled_backface += culling.triangles_backface;
  s.clusters.clusters = culling.clusters;
  s.clusters.frustum_culled = culling.frustum_culled;
  s.clusters.backface_culled = culling.backface_culled;
  s.clusters.facing = culling.facing;
  s.clusters.occluders = occlusion.occluders;
  s.clusters.occlusion_culled = occlusion.occlusion_culled;
  s.clusters.occluded_triangles = occlusion.occluded_triangles;
  s.clusters.occlusion_ms = occlusion.occlusion_ms;
  s.clusters.hidden_estimate = occlusion.hidden_estimate;
  b.binning_bytes = records * (sizeof(binned::Triangle) + 2) + slots.size() * sizeof(binned::Triangle) +
                    tile_begin.size() * sizeof(std::uint32_t) + chunks.size() * grid.count() * sizeof(std::uint32_t);
  s.pixels_tested = sum.pixels_tested;
  s.pixels_written = sum.pixels_written;
  s.exact_depth_ties = sum.exact_depth_ties;
}

ZBufferRenderer::ZBufferRenderer() : impl_(std::make_unique<Impl>()) {}
ZBufferRenderer::~ZBufferRenderer() = default;

void ZBufferRenderer::render(const Scene& scene, const Camera& camera, const ZBufferOptions& options, Frame& frame,
                             ZBufferStats* stats) {
  validate_subpixel_bits(options.subpixel_bits);
  const RasterIsa isa = resolve_isa(options.isa);
  ZBufferStats local;
  ZBufferStats& s = stats ? *stats : local;
  s = {};
  s.fast_path = true;
  s.binning.isa = isa_name(isa);
  Impl& m = *impl_;
  MemoryLedger own(0);
  MemoryLedger& ledger = options.ledger ? *options.ledger : own;

  // The frame and the tiles' scratch first: the largest item for big images, refused before any work.
  ledger.reserve(frame_bytes(camera.width, camera.height, options.resolve_colors) +
                     static_cast<std::uint64_t>(tbb::this_task_arena::max_concurrency()) * sizeof(binned::TileScratch),
                 fmt::format("a {}x{} frame", camera.width, camera.height), "image");

  // Transform every vertex once.
  auto start = Clock::now();
  ledger.reserve(scene.vertices.size() * (sizeof(lanes::ScreenVertex) + 1),
                 fmt::format("the z-buffer's {} transformed vertices", scene.vertices.size()));
  // Whole clusters that cannot write a pixel.
  // The cluster tests (frustum planes and facing cones from the eye) are a pinhole's: an
  // orthographic view sets up every triangle, for the same frame.
  const bool use_clusters = !camera.orthographic && options.clusters &&
                            options.clusters->triangle_count == scene.triangles.size() &&
                            options.clusters->mesh_count == scene.meshes.size() &&
                            !options.clusters->clusters.empty();
  m.partial_vertices = use_clusters && options.clusters->vertex_count == scene.vertices.size() &&
                       !culling_needs_outcodes(scene, camera, options.cull);
  m.vertex_ms = 0.0;
  if (m.partial_vertices) {
    prepare_front_end_view(scene, camera, options.subpixel_bits, options.cull, setup_functions(isa), m.front);
    m.vertex_done.assign((scene.vertices.size() + 64 * kVertexBlock - 1) / (64 * kVertexBlock), 0);
  } else {
    prepare_front_end(scene, camera, options.subpixel_bits, options.cull, setup_functions(isa), m.front);
  }
  m.culling = {};
  m.occlusion = {};
  m.occluder_primitives = {};
  m.occluder_counters = {};
  m.occluder_records = m.occluder_points = m.occluder_no_sample = 0;
  if (use_clusters) {
    const auto test_start = Clock::now();
    ledger.reserve(options.clusters->clusters.size() + (scene.triangles.size() + 63) / 64 * 8, "the z-buffer's cluster test");
    m.culling = cull_clusters(*options.clusters, m.front.prepared.view, m.front.prepared.culling, m.drawn_bits, m.facing_bits,
                              &m.fates);
    s.clusters.test_ms = elapsed_ms(test_start);
  }
  s.transform_ms = elapsed_ms(start);

  // Set up and bin.
  start = Clock::now();
  const TileGrid grid = make_tile_grid(camera.width, camera.height, options.subpixel_bits);
  // One record per primitive (clipping may add a few), a tile count per chunk and tile.
  const std::uint64_t chunk_count = (scene.triangles.size() + chunk_size_for(scene.triangles.size()) - 1) /
                                    chunk_size_for(scene.triangles.size());
  ledger.reserve(scene.triangles.size() * (sizeof(binned::Triangle) + 2) + chunk_count * grid.count() * sizeof(std::uint32_t),
                 fmt::format("the z-buffer's set-up of {} triangles", scene.triangles.size()));
  // Depth ties within float32's bound are decided exactly, as in the reference (raster/depth_tie.hpp).
  const DepthTieResolver ties(scene, m.front.prepared.view, options.exact_depth_ties, options.planes);
  if (use_clusters && options.occlusion != OcclusionMode::Off)
    m.cull_hidden_clusters(scene, *options.clusters, grid, tile_function(isa), ties, options.occlusion, ledger);
  if (use_clusters) m.transform_clusters(scene, *options.clusters, [&](std::size_t k) { return is_drawn(m.fates[k]); });
  m.set_up(scene, grid, use_clusters ? m.drawn_bits.data() : nullptr, use_clusters ? m.facing_bits.data() : nullptr);
  m.bin(grid, ledger);
  // The vertices transformed here count as the vertex pass.
  s.setup_ms = elapsed_ms(start) - m.vertex_ms;
  s.transform_ms += m.vertex_ms;

  // Rasterize tiles; each writes its own pixels of depth and id.
  start = Clock::now();
  frame.width = camera.width;
  frame.height = camera.height;
  resize_large(frame.depth, frame.pixel_count());
  resize_large(frame.id, frame.pixel_count());
  m.rasterize(grid, tile_function(isa), ties, frame, nullptr, m.occlusion.occluders > 0 ? &m.kept_tiles : nullptr);
  s.raster_ms = elapsed_ms(start);

  // Shade.
  start = Clock::now();
  if (options.resolve_colors) {
    resize_large(frame.color, frame.pixel_count());
    resolve_colors_parallel(scene, camera, frame);
  } else {
    frame.color.clear();
  }
  s.resolve_ms = elapsed_ms(start);
  m.collect_stats(grid, s);
  s.exact_tie_multiprecision = ties.multiprecision_evaluations();
}

}  // namespace sightline::raster
