#include "bsp/render_painter.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "bsp/fragment_pixels_p.hpp"
#include "core/clock.hpp"
#include "core/composite.hpp"
#include "core/invariant.hpp"
#include "core/large_buffer.hpp"
#include "core/memory_budget.hpp"
#include "core/shading.hpp"
#include "raster/render_zbuffer.hpp"

namespace sightline::bsp {
namespace {

using Clock = StageClock;
using detail::BoxVerdict;
using detail::ChordTest;
using detail::PixelBox;

// The frame drawn in place: its colour (linear RGB, the background where nothing is drawn; empty
// when no colour is wanted) is composited there, and its depth holds 1/w (0: nothing drawn) until
// the frame is resolved.
struct Canvas {
  Frame& frame;
  PixelLayers* layers = nullptr;
};

// What a triangle's fragments share in one frame: its set-up pieces and their pixel bounds, the
// side of its plane the rays come from, its shade and opacity. Set up once per frame, not once per
// fragment (a tree cuts a triangle into two or three fragments on average, and often many more),
// and stored in the order the drawing first meets the triangles, so that the drawing reads them
// mostly in sequence.
struct TriangleDraw {
  std::uint32_t first_piece = 0;  // in SharedSetups::pieces of its block
  std::uint16_t piece_count = 0;  // 0: culled, rejected or degenerate
  std::int16_t sigma = 1;         // read by chord tests only, so set for cut triangles only
  std::array<std::int16_t, 4> bounds{};  // the pieces' pixel bounds: min x, max x, min y, max y
  glm::vec3 shade{};
  float opacity = 1.0f;  // < 1: composited over what is behind
};
static_assert(sizeof(TriangleDraw) == 32);
static_assert(kMaxImageSide <= 32767);

inline constexpr std::size_t kTriangleBlock = 1024;  // triangles set up by one task

// The part of a set-up triangle that drawing reads (edges, fill-rule bias, depth, bounds): half of
// raster::TriangleSetup, so the table of a frame's triangles is half the memory and the misses.
struct Piece {
  std::array<std::int64_t, 3> a{}, b{}, c{}, bias{};
  std::array<float, 3> depth_weight{};
  std::array<std::int16_t, 4> bounds{};  // min x, max x, min y, max y

  static Piece of(const raster::TriangleSetup& t) {
    return {t.a, t.b, t.c, t.bias, t.depth_weight,
            {static_cast<std::int16_t>(t.min_x), static_cast<std::int16_t>(t.max_x), static_cast<std::int16_t>(t.min_y),
             static_cast<std::int16_t>(t.max_y)}};
  }
  raster::TriangleSetup setup() const {
    raster::TriangleSetup t;
    t.a = a, t.b = b, t.c = c, t.bias = bias, t.depth_weight = depth_weight;
    t.min_x = bounds[0], t.max_x = bounds[1], t.min_y = bounds[2], t.max_y = bounds[3];
    return t;
  }
};
static_assert(sizeof(Piece) == 120);

struct SharedSetups {
  std::vector<std::uint32_t> slot;                         // per scene triangle: its place below, or kNone
  std::vector<std::uint32_t> triangle_of;                  // per place: the scene triangle
  std::vector<TriangleDraw> draws;                         // per place
  std::vector<std::vector<Piece>> pieces;                  // per block of kTriangleBlock places

  const Piece* pieces_of(std::uint32_t place) const {
    return pieces[place / kTriangleBlock].data() + draws[place].first_piece;
  }
};

// The side of triangle t's plane the rays come from (+1 also on the plane): the eye's, or the
// viewer's direction (orthographic). Shewchuk's filter on the vertices first, then the triangle's
// eye filter (as tight for a sliver as for any plane), then exact.
int facing_side(const Scene& scene, const Tree& tree, std::uint32_t t, const ViewTransform& view, TraversalStats& stats) {
  if (!view.orthographic) {
    const Triangle& tri = scene.triangles[t];
    const int side = orient3d_filtered(scene.vertices[tri[0]], scene.vertices[tri[1]], scene.vertices[tri[2]], view.eye);
    if (side != kUndecided) return side < 0 ? -1 : 1;
  }
  const ViewPoint eye = view.orthographic ? ViewPoint(-view.forward, true) : ViewPoint(view.eye);
  return triangle_eye_side(scene, tree, t, eye, std::abs(eye.point.x) + std::abs(eye.point.y) + std::abs(eye.point.z), stats);
}

// Sets up every triangle with a fragment in `order`, in the order of their first fragments, in
// parallel blocks of triangles.
void set_up_triangles(const Scene& scene, const Tree& tree, const std::vector<std::uint32_t>& order,
                      const raster::PreparedView& prepared, bool color, SharedSetups& shared, PrimitiveStats& primitives) {
  shared.slot.assign(scene.triangles.size(), kNone);
  shared.triangle_of.clear();
  std::vector<std::uint8_t> cut;  // per place: the triangle was cut, so its chord tests need its facing
  for (const std::uint32_t f : order) {
    if (f == kNone) continue;
    const std::uint32_t t = tree.fragments[f].triangle;
    if (shared.slot[t] != kNone) continue;
    shared.slot[t] = static_cast<std::uint32_t>(shared.triangle_of.size());
    shared.triangle_of.push_back(t);
    cut.push_back(tree.fragments[f].lineage != kNone);  // a cut triangle's fragments all have lineages
  }
  const std::size_t count = shared.triangle_of.size(), blocks = (count + kTriangleBlock - 1) / kTriangleBlock;
  shared.draws.assign(count, {});
  shared.pieces.resize(blocks);
  std::vector<PrimitiveStats> block_stats(blocks);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    std::vector<Piece>& pieces = shared.pieces[b];
    pieces.clear();
    raster::SetupBatch batch;
    TraversalStats facing_tests;  // not reported: the traversal's counters are per node
    for (std::size_t place = b * kTriangleBlock; place < std::min(count, (b + 1) * kTriangleBlock); ++place) {
      const std::uint32_t t = shared.triangle_of[place];
      const std::size_t n = raster::setup_primitive(scene, prepared, t, batch, block_stats[b]);
      if (n == 0) continue;
      TriangleDraw& draw = shared.draws[place];
      draw.first_piece = static_cast<std::uint32_t>(pieces.size());
      draw.piece_count = static_cast<std::uint16_t>(n);
      int lo_x = batch[0].min_x, hi_x = batch[0].max_x, lo_y = batch[0].min_y, hi_y = batch[0].max_y;
      for (std::size_t k = 0; k < n; ++k) {
        pieces.push_back(Piece::of(batch[k]));
        lo_x = std::min(lo_x, batch[k].min_x), hi_x = std::max(hi_x, batch[k].max_x);
        lo_y = std::min(lo_y, batch[k].min_y), hi_y = std::max(hi_y, batch[k].max_y);
      }
      draw.bounds = {static_cast<std::int16_t>(lo_x), static_cast<std::int16_t>(hi_x), static_cast<std::int16_t>(lo_y),
                     static_cast<std::int16_t>(hi_y)};
      if (cut[place])
        draw.sigma = static_cast<std::int16_t>(facing_side(scene, tree, t, prepared.view, facing_tests) < 0 ? -1 : 1);
      if (color) draw.shade = shade_primitive(scene, t, prepared.view.eye);
      draw.opacity = scene.mesh_of(t).opacity;
    }
  });
  for (const PrimitiveStats& s : block_stats) primitives += s;
}

// A fragment ready to draw: its triangle's place in SharedSetups, the pixel box its pieces are
// clamped to and its chord tests, in a chunk of consecutive fragments of the drawing order.
struct DrawItem {
  std::uint32_t place = 0;
  std::uint32_t first_test = 0, test_count = 0;  // in PreparedChunk::tests
  PixelBox box{};                                // within the image and the pieces' bounds
};

inline constexpr std::size_t kPreparedWindow = 16 * 1024;  // fragments prepared at a time

struct PreparedChunk {
  std::vector<DrawItem> items;
  std::vector<ChordTest> tests;
};

// Prepares fragment `index` of the tree (already known visible-side and in order) into the chunk.
void prepare_fragment(const Tree& tree, std::uint32_t index, const SharedSetups& shared,
                      const raster::PreparedView& prepared, PreparedChunk& chunk) {
  const Fragment& f = tree.fragments[index];
  DrawItem item;
  item.place = shared.slot[f.triangle];
  const TriangleDraw& draw = shared.draws[item.place];
  if (draw.piece_count == 0) return;  // culled, rejected or degenerate

  // The fragment's pixel box within its pieces' bounds first: a fragment that keeps no pixel of
  // them (many, in a tree cut into small pieces) needs no chord tests.
  const ViewTransform& view = prepared.view;
  PixelBox box{0, view.width - 1, 0, view.height - 1};
  if (f.lineage != kNone && !detail::fragment_pixel_box(tree, f, view, box)) box = {0, view.width - 1, 0, view.height - 1};
  item.box = {std::max<int>(box.min_x, draw.bounds[0]), std::min<int>(box.max_x, draw.bounds[1]),
              std::max<int>(box.min_y, draw.bounds[2]), std::min<int>(box.max_y, draw.bounds[3])};
  if (item.box.min_x > item.box.max_x || item.box.min_y > item.box.max_y) return;

  // The lineage's chords as pixel tests, on the side of t's plane the rays come from; those that
  // say the same over the whole box are decided here (most: a cut far from the fragment).
  item.first_test = static_cast<std::uint32_t>(chunk.tests.size());
  for (std::uint32_t step = f.lineage; step != kNone; step = tree.lineage[step].parent) {
    const ChordTest test = detail::chord_test(tree.chords[tree.lineage[step].chord], tree.lineage[step].front, draw.sigma, view);
    const BoxVerdict verdict = detail::test_over_box(test, item.box);
    if (verdict == BoxVerdict::NoPixel) {
      chunk.tests.resize(item.first_test);
      return;
    }
    if (verdict == BoxVerdict::PerPixel) chunk.tests.push_back(test);
  }
  item.test_count = static_cast<std::uint32_t>(chunk.tests.size()) - item.first_test;
  chunk.items.push_back(item);
}

struct PixelCounts {
  std::uint64_t tested = 0, written = 0, blended = 0;
};

// Draws the rows [y0, y1] of a prepared fragment into the canvas.
void draw_rows(const PreparedChunk& chunk, const DrawItem& item, const SharedSetups& shared,
               const raster::ScreenMapping& mapping, int y0, int y1, Canvas& canvas, PixelCounts& counts) {
  const ChordTest* tests = chunk.tests.data() + item.first_test;
  const TriangleDraw& draw = shared.draws[item.place];
  const Piece* pieces = shared.pieces_of(item.place);
  const std::uint32_t id = shared.triangle_of[item.place];
  const bool translucent = draw.opacity < 1.0f, color = !canvas.frame.color.empty();
  for (std::uint32_t k = 0; k < draw.piece_count; ++k) {
    raster::TriangleSetup t = pieces[k].setup();
    t.min_x = std::max(t.min_x, item.box.min_x);
    t.max_x = std::min(t.max_x, item.box.max_x);
    t.min_y = std::max({t.min_y, item.box.min_y, y0});
    t.max_y = std::min({t.max_y, item.box.max_y, y1});
    if (t.min_x > t.max_x) continue;
    detail::for_each_kept_pixel(t, mapping, tests, item.test_count, counts.tested, [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
      const std::size_t i = canvas.frame.index(x, y);
      canvas.frame.depth[i] = t.inv_w_at(e0, e1, e2);
      canvas.frame.id[i] = id;
      if (color)
        canvas.frame.color[i] = translucent ? composite_over(canvas.frame.color[i], draw.shade, draw.opacity) : draw.shade;
      if (canvas.layers) (*canvas.layers)[i].push_back(id);
      ++counts.written;
      if (translucent) ++counts.blended;
    });
  }
}

// Each band's prepared items in drawing order: band b's are items[start[b], start[b + 1]).
struct ItemRef {
  std::uint32_t chunk, item;
};
struct BandLists {
  std::vector<std::uint32_t> start;  // bands + 1 entries
  std::vector<ItemRef> items;
};

// Lists every item of chunks [0, used) under each band of `band_rows` rows it may cover (a
// counting sort: the bands' lists keep the drawing order), so that a band visits only its own.
void list_items_by_band(const std::vector<PreparedChunk>& chunks, std::size_t used, int band_rows, BandLists& lists) {
  std::fill(lists.start.begin(), lists.start.end(), 0u);
  const int last_band = static_cast<int>(lists.start.size()) - 2;
  const auto for_each_band = [&](auto&& visit) {
    for (std::size_t c = 0; c < used; ++c)
      for (std::size_t i = 0; i < chunks[c].items.size(); ++i) {
        const DrawItem& item = chunks[c].items[i];
        for (int b = item.box.min_y / band_rows; b <= std::min(item.box.max_y / band_rows, last_band); ++b)
          visit(b, ItemRef{static_cast<std::uint32_t>(c), static_cast<std::uint32_t>(i)});
      }
  };
  for_each_band([&](int b, ItemRef) { ++lists.start[b + 1]; });
  for (std::size_t b = 1; b < lists.start.size(); ++b) lists.start[b] += lists.start[b - 1];
  lists.items.resize(lists.start.back());
  std::vector<std::uint32_t> next(lists.start.begin(), lists.start.end() - 1);
  for_each_band([&](int b, ItemRef ref) { lists.items[next[b]++] = ref; });
}

// The records a fragment is prepared from lie where the build put them, not in drawing order: its
// corners and chords are a cache miss each, and the set-ups of its triangle are another. Fetched
// a few fragments ahead (in dependent steps: the fragment record, then what it points to), the
// misses overlap instead of following one another. (Written out in the loops: a function of
// prefetches alone has no effect GCC keeps, so it drops the call.)
constexpr std::size_t kPrepareAhead = 8, kDrawAhead = 4;

// Draws the fragments in `order` (compute_order's: kNone where culled) back to front, a window
// of them at a time: the window's fragments are prepared in parallel (chunks of consecutive
// fragments), then drawn in parallel over bands of rows, each band taking its fragments in order.
// Each pixel lies in one band and sees its fragments in drawing order, so the frame is the same
// at any thread count.
void draw_in_order(const Tree& tree, const std::vector<std::uint32_t>& order, const SharedSetups& shared,
                   const raster::PreparedView& prepared, Canvas& canvas, PainterStats& s) {
  constexpr std::size_t kChunk = 1024, kWindow = kPreparedWindow;
  constexpr int kBandRows = 32;
  const int height = prepared.view.height, bands = (height + kBandRows - 1) / kBandRows;
  std::vector<PreparedChunk> chunks(kWindow / kChunk);
  std::vector<PixelCounts> band_counts(static_cast<std::size_t>(bands));
  BandLists lists;
  lists.start.resize(static_cast<std::size_t>(bands) + 1);
  for (std::size_t first = 0; first < order.size(); first += kWindow) {
    const std::size_t count = std::min(kWindow, order.size() - first), used = (count + kChunk - 1) / kChunk;
    tbb::parallel_for(std::size_t{0}, used, [&](std::size_t c) {
      PreparedChunk& chunk = chunks[c];
      chunk.items.clear();
      chunk.tests.clear();
      const std::size_t end = std::min(first + (c + 1) * kChunk, first + count);
      for (std::size_t k = first + c * kChunk; k < end; ++k) {
        if (k + 2 * kPrepareAhead < end && order[k + 2 * kPrepareAhead] != kNone)
          __builtin_prefetch(&tree.fragments[order[k + 2 * kPrepareAhead]]);
        if (k + kPrepareAhead < end && order[k + kPrepareAhead] != kNone) {
          const Fragment& f = tree.fragments[order[k + kPrepareAhead]];
          __builtin_prefetch(&tree.corners[f.first_corner]);
          __builtin_prefetch(&tree.corners[f.first_corner + f.corner_count - 1]);
          __builtin_prefetch(&shared.slot[f.triangle]);
          if (f.lineage != kNone) __builtin_prefetch(&tree.lineage[f.lineage]);
        }
        if (k + kPrepareAhead / 2 < end && order[k + kPrepareAhead / 2] != kNone) {
          const Fragment& f = tree.fragments[order[k + kPrepareAhead / 2]];
          __builtin_prefetch(&shared.draws[shared.slot[f.triangle]]);
          if (f.lineage != kNone) __builtin_prefetch(&tree.chords[tree.lineage[f.lineage].chord]);
        }
        if (order[k] != kNone) prepare_fragment(tree, order[k], shared, prepared, chunk);
      }
    });
    list_items_by_band(chunks, used, kBandRows, lists);
    tbb::parallel_for(0, bands, [&](int band) {
      const int y0 = band * kBandRows, y1 = std::min(y0 + kBandRows, height) - 1;
      for (std::uint32_t k = lists.start[band]; k < lists.start[band + 1]; ++k) {
        if (k + kDrawAhead < lists.start[band + 1]) {  // its set-up is a miss: fetch it a few items ahead
          const ItemRef ahead = lists.items[k + kDrawAhead];
          __builtin_prefetch(shared.pieces_of(chunks[ahead.chunk].items[ahead.item].place));
        }
        const ItemRef ref = lists.items[k];
        const PreparedChunk& chunk = chunks[ref.chunk];
        draw_rows(chunk, chunk.items[ref.item], shared, prepared.mapping, y0, y1, canvas,
                  band_counts[static_cast<std::size_t>(band)]);
      }
    });
  }
  for (const PixelCounts& c : band_counts) {
    s.pixels_tested += c.tested;
    s.pixels_written += c.written;
    s.pixels_blended += c.blended;
  }
}

// Sizes the frame for the camera, keeping its buffers, and clears it in parallel rows: nothing
// drawn (depth 0 as 1/w, no id), the background colour, or no colour at all.
void clear_canvas(Frame& frame, const Camera& camera, bool color, MemoryLedger& ledger) {
  ledger.reserve(frame_bytes(camera.width, camera.height, color),
                 fmt::format("the painter's {}x{} frame", camera.width, camera.height), "image");
  frame.width = camera.width;
  frame.height = camera.height;
  const std::size_t n = frame.pixel_count(), row = static_cast<std::size_t>(camera.width);
  resize_large(frame.depth, n);
  resize_large(frame.id, n);
  if (color) {
    resize_large(frame.color, n);
  } else {
    frame.color.clear();
  }
  tbb::parallel_for(0, camera.height, [&](int y) {
    const std::size_t from = static_cast<std::size_t>(y) * row;
    std::fill_n(frame.depth.begin() + static_cast<std::ptrdiff_t>(from), row, 0.0f);
    std::fill_n(frame.id.begin() + static_cast<std::ptrdiff_t>(from), row, kNoHit);
    if (color) std::fill_n(frame.color.begin() + static_cast<std::ptrdiff_t>(from), row, kBackground);
  });
}

}  // namespace

bool has_translucency(const Scene& scene) {
  return std::any_of(scene.meshes.begin(), scene.meshes.end(), [](const SceneMesh& m) { return m.opacity < 1.0f; });
}

void render_painter(const Scene& scene, const Tree& tree, const Camera& camera, const PainterOptions& options, Frame& frame,
                    PainterStats* stats, PixelLayers* layers) {
  raster::validate_subpixel_bits(options.subpixel_bits);
  SL_CHECK(tree.node_planes.size() == tree.nodes.size());
  PainterStats local;
  PainterStats& s = stats ? *stats : local;
  s = {};
  MemoryLedger own(0);
  MemoryLedger& ledger = options.ledger ? *options.ledger : own;
  const std::uint64_t pixels = static_cast<std::uint64_t>(camera.width) * static_cast<std::uint64_t>(camera.height);
  // The traversal order, every triangle's set-up (about one piece each) and a window of prepared
  // fragments, beside the frame.
  ledger.reserve(tree.nodes.size() * 5 + tree.fragments.size() * 4 +
                     scene.triangles.size() * (sizeof(TriangleDraw) + sizeof(Piece) + 12) +
                     kPreparedWindow * sizeof(DrawItem),
                 "the painter's traversal order and triangle set-ups");
  if (layers) ledger.reserve(pixels * sizeof(std::vector<std::uint32_t>), "the painter's per-pixel layer lists");

  // Transform every vertex once; translucent meshes are never culled.
  auto start = Clock::now();
  raster::PreparedView prepared = raster::prepare_view(scene, camera, options.subpixel_bits, options.cull, &ledger);
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    if (scene.meshes[m].opacity < 1.0f) prepared.culling[m] = raster::CulledFaces::None;
  const ViewFrustum frustum = make_view_frustum(camera);
  s.transform_ms = elapsed_ms(start);

  // Back to front, no depth test.
  start = Clock::now();
  clear_canvas(frame, camera, options.color, ledger);
  Canvas canvas{frame, layers};
  if (layers) layers->assign(frame.pixel_count(), {});
  // Not thread_local: while this thread waits on the drawing's parallel loops it may run another
  // frame's tasks.
  TraversalScratch traversal;
  compute_order(tree, view_point(camera), VisitOrder::BackToFront, options.frustum_culling ? &frustum : nullptr,
                traversal, s.traversal);
  SharedSetups shared;
  set_up_triangles(scene, tree, traversal.order, prepared, options.color, shared, s.primitives);
  draw_in_order(tree, traversal.order, shared, prepared, canvas, s);
  s.draw_ms = elapsed_ms(start);

  // Depth.
  start = Clock::now();
  raster::inverse_depth_to_linear(frame.depth, frame.depth, raster::depth_readout(prepared.mapping));
  s.resolve_ms = elapsed_ms(start);
}

Frame render_painter(const Scene& scene, const Tree& tree, const Camera& camera, const PainterOptions& options,
                     PainterStats* stats, PixelLayers* layers) {
  Frame frame;
  render_painter(scene, tree, camera, options, frame, stats, layers);
  return frame;
}

}  // namespace sightline::bsp
