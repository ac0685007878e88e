#include "bsp/render_painter.hpp"
#include "core/clock.hpp"

#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include "core/invariant.hpp"
#include "core/composite.hpp"
#include "raster/rasterize_triangle.hpp"
#include "raster/render_zbuffer.hpp"
#include "core/shading.hpp"

namespace sightline::bsp {
namespace {

using Clock = StageClock;


// One chord of a lineage as a screen-space test: the pixel is on the fragment's side when
// (a + b * px + c * py >= 0) == front, with (px, py) the pixel centre.
struct ChordTest {
  double a = 0.0, b = 0.0, c = 0.0;
  bool front = false;

  bool keeps(double px, double py) const { return ((a + b * px) + c * py >= 0.0) == front; }
};

// The test of a chord for the fragments of triangle t seen from the view. The plane through the
// eye and the chord's line, with normal N = (point - eye) x direction, separates the rays that hit
// t's plane on the front side of the splitter from those that hit the back side: front exactly
// when -sigma * N . d >= 0, where d is the pixel ray direction and sigma the side of t's plane the
// eye is on (the chord has the front on its left seen from t's front). N . d is affine in the
// pixel centre, and the coefficients depend on (chord, triangle, view) only, so every fragment of
// t on either side of the cut computes bit-identical values.
ChordTest chord_test(const Chord& chord, bool front, double sigma, const ViewTransform& view) {
  if (view.orthographic) {
    // Parallel rays o + t forward: the plane through the chord's line parallel to them, normal
    // N = forward x direction (the limit of the eye's plane as the eye recedes along -forward),
    // separates the rays by their origin: front exactly when -sigma N . (o - point) >= 0, with
    // o(px, py) = eye + right (2 px / W - 1) / scale_x + up (1 - 2 py / H) / scale_y.
    const glm::dvec3 m = glm::cross(view.forward, chord.direction) * -sigma;
    const double across = glm::dot(m, view.right) / view.scale_x, upward = glm::dot(m, view.up) / view.scale_y;
    return {glm::dot(m, view.eye - chord.point) - across + upward, 2.0 * across / view.width, -2.0 * upward / view.height,
            front};
  }
  const glm::dvec3 n = glm::cross(chord.point - view.eye, chord.direction) * -sigma;
  // d(px, py) = forward + right * (u - shift_x) / scale_x + up * (v - shift_y) / scale_y,
  // u = 2 px / W - 1, v = 1 - 2 py / H.
  const double along = glm::dot(n, view.forward), across = glm::dot(n, view.right) / view.scale_x,
               upward = glm::dot(n, view.up) / view.scale_y;
  return {along - across * (1.0 + view.shift_x) + upward * (1.0 - view.shift_y), 2.0 * across / view.width,
          -2.0 * upward / view.height, front};
}

// The pixel rectangle a fragment can cover: its corners projected, one pixel of margin (far more
// than the chord tests and snapping can move a boundary). Returns false when that cannot be
// trusted (a corner at or behind the eye plane, or a loose corner), and the triangle's own
// bounds should be used.
struct PixelBox {
  int min_x, max_x, min_y, max_y;
};

bool fragment_pixel_box(const Tree& tree, const Fragment& f, const ViewTransform& view, PixelBox& box) {
  double lo_x = HUGE_VAL, hi_x = -HUGE_VAL, lo_y = HUGE_VAL, hi_y = -HUGE_VAL;
  const double focal = 0.5 * std::max(view.width * view.scale_x, view.height * view.scale_y);
  for (std::uint32_t k = f.first_corner; k < f.first_corner + f.corner_count; ++k) {
    const FragmentCorner& c = tree.corners[k];
    const ClipPoint p = view.to_clip(c.point);
    if (!(p.depth > 0.5 * view.near)) return false;  // depth is w itself for a pinhole
    // A loose corner (nearly parallel planes) could sit noticeably off its centre on screen.
    if (static_cast<double>(c.radius) * 4.0 * focal > 0.25 * p.w) return false;
    const double x = (p.x / p.w + 1.0) * 0.5 * view.width, y = (1.0 - p.y / p.w) * 0.5 * view.height;
    lo_x = std::min(lo_x, x);
    hi_x = std::max(hi_x, x);
    lo_y = std::min(lo_y, y);
    hi_y = std::max(hi_y, y);
  }
  // Pixel i's centre is i + 0.5.
  const auto clamp_index = [](double v) { return static_cast<int>(std::clamp(v, -2.0, double(kMaxImageSide) + 2.0)); };
  box = {clamp_index(std::floor(lo_x - 1.5)), clamp_index(std::ceil(hi_x + 0.5)), clamp_index(std::floor(lo_y - 1.5)),
         clamp_index(std::ceil(hi_y + 0.5))};
  return true;
}

// The frame drawn in place: its colour (linear RGB, the background where nothing is drawn) is
// composited there, and its depth holds 1/w (0: nothing drawn) until the frame is resolved.
struct Canvas {
  Frame frame;
  PixelLayers* layers = nullptr;
};

// A fragment ready to draw: its triangle's set-up pieces (clamped to the fragment's pixel box),
// its chord tests and its shade, in a chunk of consecutive fragments of the drawing order.
struct DrawItem {
  std::uint32_t triangle = 0;
  std::uint32_t first_piece = 0, piece_count = 0;  // in PreparedChunk::pieces
  std::uint32_t first_test = 0, test_count = 0;    // in PreparedChunk::tests
  int min_y = 0, max_y = -1;                       // rows its pieces may cover
  glm::vec3 shade{};
  float opacity = 1.0f;  // < 1: composited over what is behind
};

inline constexpr std::size_t kPreparedWindow = 16 * 1024;  // fragments set up at a time

struct PreparedChunk {
  std::vector<DrawItem> items;
  std::vector<raster::TriangleSetup> pieces;
  std::vector<ChordTest> tests;
  PrimitiveStats primitives;
  TraversalStats facing_tests;  // not reported: the traversal's counters are per node
  raster::SetupBatch batch;     // scratch for one fragment's set-up (reused: it is large)
};

// The side of triangle t's plane the rays come from (+1 also on the plane): the eye's, or the
// viewer's direction (orthographic). Shewchuk's filter on the vertices first (the set-up has just
// read them), then the triangle's eye filter (as tight for a sliver as for any plane), then exact.
int facing_side(const Scene& scene, const Tree& tree, std::uint32_t t, const ViewTransform& view, TraversalStats& stats) {
  if (!view.orthographic) {
    const Triangle& tri = scene.triangles[t];
    const int side = orient3d_filtered(scene.vertices[tri[0]], scene.vertices[tri[1]], scene.vertices[tri[2]], view.eye);
    if (side != kUndecided) return side < 0 ? -1 : 1;
  }
  const ViewPoint eye = view.orthographic ? ViewPoint(-view.forward, true) : ViewPoint(view.eye);
  return triangle_eye_side(scene, tree, t, eye, std::abs(eye.point.x) + std::abs(eye.point.y) + std::abs(eye.point.z), stats);
}

// Sets up fragment `index` of the tree (already known visible-side and in order) into the chunk.
void prepare_fragment(const Scene& scene, const Tree& tree, std::uint32_t index, const raster::PreparedView& prepared,
                      PreparedChunk& chunk) {
  const Fragment& f = tree.fragments[index];
  raster::SetupBatch& batch = chunk.batch;
  const std::size_t n = raster::setup_primitive(scene, prepared, f.triangle, batch, chunk.primitives);
  if (n == 0) return;

  // The pieces clamped to the fragment's pixel box first: a fragment that keeps none (many, in a
  // tree cut into small pieces) needs neither its chord tests nor its facing.
  const ViewTransform& view = prepared.view;
  PixelBox box{0, view.width - 1, 0, view.height - 1};
  if (f.lineage != kNone && !fragment_pixel_box(tree, f, view, box)) box = {0, view.width - 1, 0, view.height - 1};
  DrawItem item;
  item.triangle = f.triangle;
  item.first_piece = static_cast<std::uint32_t>(chunk.pieces.size());
  item.min_y = view.height;
  for (std::size_t k = 0; k < n; ++k) {
    raster::TriangleSetup t = batch[k];
    t.min_x = std::max(t.min_x, box.min_x);
    t.max_x = std::min(t.max_x, box.max_x);
    t.min_y = std::max(t.min_y, box.min_y);
    t.max_y = std::min(t.max_y, box.max_y);
    if (t.min_x > t.max_x || t.min_y > t.max_y) continue;
    item.min_y = std::min(item.min_y, t.min_y);
    item.max_y = std::max(item.max_y, t.max_y);
    chunk.pieces.push_back(t);
  }
  item.piece_count = static_cast<std::uint32_t>(chunk.pieces.size()) - item.first_piece;
  if (item.piece_count == 0) return;  // outside its fragment's box: nothing to draw

  // The lineage's chords as pixel tests, on the side of t's plane the rays come from.
  const double sigma = facing_side(scene, tree, f.triangle, view, chunk.facing_tests) < 0 ? -1.0 : 1.0;
  item.first_test = static_cast<std::uint32_t>(chunk.tests.size());
  for (std::uint32_t step = f.lineage; step != kNone; step = tree.lineage[step].parent)
    chunk.tests.push_back(chord_test(tree.chords[tree.lineage[step].chord], tree.lineage[step].front, sigma, view));
  item.test_count = static_cast<std::uint32_t>(chunk.tests.size()) - item.first_test;
  item.shade = shade_primitive(scene, f.triangle, view.eye);
  item.opacity = scene.mesh_of(f.triangle).opacity;
  chunk.items.push_back(item);
}

struct PixelCounts {
  std::uint64_t tested = 0, written = 0, blended = 0;
};

// Draws the rows [y0, y1] of a prepared fragment into the canvas.
void draw_rows(const PreparedChunk& chunk, const DrawItem& item, const raster::ScreenMapping& mapping, int y0, int y1,
               Canvas& canvas, PixelCounts& counts) {
  const ChordTest* tests = chunk.tests.data() + item.first_test;
  const bool translucent = item.opacity < 1.0f;
  for (std::uint32_t k = 0; k < item.piece_count; ++k) {
    raster::TriangleSetup t = chunk.pieces[item.first_piece + k];
    t.min_y = std::max(t.min_y, y0);
    t.max_y = std::min(t.max_y, y1);
    raster::for_each_covered_run(t, mapping, [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
      ++counts.tested;
      const double px = x + 0.5, py = y + 0.5;
      for (std::uint32_t c = 0; c < item.test_count; ++c)
        if (!tests[c].keeps(px, py)) return;
      const std::size_t i = canvas.frame.index(x, y);
      canvas.frame.depth[i] = t.inv_w_at(e0, e1, e2);
      canvas.frame.id[i] = item.triangle;
      canvas.frame.color[i] = translucent ? composite_over(canvas.frame.color[i], item.shade, item.opacity) : item.shade;
      if (canvas.layers) (*canvas.layers)[i].push_back(item.triangle);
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
        for (int b = std::max(item.min_y / band_rows, 0); b <= std::min(item.max_y / band_rows, last_band); ++b)
          visit(b, ItemRef{static_cast<std::uint32_t>(c), static_cast<std::uint32_t>(i)});
      }
  };
  for_each_band([&](int b, ItemRef) { ++lists.start[b + 1]; });
  for (std::size_t b = 1; b < lists.start.size(); ++b) lists.start[b] += lists.start[b - 1];
  lists.items.resize(lists.start.back());
  std::vector<std::uint32_t> next(lists.start.begin(), lists.start.end() - 1);
  for_each_band([&](int b, ItemRef ref) { lists.items[next[b]++] = ref; });
}

// Draws the fragments in `order` (compute_order's: kNone where culled) back to front, a window
// of them at a time: the window's fragments are set up in parallel (chunks of consecutive
// fragments), then drawn in parallel over bands of rows, each band taking its fragments in order.
// Each pixel lies in one band and sees its fragments in drawing order, so the frame is the same
// at any thread count.
void draw_in_order(const Scene& scene, const Tree& tree, const std::vector<std::uint32_t>& order,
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
      chunk.pieces.clear();
      chunk.tests.clear();
      for (std::size_t k = first + c * kChunk; k < std::min(first + (c + 1) * kChunk, first + count); ++k)
        if (order[k] != kNone) prepare_fragment(scene, tree, order[k], prepared, chunk);
    });
    list_items_by_band(chunks, used, kBandRows, lists);
    tbb::parallel_for(0, bands, [&](int band) {
      const int y0 = band * kBandRows, y1 = std::min(y0 + kBandRows, height) - 1;
      for (std::uint32_t k = lists.start[band]; k < lists.start[band + 1]; ++k) {
        const ItemRef ref = lists.items[k];
        const PreparedChunk& chunk = chunks[ref.chunk];
        draw_rows(chunk, chunk.items[ref.item], prepared.mapping, y0, y1, canvas, band_counts[static_cast<std::size_t>(band)]);
      }
    });
    for (std::size_t c = 0; c < used; ++c) {
      s.primitives += chunks[c].primitives;
      chunks[c].primitives = {};
    }
  }
  for (const PixelCounts& c : band_counts) {
    s.pixels_tested += c.tested;
    s.pixels_written += c.written;
    s.pixels_blended += c.blended;
  }
}

}  // namespace

bool has_translucency(const Scene& scene) {
  return std::any_of(scene.meshes.begin(), scene.meshes.end(), [](const SceneMesh& m) { return m.opacity < 1.0f; });
}

Frame render_painter(const Scene& scene, const Tree& tree, const Camera& camera, const PainterOptions& options,
                     PainterStats* stats, PixelLayers* layers) {
  raster::validate_subpixel_bits(options.subpixel_bits);
  SL_CHECK(tree.node_planes.size() == tree.nodes.size());
  PainterStats local;
  PainterStats& s = stats ? *stats : local;
  s = {};
  MemoryLedger own(0);
  MemoryLedger& ledger = options.ledger ? *options.ledger : own;
  const std::uint64_t pixels = static_cast<std::uint64_t>(camera.width) * static_cast<std::uint64_t>(camera.height);
  // The traversal order and a window of set-up fragments (about one piece each), beside the frame.
  ledger.reserve(tree.nodes.size() * 5 + tree.fragments.size() * 4 +
                     kPreparedWindow * (sizeof(raster::TriangleSetup) + sizeof(DrawItem)),
                 "the painter's traversal order and set-up window");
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
  Canvas canvas{make_frame(camera.width, camera.height, ledger), layers};  // colour: background_linear()
  std::fill(canvas.frame.depth.begin(), canvas.frame.depth.end(), 0.0f);
  if (layers) layers->assign(canvas.frame.pixel_count(), {});
  // Not thread_local: while this thread waits on the drawing's parallel loops it may run another
  // frame's tasks.
  TraversalScratch traversal;
  compute_order(tree, view_point(camera), VisitOrder::BackToFront, options.frustum_culling ? &frustum : nullptr,
                traversal, s.traversal);
  draw_in_order(scene, tree, traversal.order, prepared, canvas, s);
  s.draw_ms = elapsed_ms(start);

  // Depth.
  start = Clock::now();
  raster::inverse_depth_to_linear(canvas.frame.depth, canvas.frame.depth, raster::depth_readout(prepared.mapping));
  s.resolve_ms = elapsed_ms(start);
  return std::move(canvas.frame);
}

}  // namespace sightline::bsp
