#include "bsp/exact_coverage.hpp"
#include "core/clock.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <chrono>
#include <cmath>
#include <tbb/parallel_for.h>

#include "core/invariant.hpp"
#include "core/composite.hpp"
#include "bsp/screen_fragments_p.hpp"
#include "bsp/uncovered_sweep_p.hpp"

namespace sightline::bsp {
namespace {

using Clock = StageClock;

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

  void run(const std::vector<std::uint32_t>& polygons, const glm::dvec3& background);
};

void BandPainter::run(const std::vector<std::uint32_t>& polygons, const glm::dvec3& background) {
  const std::size_t w = static_cast<std::size_t>(width);
  const auto index = [&](int x, int y) { return static_cast<std::size_t>(y - band.y0) * w + static_cast<std::size_t>(x); };
  SweepCounters counters;
  sweep_uncovered(
      fragments, polygons, band.y0, band.y1, width, counters,
      [&](std::size_t k, int x, int y, const raster::ConvexPiece* part) {
        splat(x, y, part, fragments.polygons[polygons[k]].shade);
        band.coverage[index(x, y)] += part ? part->area() : 1.0;
      },
      [&](int x, int y, const PixelRemainder& rest) {  // what is still uncovered shows the background
        if (rest.untouched) splat(x, y, nullptr, background);
        for (const raster::ConvexPiece& piece : *rest.pieces) splat(x, y, &piece, background);
        band.edge[index(x, y)] = !rest.untouched && !rest.single_full;
      });
  band.pixel_visits = counters.pixel_visits;
  band.visible_parts = counters.visible_parts;
  band.max_pieces = counters.max_pieces;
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
  const std::vector<std::vector<std::uint32_t>> band_polygons = band_polygon_lists(fragments, height);
  const int band_count = static_cast<int>(band_polygons.size());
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
