// Midpoint circles against an exact closest-pixel reference: in each column of the first octant
// the pixel nearest the circle, y = round(sqrt(r^2 - x^2)) computed with integer square roots.
#include "raster/circle_midpoint.hpp"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "raster2d_test_util.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::raster {
namespace {

using testing::Pixel;
using testing::pixels_of;

std::int64_t isqrt(std::int64_t n) {
  auto s = static_cast<std::int64_t>(std::sqrt(static_cast<double>(n)));
  while (s * s > n) --s;
  while ((s + 1) * (s + 1) <= n) ++s;
  return s;
}

// round(sqrt(n)): sqrt(n) > s + 1/2 <=> 4n > (2s + 1)^2 (never equal: one side is even).
std::int64_t rounded_sqrt(std::int64_t n) {
  const std::int64_t s = isqrt(n);
  return 4 * n > (2 * s + 1) * (2 * s + 1) ? s + 1 : s;
}

std::vector<Pixel> reference_octant(int r) {
  std::vector<Pixel> points;
  const std::int64_t r2 = std::int64_t{r} * r;
  for (std::int64_t x = 0; x * x <= r2; ++x) {
    const std::int64_t y = rounded_sqrt(r2 - x * x);
    if (x > y) break;
    points.emplace_back(static_cast<int>(x), static_cast<int>(y));
  }
  return points;
}

std::set<Pixel> reference_outline(int cx, int cy, int r) {
  std::set<Pixel> pixels;
  for (const auto& [x, y] : reference_octant(r))
    for (const int sx : {-1, 1})
      for (const int sy : {-1, 1}) {
        pixels.insert({cx + sx * x, cy + sy * y});
        pixels.insert({cx + sx * y, cy + sy * x});
      }
  return pixels;
}

std::map<Pixel, int> outline_counts(int cx, int cy, int r) {
  std::map<Pixel, int> counts;
  for_each_circle_pixel(cx, cy, r, [&](int x, int y) { ++counts[{x, y}]; });
  return counts;
}

TEST(CircleMidpoint, RadiusZeroIsOnePixelAndRadiusOneIsFourPixels) {
  EXPECT_EQ(outline_counts(3, 4, 0), (std::map<Pixel, int>{{{3, 4}, 1}}));
  EXPECT_EQ(outline_counts(0, 0, 1), (std::map<Pixel, int>{{{0, 1}, 1}, {{0, -1}, 1}, {{1, 0}, 1}, {{-1, 0}, 1}}));
}

TEST(CircleMidpoint, OctantStepsEqualTheExactClosestPixelForEveryRadiusUpTo2000) {
  for (int r = 0; r <= 2000; ++r) {
    std::vector<Pixel> got;
    for_each_circle_octant_point(r, [&](int x, int y) { got.emplace_back(x, y); });
    ASSERT_EQ(got, reference_octant(r)) << "r = " << r;
  }
}

TEST(CircleMidpoint, OctantStepsEqualTheExactClosestPixelForLargeRadii) {
  std::mt19937 rng(61);
  std::uniform_int_distribution<int> radius(2000, 1000000);
  for (int i = 0; i < 20 * sightline::testing::test_scale(); ++i) {
    const int r = radius(rng);
    std::vector<Pixel> got;
    for_each_circle_octant_point(r, [&](int x, int y) { got.emplace_back(x, y); });
    ASSERT_EQ(got, reference_octant(r)) << "r = " << r;
  }
}

TEST(CircleMidpoint, OutlineVisitsEachReferencePixelExactlyOnce) {
  for (int r = 0; r <= 300; ++r) {
    const std::map<Pixel, int> counts = outline_counts(-5, 9, r);
    std::set<Pixel> got;
    for (const auto& [pixel, count] : counts) {
      ASSERT_EQ(count, 1) << "r = " << r << " pixel (" << pixel.first << ", " << pixel.second << ")";
      got.insert(pixel);
    }
    ASSERT_EQ(got, reference_outline(-5, 9, r)) << "r = " << r;
  }
}

TEST(CircleMidpoint, OutlineIsEightWaySymmetric) {
  for (int r = 0; r <= 300; r += 7) {
    std::set<Pixel> got;
    for_each_circle_pixel(0, 0, r, [&](int x, int y) { got.insert({x, y}); });
    for (const auto& [x, y] : got) {
      for (const Pixel& image : {Pixel{-x, y}, Pixel{x, -y}, Pixel{y, x}, Pixel{-y, -x}})
        ASSERT_TRUE(got.contains(image)) << "r = " << r << ": (" << x << ", " << y << ") without its image";
    }
  }
}

// The disc's reference, row by row from the reference outline: row -> [cx - X, cx + X], X the
// largest |dx| of the outline in that row.
std::map<int, std::pair<int, int>> reference_disc_rows(int cx, int cy, int r) {
  std::map<int, int> half_width;
  for (const auto& [x, y] : reference_outline(cx, cy, r)) half_width[y] = std::max(half_width[y], std::abs(x - cx));
  std::map<int, std::pair<int, int>> rows;
  for (const auto& [y, w] : half_width) rows[y] = {cx - w, cx + w};
  return rows;
}

std::set<Pixel> reference_disc(int cx, int cy, int r) {
  std::set<Pixel> pixels;
  for (const auto& [y, span] : reference_disc_rows(cx, cy, r))
    for (int x = span.first; x <= span.second; ++x) pixels.insert({x, y});
  return pixels;
}

TEST(CircleMidpoint, DiscSpansCoverTheOutlineAndItsInsideEachRowOnce) {
  for (int r = 0; r <= 400; ++r) {
    std::map<int, std::pair<int, int>> rows;
    for_each_disc_span(4, -2, r, [&](int y, int x0, int x1) {
      EXPECT_TRUE(rows.emplace(y, std::pair{x0, x1}).second) << "r = " << r << ": row " << y << " twice";
    });
    ASSERT_EQ(rows, reference_disc_rows(4, -2, r)) << "r = " << r;
  }
}

TEST(CircleMidpoint, CanvasVersionsClipToTheCanvas) {
  const Rgba8 ink{255, 0, 0, 255};
  std::mt19937 rng(62);
  std::uniform_int_distribution<int> centre(-30, 70), radius(0, 60);
  for (int i = 0; i < 300; ++i) {
    const int cx = centre(rng), cy = centre(rng), r = radius(rng);
    for (const bool filled : {false, true}) {
      Canvas canvas = make_canvas(41, 37, {0, 0, 0, 255});
      const std::size_t written = filled ? fill_circle(canvas, cx, cy, r, ink) : draw_circle(canvas, cx, cy, r, ink);
      std::set<Pixel> expected;
      for (const Pixel& p : filled ? reference_disc(cx, cy, r) : reference_outline(cx, cy, r))
        if (canvas.contains(p.first, p.second)) expected.insert(p);
      ASSERT_EQ(pixels_of(canvas, ink), expected) << cx << ", " << cy << ", r " << r << (filled ? " filled" : "");
      EXPECT_EQ(written, expected.size());
    }
  }
}

}  // namespace
}  // namespace sightline::raster
