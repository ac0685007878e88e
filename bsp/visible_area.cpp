#include "bsp/visible_area.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tbb/parallel_for.h>

#include "bsp/screen_fragments_p.hpp"
#include "bsp/uncovered_sweep_p.hpp"
#include "core/clock.hpp"
#include "core/invariant.hpp"
#include "core/view_transform.hpp"

namespace sightline::bsp {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Area a clip of a pixel piece by an m-edged fragment may lose, per edge (see the header).
constexpr double kPieceErrorPerEdge = 4.2e-14;

// Neumaier's compensated sum: the error stays about one rounding of the total, however many
// parts are added (a triangle may have thousands of partial pixels).
struct CompensatedSum {
  double sum = 0.0, carry = 0.0;
  void add(double v) {
    const double t = sum + v;
    carry += std::abs(sum) >= std::abs(v) ? (sum - t) + v : (v - t) + sum;
    sum = t;
  }
  double value() const { return sum + carry; }
};

// Pixel coordinates -> the view plane at depth 1 (camera axes: right, up, forward = 1).
struct ViewPlane {
  double ax = 1.0, bx = 0.0, ay = 1.0, by = 0.0;  // X = ax px + bx, Y = ay py + by

  explicit ViewPlane(const ViewTransform& v)
      : ax(2.0 / (v.width * v.scale_x)), bx((-1.0 - v.shift_x) / v.scale_x),
        ay(-2.0 / (v.height * v.scale_y)), by((1.0 - v.shift_y) / v.scale_y) {}

  // Solid angle of the convex polygon p (pixel-local to pixel (x, y), n >= 3) seen from the eye,
  // by Van Oosterom and Strackee's formula on the fan from p[0]. The triple product of the fan
  // triangle (a, b, c) is a . ((b - a) x (c - a)) = ax ay cross(p1 - p0, p2 - p0), since the
  // rays' depth is 1: it is taken from the small local differences, never from near-parallel rays.
  double solid_angle(const glm::dvec2* p, std::uint32_t n, int x, int y) const {
    const auto ray = [&](const glm::dvec2& q) { return glm::dvec3(ax * (x + q.x) + bx, ay * (y + q.y) + by, 1.0); };
    const glm::dvec3 a = ray(p[0]);
    const double la = glm::length(a), scale = std::abs(ax * ay);
    glm::dvec3 b = ray(p[1]);
    double lb = glm::length(b), total = 0.0;
    for (std::uint32_t k = 2; k < n; ++k) {
      const glm::dvec3 c = ray(p[k]);
      const double lc = glm::length(c);
      const glm::dvec2 e1 = p[k - 1] - p[0], e2 = p[k] - p[0];
      const double triple = scale * std::abs(e1.x * e2.y - e1.y * e2.x);
      const double denominator = la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
      total += 2.0 * std::atan2(triple, denominator);
      b = c, lb = lc;
    }
    return total;
  }
};

// One band's sums, per entry of its polygon list.
struct BandSums {
  std::vector<CompensatedSum> area, solid;
  SweepCounters counters;
};

void sweep_band(const ScreenFragments& fragments, const std::vector<std::uint32_t>& polygons, int y0, int y1, int width,
                const ViewPlane* plane, BandSums& sums) {
  static const raster::ConvexPiece kSquare = raster::square_piece(0.0, 0.0, 1.0);
  sums.area.assign(polygons.size(), {});
  sums.solid.assign(plane ? polygons.size() : 0, {});
  sweep_uncovered(
      fragments, polygons, y0, y1, width, sums.counters,
      [&](std::size_t k, int x, int y, const raster::ConvexPiece* part) {
        const raster::ConvexPiece& p = part ? *part : kSquare;
        sums.area[k].add(part ? part->area() : 1.0);
        if (plane) sums.solid[k].add(plane->solid_angle(p.v.data(), p.n, x, y));
      },
      [](int, int, const PixelRemainder&) {});
}

// B of the header comment, without the piece term (that one needs the sweep's counters).
double edge_error_bound(const ScreenFragments& fragments) {
  double bound = fragments.unlisted_error_px2;
  for (const ScreenPolygon& p : fragments.polygons)
    bound += p.edge_error_px * p.image_perimeter_px + kPi * p.edge_error_px * p.edge_error_px * p.count;
  return bound;
}

}  // namespace

VisibleAreas compute_visible_areas(const Scene& scene, const Tree& tree, const Camera& camera,
                                   const VisibleAreaOptions& options, ExactCoverageStats* stats) {
  SL_CHECK(tree.node_planes.size() == tree.nodes.size());
  ExactCoverageStats local;
  ExactCoverageStats& s = stats ? *stats : local;
  s = {};
  const auto start = StageClock::now();
  const ScreenFragments fragments = project_fragments(scene, tree, camera, options.cull, s);
  const ViewPlane plane(make_view_transform(camera));

  // Sweep the bands on all threads, each into sums per entry of its own polygon list.
  const std::vector<std::vector<std::uint32_t>> band_polygons = band_polygon_lists(fragments, camera.height);
  std::vector<BandSums> bands(band_polygons.size());
  tbb::parallel_for(std::size_t{0}, bands.size(), [&](std::size_t b) {
    const int y0 = static_cast<int>(b) * kBandRows;
    sweep_band(fragments, band_polygons[b], y0, std::min(camera.height, y0 + kBandRows), camera.width,
               options.solid_angle ? &plane : nullptr, bands[b]);
  });

  // Merge the bands in order into sums per triangle, so the result does not depend on threads.
  std::vector<CompensatedSum> area(scene.triangles.size()), solid(options.solid_angle ? scene.triangles.size() : 0);
  std::uint64_t clip_edges = 0;
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const BandSums& sums = bands[b];
    for (std::size_t k = 0; k < band_polygons[b].size(); ++k) {
      const std::uint32_t t = fragments.polygons[band_polygons[b][k]].triangle;
      area[t].add(sums.area[k].value());
      if (options.solid_angle) solid[t].add(sums.solid[k].value());
    }
    s.pixel_visits += sums.counters.pixel_visits;
    s.visible_parts += sums.counters.visible_parts;
    s.max_pieces = std::max(s.max_pieces, sums.counters.max_pieces);
    clip_edges += sums.counters.clip_edges;
  }

  // The sparse result, by increasing id.
  VisibleAreas out;
  CompensatedSum covered;
  for (std::uint32_t t = 0; t < area.size(); ++t) {
    const double a = area[t].value();
    if (!(a > 0.0)) continue;
    out.triangles.push_back({t, a, options.solid_angle ? solid[t].value() : 0.0});
    covered.add(a);
  }
  out.covered_px2 = covered.value();
  out.error_bound_px2 = edge_error_bound(fragments) + kPieceErrorPerEdge * static_cast<double>(clip_edges);
  s.ms = elapsed_ms(start);
  return out;
}

}  // namespace sightline::bsp
