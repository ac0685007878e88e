// Scanline polygon fill against an exact point-in-polygon test at every pixel centre, under both
// rules, and against the triangle rasterizer's top-left rule.
#include "raster/polygon_fill.hpp"

#include <gtest/gtest.h>
#include <random>
#include <set>
#include <vector>

#include <sightline/error.hpp>
#include "raster/rasterize_triangle.hpp"
#include "raster/triangle_setup.hpp"
#include "raster2d_test_util.hpp"
#include "raster_test_util.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::raster {
namespace {

using testing::Int128;
using testing::Pixel;

constexpr std::int64_t kUnit = 256;  // snapped units per pixel

// Exact winding number of the centre of pixel (x, y), nudged right by e and down by e^2 (the
// top-left rule): crossings of edges active at the centre's row (top inclusive, bottom exclusive)
// that lie at or left of the centre.
int reference_winding(const std::vector<std::pair<std::int64_t, std::int64_t>>& v, int x, int y) {
  const std::int64_t sx = (2 * std::int64_t{x} + 1) * kUnit / 2, sy = (2 * std::int64_t{y} + 1) * kUnit / 2;
  int winding = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    auto [ax, ay] = v[i];
    auto [bx, by] = v[(i + 1) % v.size()];
    if (ay == by) continue;
    const int wind = by > ay ? 1 : -1;
    if (by < ay) {
      std::swap(ax, bx);
      std::swap(ay, by);
    }
    if (sy < ay || sy >= by) continue;
    // Crossing x <= sx  <=>  (sy - ay) (bx - ax) <= (sx - ax) (by - ay).
    if (Int128{sy - ay} * (bx - ax) <= Int128{sx - ax} * (by - ay)) winding += wind;
  }
  return winding;
}

std::set<Pixel> reference_fill(const std::vector<glm::dvec2>& points, FillRule rule, int width, int height) {
  std::vector<std::pair<std::int64_t, std::int64_t>> v;
  for (const glm::dvec2& p : points) v.push_back(snap_polygon_vertex(p));
  std::set<Pixel> inside;
  if (points.size() < 3) return inside;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int w = reference_winding(v, x, y);
      if (rule == FillRule::EvenOdd ? (w & 1) != 0 : w != 0) inside.insert({x, y});
    }
  return inside;
}

// The fill's pixels, checking that spans are ordered, disjoint and maximal on the way.
std::set<Pixel> scanline_fill(const std::vector<glm::dvec2>& points, FillRule rule, int width, int height) {
  std::set<Pixel> pixels;
  int last_y = -1, last_x = -1;
  for_each_polygon_span(points, rule, width, height, [&](int y, int x0, int x1) {
    EXPECT_TRUE(x0 <= x1 && x0 >= 0 && x1 < width && y >= 0 && y < height);
    EXPECT_TRUE(y > last_y || (y == last_y && x0 > last_x + 1)) << "span out of order or not maximal at row " << y;
    last_y = y;
    last_x = x1;
    for (int x = x0; x <= x1; ++x) pixels.insert({x, y});
  });
  return pixels;
}

void expect_fill(const std::vector<glm::dvec2>& points, int width, int height, const std::string& what) {
  for (const FillRule rule : {FillRule::EvenOdd, FillRule::NonZero})
    ASSERT_EQ(scanline_fill(points, rule, width, height), reference_fill(points, rule, width, height))
        << what << (rule == FillRule::EvenOdd ? " even-odd" : " non-zero");
}

TEST(PolygonFill, SquareThroughPixelCentresKeepsItsTopAndLeftSides) {
  // Centres at 1.5 and 2.5 are in, 3.5 (the right and bottom sides) out.
  const std::vector<glm::dvec2> square{{1.5, 1.5}, {3.5, 1.5}, {3.5, 3.5}, {1.5, 3.5}};
  EXPECT_EQ(scanline_fill(square, FillRule::EvenOdd, 8, 8), (std::set<Pixel>{{1, 1}, {2, 1}, {1, 2}, {2, 2}}));
  std::vector<glm::dvec2> reversed(square.rbegin(), square.rend());
  EXPECT_EQ(scanline_fill(reversed, FillRule::NonZero, 8, 8), (std::set<Pixel>{{1, 1}, {2, 1}, {1, 2}, {2, 2}}));
}

TEST(PolygonFill, RulesDifferOnlyWhereTheWindingIsEvenAndNonZero) {
  // A pentagram: the centre pentagon winds twice.
  std::vector<glm::dvec2> star;
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * 3.14159265358979 * (2 * k) / 5.0;
    star.push_back({20.0 + 18.0 * std::sin(a), 20.0 - 18.0 * std::cos(a)});
  }
  const auto even_odd = scanline_fill(star, FillRule::EvenOdd, 40, 40);
  const auto non_zero = scanline_fill(star, FillRule::NonZero, 40, 40);
  EXPECT_TRUE(non_zero.contains({20, 20}));
  EXPECT_FALSE(even_odd.contains({20, 20}));
  for (const Pixel& p : even_odd) EXPECT_TRUE(non_zero.contains(p));
  expect_fill(star, 40, 40, "pentagram");
}

TEST(PolygonFill, EqualsExactPointInPolygonOnRandomPolygonsOnAHalfPixelGrid) {
  // Vertices on a half-pixel grid: many lie on pixel centres and scanlines, many edges are
  // horizontal or vertical or pass through centres, some vertices repeat.
  std::mt19937 rng(71);
  std::uniform_int_distribution<int> half(-8, 2 * 24 + 8), count(3, 12);
  for (int i = 0; i < 400 * sightline::testing::test_scale(); ++i) {
    std::vector<glm::dvec2> points(static_cast<std::size_t>(count(rng)));
    for (glm::dvec2& p : points) p = {0.5 * half(rng), 0.5 * half(rng)};
    expect_fill(points, 24, 20, "half-grid polygon " + std::to_string(i));
  }
}

TEST(PolygonFill, EqualsExactPointInPolygonOnRandomSubpixelPolygons) {
  std::mt19937 rng(72);
  std::uniform_int_distribution<int> fixed(-10 * 256, 50 * 256), count(3, 30);
  for (int i = 0; i < 300 * sightline::testing::test_scale(); ++i) {
    std::vector<glm::dvec2> points(static_cast<std::size_t>(count(rng)));
    for (glm::dvec2& p : points) p = {fixed(rng) / 256.0, fixed(rng) / 256.0};
    expect_fill(points, 40, 36, "subpixel polygon " + std::to_string(i));
  }
}

TEST(PolygonFill, EqualsExactPointInPolygonWhenEveryEdgeCrossesMany) {
  // Hundreds of random vertices: each row's crossings change order everywhere, past the insertion
  // sort's budget, so the stable sort finishes the rows (the fill stays linear-logarithmic a row).
  std::mt19937 rng(73);
  std::uniform_int_distribution<int> fixed(-4 * 256, 44 * 256);
  for (int i = 0; i < 6; ++i) {
    std::vector<glm::dvec2> points(300 + 100 * static_cast<std::size_t>(i));
    for (glm::dvec2& p : points) p = {fixed(rng) / 256.0, fixed(rng) / 256.0};
    expect_fill(points, 40, 36, "crossing polygon " + std::to_string(i));
  }
}

TEST(PolygonFill, HandlesCollinearRunsSpikesAndRectilinearPolygons) {
  std::mt19937 rng(73);
  std::uniform_int_distribution<int> grid(0, 12);
  for (int i = 0; i < 300; ++i) {
    // A staircase-like rectilinear polygon with extra points inserted along its edges.
    std::vector<glm::dvec2> points;
    double x = 0.5 * grid(rng), y = 0.5 * grid(rng);
    for (int k = 0; k < 8; ++k) {
      const double nx = k % 2 ? x : 0.5 * grid(rng) * 2.5, ny = k % 2 ? 0.5 * grid(rng) * 2.5 : y;
      points.push_back({x, y});
      points.push_back({(x + nx) / 2, (y + ny) / 2});  // collinear midpoint
      x = nx;
      y = ny;
    }
    points.push_back({x, points.front().y});
    // A zero-area spike out and back along a scanline.
    points.push_back({x + 3.0, points.front().y});
    points.push_back({x, points.front().y});
    expect_fill(points, 32, 32, "rectilinear " + std::to_string(i));
  }
}

TEST(PolygonFill, LargeAndOffCanvasCoordinatesAreClippedExactly) {
  std::mt19937 rng(74);
  std::uniform_real_distribution<double> coordinate(-3000.0, 3000.0);
  for (int i = 0; i < 100; ++i) {
    std::vector<glm::dvec2> points(5);
    for (glm::dvec2& p : points) p = {std::ldexp(std::nearbyint(std::ldexp(coordinate(rng), 8)), -8),
                                      std::ldexp(std::nearbyint(std::ldexp(coordinate(rng), 8)), -8)};
    expect_fill(points, 30, 25, "large polygon " + std::to_string(i));
  }
}

TEST(PolygonFill, SnapsVerticesToTheRasterizerGrid) {
  // 0.1 is not dyadic: the fill uses the nearest 1/256, exactly like the triangle rasterizer.
  const std::vector<glm::dvec2> a{{0.1, 0.3}, {10.7, 2.2}, {4.9, 9.95}};
  std::vector<glm::dvec2> snapped;
  for (const glm::dvec2& p : a) {
    const auto [x, y] = snap_polygon_vertex(p);
    snapped.push_back({static_cast<double>(x) / 256.0, static_cast<double>(y) / 256.0});
  }
  EXPECT_EQ(scanline_fill(a, FillRule::EvenOdd, 12, 12), scanline_fill(snapped, FillRule::EvenOdd, 12, 12));
}

TEST(PolygonFill, MatchesTheTriangleRasterizerTopLeftRule) {
  // Same triangles through both paths: the scanline fill and the fixed-point edge functions with
  // their top-left biases must choose the same centres, including those exactly on edges.
  constexpr int kSize = 32;
  const ScreenMapping mapping = make_screen_mapping(kSize, kSize, kPolygonSubpixelBits);
  std::mt19937 rng(75);
  std::uniform_int_distribution<int> half(-4, 2 * kSize + 4), fine(-4 * 256, (kSize + 4) * 256);
  for (int i = 0; i < 2000 * sightline::testing::test_scale(); ++i) {
    std::array<glm::dvec2, 3> tri;
    for (glm::dvec2& p : tri) p = i % 2 ? glm::dvec2{0.5 * half(rng), 0.5 * half(rng)} : glm::dvec2{fine(rng) / 256.0, fine(rng) / 256.0};
    std::set<Pixel> rasterized;
    TriangleSetup setup;
    const std::array<ClipPoint, 3> clip{testing::at_pixel(tri[0].x, tri[0].y, mapping),
                                        testing::at_pixel(tri[1].x, tri[1].y, mapping),
                                        testing::at_pixel(tri[2].x, tri[2].y, mapping)};
    if (setup_triangle(clip, mapping, setup))
      for_each_covered_pixel(setup, mapping, [&](int x, int y, std::int64_t, std::int64_t, std::int64_t) {
        rasterized.insert({x, y});
      });
    const std::vector<glm::dvec2> polygon(tri.begin(), tri.end());
    ASSERT_EQ(scanline_fill(polygon, FillRule::NonZero, kSize, kSize), rasterized) << "triangle " << i;
  }
}

TEST(PolygonFill, RejectsNonFiniteAndHugeCoordinates) {
  const std::vector<glm::dvec2> nan_polygon{{0, 0}, {std::nan(""), 1}, {2, 2}};
  const std::vector<glm::dvec2> huge{{0, 0}, {1e9, 1}, {2, 2}};
  const auto ignore = [](int, int, int) {};
  EXPECT_THROW(for_each_polygon_span(nan_polygon, FillRule::EvenOdd, 8, 8, ignore), Error);
  EXPECT_THROW(for_each_polygon_span(huge, FillRule::EvenOdd, 8, 8, ignore), Error);
}

TEST(PolygonFill, CanvasFillWritesExactlyTheSpans) {
  Canvas canvas = make_canvas(20, 20, {0, 0, 0, 255});
  const Rgba8 ink{0, 255, 0, 255};
  const std::vector<glm::dvec2> points{{1.5, 1}, {30, 5.25}, {10, 40}};
  const PolygonFillStats stats = fill_polygon(canvas, points, FillRule::EvenOdd, ink);
  const std::set<Pixel> expected = reference_fill(points, FillRule::EvenOdd, 20, 20);
  EXPECT_EQ(testing::pixels_of(canvas, ink), expected);
  EXPECT_EQ(stats.pixels, expected.size());
}

}  // namespace
}  // namespace sightline::raster
