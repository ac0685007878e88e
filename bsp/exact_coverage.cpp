#include "bsp/exact_coverage.hpp"
#include "core/clock.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <chrono>
#include <cmath>
#include <tbb/parallel_for.h>

#include "core/invariant.hpp"
#include "core/clip_half_space.hpp"
#include "core/composite.hpp"
#include "raster/convex_pieces.hpp"
#include "core/shading.hpp"
#include "core/view_transform.hpp"

namespace sightline::bsp {
namespace {

using Clock = StageClock;

// Parts of a pixel smaller than this (in pixel^2) are rounding slivers along shared edges.
constexpr double kMinArea = 1e-15;
constexpr int kBandRows = 16;

// A fragment on the screen: a convex polygon with positive signed area, its pixel bounds and shade.
struct ScreenPolygon {
  std::uint32_t first = 0, count = 0;
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // inclusive pixel bounds, clamped to the image
  glm::dvec3 shade{0.0};
};

struct ScreenFragments {
  std::vector<glm::dvec2> points;
  std::vector<ScreenPolygon> polygons;  // front to back
};

// Clips fragment corners (clip space) to near <= w <= far and projects them to pixel coordinates.
std::size_t clip_and_project(std::vector<ClipPoint>& a, std::vector<ClipPoint>& b,
                             const ViewTransform& view, std::vector<glm::dvec2>& out) {
  const auto lerp = [](const ClipPoint& u, const ClipPoint& v, double t) {
    return ClipPoint{u.x + t * (v.x - u.x), u.y + t * (v.y - u.y), u.w + t * (v.w - u.w)};
  };
  b.resize(a.size() + 1);
  std::size_t n = clip_to_half_space(a.data(), a.size(), b.data(), [&](const ClipPoint& p) { return p.w - view.near; }, lerp);
  a.resize(n + 1);
  n = clip_to_half_space(b.data(), n, a.data(), [&](const ClipPoint& p) { return view.far - p.w; }, lerp);
  out.clear();
  for (std::size_t i = 0; i < n; ++i)  // the z-buffer's mapping: pixel centres at i + 0.5
    out.push_back({(a[i].x / a[i].w + 1.0) * 0.5 * view.width, (1.0 - a[i].y / a[i].w) * 0.5 * view.height});
  return n;
}

ScreenFragments project_fragments(const Scene& scene, const Tree& tree, const Camera& camera, CullMode cull,
                                  ExactCoverageStats& s) {
  const ViewTransform view = make_view_transform(camera);
  const std::vector<raster::CulledFaces> culling = raster::decide_culling(scene, camera, cull);
  const ViewFrustum frustum = make_view_frustum(camera);
  ScreenFragments out;
  std::vector<ClipPoint> a, b;
  std::vector<glm::dvec2> screen;
  for (const std::uint32_t f : fragment_order(tree, camera.eye, VisitOrder::FrontToBack, &frustum, s.traversal)) {
    if (f == kNone) continue;
    ++s.fragments;
    const Fragment& fragment = tree.fragments[f];
    const Triangle& tri = scene.triangles[fragment.triangle];
    const double facing = raster::facing(scene.vertices[tri[0]], scene.vertices[tri[1]], scene.vertices[tri[2]], camera.eye);
    if (raster::is_culled(culling[scene.triangle_mesh[fragment.triangle]], facing)) {
      ++s.fragments_culled;
      continue;
    }
    a.clear();
    for (std::uint32_t k = 0; k < fragment.corner_count; ++k) a.push_back(view.to_clip(tree.corners[fragment.first_corner + k].point));
    const std::size_t n = clip_and_project(a, b, view, screen);
    const double area = n >= 3 ? polygon_area(screen.data(), n) : 0.0;
    if (!(std::abs(area) > 0.0)) {
      ++s.fragments_clipped;
      continue;
    }
    if (area < 0.0) std::reverse(screen.begin(), screen.end());
    ScreenPolygon p;
    double lo_x = HUGE_VAL, hi_x = -HUGE_VAL, lo_y = HUGE_VAL, hi_y = -HUGE_VAL;
    for (const glm::dvec2& v : screen) {
      lo_x = std::min(lo_x, v.x), hi_x = std::max(hi_x, v.x), lo_y = std::min(lo_y, v.y), hi_y = std::max(hi_y, v.y);
    }
    if (hi_x <= 0.0 || hi_y <= 0.0 || lo_x >= view.width || lo_y >= view.height) continue;
    const auto to_index = [](double v, int size) { return static_cast<int>(std::clamp(std::floor(v), 0.0, size - 1.0)); };
    p.x0 = to_index(lo_x, view.width), p.x1 = to_index(hi_x, view.width);
    p.y0 = to_index(lo_y, view.height), p.y1 = to_index(hi_y, view.height);
    p.first = static_cast<std::uint32_t>(out.points.size());
    p.count = static_cast<std::uint32_t>(screen.size());
    p.shade = glm::dvec3(shade_primitive(scene, fragment.triangle, camera.eye));
    out.points.insert(out.points.end(), screen.begin(), screen.end());
    out.polygons.push_back(p);
  }
  return out;
}

// Where the filter of pixel p reaches: pixels q = p + (dx, dy) with |dx|, |dy| <= reach, and
// the integral of p's filter over each of those squares.
struct FilterFootprint {
  PixelFilter filter;
  int reach = 0;
  std::vector<double> square;  // (2 reach + 1)^2, row-major in (dy, dx)

  explicit FilterFootprint(const PixelFilter& f) : filter(f) {
    reach = f.kind == FilterKind::Box ? 0 : static_cast<int>(std::ceil(f.radius + 0.5)) - 1;
    const raster::ConvexPiece unit = raster::square_piece(0.0, 0.0, 1.0);
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) square.push_back(integral(unit, dx, dy));
  }
  // Integral of the filter of pixel q + (dx, dy) over a part of q (in q's local coordinates).
  double integral(const raster::ConvexPiece& part, int dx, int dy) const {
    if (filter.kind == FilterKind::Box) return part.area();
    return filter_integral(filter, {0.5 + dx, 0.5 + dy}, part.v.data(), part.n);
  }
  double square_weight(int dx, int dy) const { return square[static_cast<std::size_t>((dy + reach) * (2 * reach + 1) + dx + reach)]; }
};

// One band of rows: its own uncovered pieces, and its contributions to rows [r0, r1).
struct Band {
  int y0 = 0, y1 = 0, r0 = 0, r1 = 0;
  std::vector<glm::dvec3> color;  // rows [r0, r1)
  std::vector<double> coverage;   // rows [y0, y1)
  std::vector<std::uint8_t> edge;
  std::uint64_t pixel_visits = 0, visible_parts = 0, max_pieces = 0;
};

struct BandPainter {
  const ScreenFragments& fragments;
  const FilterFootprint& footprint;
  int width, height;
  Band& band;

  void splat(int x, int y, const raster::ConvexPiece* part, const glm::dvec3& shade) {
    const int r = footprint.reach;
    for (int dy = -r; dy <= r; ++dy) {
      const int py = y + dy;
      if (py < 0 || py >= height) continue;
      for (int dx = -r; dx <= r; ++dx) {
        const int px = x + dx;
        if (px < 0 || px >= width) continue;
        const double w = part ? footprint.integral(*part, dx, dy) : footprint.square_weight(dx, dy);
        band.color[static_cast<std::size_t>(py - band.r0) * static_cast<std::size_t>(width) + static_cast<std::size_t>(px)] += w * shade;
      }
    }
  }

  static bool square_inside(const glm::dvec2* p, std::size_t m) {
    for (std::size_t i = 0; i < m; ++i) {
      const glm::dvec2 a = p[i], d = p[(i + 1) % m] - a;
      for (const glm::dvec2 c : {glm::dvec2{0, 0}, glm::dvec2{1, 0}, glm::dvec2{1, 1}, glm::dvec2{0, 1}})
        if (d.x * (c.y - a.y) - d.y * (c.x - a.x) < 0.0) return false;
    }
    return true;
  }

  void run(const std::vector<std::uint32_t>& polygons, const glm::dvec3& background);
};

void BandPainter::run(const std::vector<std::uint32_t>& polygons, const glm::dvec3& background) {
  const std::size_t w = static_cast<std::size_t>(width), rows = static_cast<std::size_t>(band.y1 - band.y0);
  enum : std::uint8_t { kUntouched, kPartial, kFull };
  std::vector<std::uint8_t> state(rows * w, kUntouched);
  std::vector<std::uint16_t> parts(rows * w, 0);
  std::vector<std::vector<raster::ConvexPiece>> pieces(rows * w);
  std::vector<raster::ConvexPiece> next;
  std::vector<glm::dvec2> local;
  // Front to back: each fragment takes what it overlaps of the pixels' uncovered pieces.
  for (const std::uint32_t index : polygons) {
    const ScreenPolygon& poly = fragments.polygons[index];
    const glm::dvec2* points = fragments.points.data() + poly.first;
    local.resize(poly.count);
    for (int y = std::max(band.y0, poly.y0); y <= std::min(band.y1 - 1, poly.y1); ++y)
      for (int x = poly.x0; x <= poly.x1; ++x) {
        const std::size_t i = static_cast<std::size_t>(y - band.y0) * w + static_cast<std::size_t>(x);
        if (state[i] == kFull) continue;
        ++band.pixel_visits;
        for (std::uint32_t k = 0; k < poly.count; ++k) local[k] = points[k] - glm::dvec2(x, y);  // pixel-local: small numbers
        if (state[i] == kUntouched) {
          if (square_inside(local.data(), poly.count)) {  // the common case inside a surface
            splat(x, y, nullptr, poly.shade);
            band.coverage[i] = 1.0;
            state[i] = kFull;
            parts[i] = 1;
            ++band.visible_parts;
            continue;
          }
          pieces[i].assign(1, raster::square_piece(0.0, 0.0, 1.0));
          state[i] = kPartial;
        }
        next.clear();
        for (const raster::ConvexPiece& piece : pieces[i]) {
          const raster::ConvexPiece visible = raster::subtract_convex(piece, local.data(), poly.count, kMinArea, next);
          if (visible.n == 0) continue;
          splat(x, y, &visible, poly.shade);
          band.coverage[i] += visible.area();
          parts[i] = static_cast<std::uint16_t>(std::min(parts[i] + 1, 65535));
          ++band.visible_parts;
        }
        pieces[i].swap(next);
        band.max_pieces = std::max<std::uint64_t>(band.max_pieces, pieces[i].size());
        if (pieces[i].empty()) state[i] = kFull;
      }
  }
  // What is still uncovered shows the background.
  for (int y = band.y0; y < band.y1; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y - band.y0) * w + static_cast<std::size_t>(x);
      if (state[i] == kUntouched) splat(x, y, nullptr, background);
      for (const raster::ConvexPiece& piece : pieces[i]) splat(x, y, &piece, background);
      band.edge[i] = state[i] != kUntouched && !(state[i] == kFull && parts[i] == 1);
    }
}

}  // namespace

CoverageImage render_exact_coverage(const Scene& scene, const Tree& tree, const Camera& camera,
                                    const ExactCoverageOptions& options, ExactCoverageStats* stats) {
  validate_filter(options.filter);
  SL_CHECK(tree.node_planes.size() == tree.nodes.size());
  ExactCoverageStats local;
  ExactCoverageStats& s = stats ? *stats : local;
  s = {};
  const auto start = Clock::now();
  {
    MemoryLedger own(0);
    MemoryLedger& ledger = options.ledger ? *options.ledger : own;
    // The image (colour, coverage, edge flags), each band's colour, state and first piece per
    // pixel (pixels may hold more pieces: that part is not known before), and the projected fragments.
    const std::uint64_t pixels = static_cast<std::uint64_t>(camera.width) * static_cast<std::uint64_t>(camera.height);
    const std::uint64_t per_pixel = 2 * sizeof(glm::dvec3) + sizeof(double) + 1 + 1 + 2 + sizeof(std::vector<raster::ConvexPiece>);
    ledger.reserve(pixels * per_pixel + tree.fragments.size() * (sizeof(ScreenPolygon) + 4 * sizeof(glm::dvec2)),
                   fmt::format("exact coverage of a {}x{} image", camera.width, camera.height), "image");
  }
  const ScreenFragments fragments = project_fragments(scene, tree, camera, options.cull, s);
  const FilterFootprint footprint(options.filter);
  const int width = camera.width, height = camera.height;

  // Bands of rows and the fragments each one meets, in order.
  const int band_count = (height + kBandRows - 1) / kBandRows;
  std::vector<std::vector<std::uint32_t>> band_polygons(static_cast<std::size_t>(band_count));
  for (std::uint32_t p = 0; p < fragments.polygons.size(); ++p)
    for (int b = fragments.polygons[p].y0 / kBandRows; b <= fragments.polygons[p].y1 / kBandRows; ++b)
      band_polygons[static_cast<std::size_t>(b)].push_back(p);
  std::vector<Band> bands(static_cast<std::size_t>(band_count));
  const glm::dvec3 background(background_linear());
  tbb::parallel_for(0, band_count, [&](int b) {
    Band& band = bands[static_cast<std::size_t>(b)];
    band.y0 = b * kBandRows, band.y1 = std::min(height, band.y0 + kBandRows);
    band.r0 = std::max(0, band.y0 - footprint.reach), band.r1 = std::min(height, band.y1 + footprint.reach);
    const std::size_t w = static_cast<std::size_t>(width);
    band.color.assign(static_cast<std::size_t>(band.r1 - band.r0) * w, glm::dvec3(0.0));
    band.coverage.assign(static_cast<std::size_t>(band.y1 - band.y0) * w, 0.0);
    band.edge.assign(band.coverage.size(), 0);
    BandPainter{fragments, footprint, width, height, band}.run(band_polygons[static_cast<std::size_t>(b)], background);
  });

  // Merge the bands in order, then divide by the filter's weight inside the image.
  CoverageImage image{width, height, std::vector<glm::dvec3>(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), glm::dvec3(0.0)),
                      {}, {}};
  for (const Band& band : bands) {
    const std::size_t offset = static_cast<std::size_t>(band.r0) * static_cast<std::size_t>(width);
    for (std::size_t i = 0; i < band.color.size(); ++i) image.color[offset + i] += band.color[i];
    image.coverage.insert(image.coverage.end(), band.coverage.begin(), band.coverage.end());
    image.edge.insert(image.edge.end(), band.edge.begin(), band.edge.end());
    s.pixel_visits += band.pixel_visits;
    s.visible_parts += band.visible_parts;
    s.max_pieces = std::max(s.max_pieces, band.max_pieces);
  }
  const int r = footprint.reach;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double weight = 0.0;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
          if (x - dx >= 0 && x - dx < width && y - dy >= 0 && y - dy < height) weight += footprint.square_weight(dx, dy);
      image.color[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] /= weight;
    }
  s.ms = elapsed_ms(start);
  return image;
}

}  // namespace sightline::bsp
