#include "raster/triangle_setup.hpp"

#include <gtest/gtest.h>
#include <random>

#include "raster/rasterize_triangle.hpp"
#include "raster_test_util.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::raster {
namespace {

using testing::at_pixel;
using testing::count_coverage;

constexpr int kSize = 64;

// Vertices of a (n+1) x (n+1) grid over [lo, hi]^2; interior vertices optionally jittered.
std::vector<std::array<double, 2>> grid_vertices(int n, double lo, double hi, double jitter, std::mt19937& rng) {
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  std::vector<std::array<double, 2>> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double x = lo + (hi - lo) * i / n, y = lo + (hi - lo) * j / n;
      if (i > 0 && i < n && j > 0 && j < n && jitter > 0) {
        x += offset(rng);
        y += offset(rng);
      }
      v.push_back({x, y});
    }
  return v;
}

// Rasterizes the grid's 2 n^2 triangles (random winding, random diagonal) and checks that every
// pixel centre inside [lo, hi)^2 is covered exactly once and every other pixel never.
void expect_grid_watertight(int n, double lo, double hi, double jitter, unsigned seed, int subpixel_bits) {
  std::mt19937 rng(seed);
  const ScreenMapping m = make_screen_mapping(kSize, kSize, subpixel_bits);
  const auto v = grid_vertices(n, lo, hi, jitter, rng);
  std::vector<int> counts(kSize * kSize, 0);
  const auto p = [&](int i, int j) { return at_pixel(v[j * (n + 1) + i][0], v[j * (n + 1) + i][1], m); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const bool diagonal = rng() & 1;
      std::array<ClipPoint, 3> t0 = diagonal ? std::array{p(i, j), p(i + 1, j), p(i + 1, j + 1)}
                                             : std::array{p(i, j), p(i + 1, j), p(i, j + 1)};
      std::array<ClipPoint, 3> t1 = diagonal ? std::array{p(i, j), p(i + 1, j + 1), p(i, j + 1)}
                                             : std::array{p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)};
      if (rng() & 1) std::swap(t0[1], t0[2]);  // winding must not matter
      if (rng() & 1) std::swap(t1[1], t1[2]);
      count_coverage(t0, m, counts);
      count_coverage(t1, m, counts);
    }
  // The outer boundary as the rasterizer sees it: snapped to 2^-S pixel (from the image centre).
  const auto snapped = [&](double coordinate) {
    return std::nearbyint(std::ldexp(coordinate - kSize / 2, subpixel_bits)) / std::ldexp(1.0, subpixel_bits) + kSize / 2;
  };
  lo = snapped(lo);
  hi = snapped(hi);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      // Boundary centres follow the top-left rule: the top and left sides are in, the others out.
      const int expected = (cx >= lo && cx < hi && cy >= lo && cy < hi) ? 1 : 0;
      ASSERT_EQ(counts[y * kSize + x], expected) << "pixel (" << x << ", " << y << ") seed " << seed;
    }
}

TEST(TriangleSetup, GridThroughPixelCentresCoversEachCentreExactlyOnce) {
  // Grid lines at x = 4.5, 8.5, ...: every shared edge, horizontal, vertical or diagonal,
  // passes exactly through pixel centres.
  expect_grid_watertight(14, 4.5, 60.5, 0.0, 1, kDefaultSubpixelBits);
}

TEST(TriangleSetup, JitteredGridIsWatertightAtEverySubpixelPrecision) {
  for (int bits : {1, 4, 8, 12, 16})
    for (unsigned seed = 1; seed <= static_cast<unsigned>(3 * sightline::testing::test_scale()); ++seed)
      expect_grid_watertight(9, 3.3, 59.7, 2.0, seed, bits);
}

TEST(TriangleSetup, FanAroundAPixelCentreCoversEachCentreOnce) {
  // Spokes from the centre pixel (32.5, 32.5) to rim points at pixel centres: every spoke passes
  // through pixel centres at integer steps.
  const ScreenMapping m = make_screen_mapping(kSize, kSize, kDefaultSubpixelBits);
  const std::array<std::array<int, 2>, 8> rim{{{20, 0}, {20, 10}, {5, 20}, {-10, 20}, {-20, 3}, {-20, -20}, {0, -20}, {15, -15}}};
  std::vector<int> counts(kSize * kSize, 0);
  const ClipPoint centre = at_pixel(32.5, 32.5, m);
  for (std::size_t k = 0; k < rim.size(); ++k) {
    const auto& a = rim[k];
    const auto& b = rim[(k + 1) % rim.size()];
    count_coverage({centre, at_pixel(32.5 + a[0], 32.5 + a[1], m), at_pixel(32.5 + b[0], 32.5 + b[1], m)}, m, counts);
  }
  // The spokes' interior pixels, including the centre itself, are covered exactly once.
  EXPECT_EQ(counts[32 * kSize + 32], 1);
  for (const auto& a : rim)
    for (int s = 1; s < 5; ++s) {
      const int x = 32 + a[0] * s / 5, y = 32 + a[1] * s / 5;
      if ((a[0] * s) % 5 == 0 && (a[1] * s) % 5 == 0) {
        EXPECT_EQ(counts[y * kSize + x], 1) << x << "," << y;
      }
    }
  for (int c : counts) EXPECT_LE(c, 1);
}

TEST(TriangleSetup, TopLeftRuleKeepsTopAndLeftEdgesOnly) {
  // Square [8.5, 16.5]^2 split on its diagonal; its four sides pass through pixel centres.
  const ScreenMapping m = make_screen_mapping(kSize, kSize, kDefaultSubpixelBits);
  std::vector<int> counts(kSize * kSize, 0);
  const ClipPoint a = at_pixel(8.5, 8.5, m), b = at_pixel(16.5, 8.5, m), c = at_pixel(16.5, 16.5, m),
                  d = at_pixel(8.5, 16.5, m);
  count_coverage({a, b, c}, m, counts);
  count_coverage({a, c, d}, m, counts);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      // Top row (y = 8) and left column (x = 8) are in; bottom row 16 and right column 16 are out.
      const int expected = (x >= 8 && x < 16 && y >= 8 && y < 16) ? 1 : 0;
      ASSERT_EQ(counts[y * kSize + x], expected) << x << "," << y;
    }
}

TEST(TriangleSetup, ZeroAreaAfterSnappingIsRejected) {
  const ScreenMapping m = make_screen_mapping(kSize, kSize, kDefaultSubpixelBits);
  TriangleSetup setup;
  EXPECT_FALSE(setup_triangle({at_pixel(1, 1, m), at_pixel(10, 10, m), at_pixel(20, 20, m)}, m, setup));
  // Two vertices closer than half a sub-pixel unit snap together.
  EXPECT_FALSE(setup_triangle({at_pixel(1, 1, m), at_pixel(1 + 1e-4, 1, m), at_pixel(1, 1 + 1e-4, m)}, m, setup));
}

TEST(TriangleSetup, EdgeFunctionsSumToTwiceTheAreaEverywhere) {
  const ScreenMapping m = make_screen_mapping(kSize, kSize, 8);
  TriangleSetup t;
  ASSERT_TRUE(setup_triangle({at_pixel(3.1, 50.7, m), at_pixel(40.2, 2.9, m), at_pixel(60.3, 61.1, m)}, m, t));
  for (int y = 0; y < kSize; y += 7)
    for (int x = 0; x < kSize; x += 5) {
      const std::int64_t px = sample_x(x, m), py = sample_y(y, m);
      EXPECT_EQ(t.edge(0, px, py) + t.edge(1, px, py) + t.edge(2, px, py), t.area2);
    }
}

TEST(TriangleSetup, PixelBoundsAreClampedToTheImage) {
  const ScreenMapping m = make_screen_mapping(kSize, kSize, 8);
  TriangleSetup t;
  ASSERT_TRUE(setup_triangle({at_pixel(-100, -100, m), at_pixel(300, -100, m), at_pixel(-100, 300, m)}, m, t));
  EXPECT_EQ(t.min_x, 0);
  EXPECT_EQ(t.min_y, 0);
  EXPECT_EQ(t.max_x, kSize - 1);
  EXPECT_EQ(t.max_y, kSize - 1);
  std::vector<int> counts(kSize * kSize, 0);
  count_coverage({at_pixel(-100, -100, m), at_pixel(300, -100, m), at_pixel(-100, 300, m)}, m, counts);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) EXPECT_EQ(counts[y * kSize + x], (x + 0.5) + (y + 0.5) < 200 ? 1 : 0);
}

}  // namespace
}  // namespace sightline::raster
