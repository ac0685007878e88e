// Midpoint and DDA lines against the exact closest-pixel reference, computed with integer
// arithmetic per major coordinate.
#include "raster/line_midpoint.hpp"

#include <algorithm>
#include <cstdlib>
#include <gtest/gtest.h>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "raster/line_dda.hpp"
#include "raster2d_test_util.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::raster {
namespace {

using testing::floor_div_positive;
using testing::Int128;
using testing::Pixel;
using testing::pixels_of;
using Pixels = std::vector<Pixel>;

// The minor coordinate nearest the exact line at major coordinate u, ties to the smaller one:
// v = (v0 du + (u - u0) dv) / du exactly, rounded by comparing twice the remainder with du.
std::int64_t nearest_minor(std::int64_t u0, std::int64_t v0, std::int64_t du, std::int64_t dv, std::int64_t u) {
  if (du < 0) {
    du = -du;
    dv = -dv;
  }
  const Int128 num = static_cast<Int128>(v0) * du + static_cast<Int128>(u - u0) * dv;
  const Int128 floor_v = floor_div_positive(num, du);
  const Int128 twice_rest = 2 * (num - floor_v * du);
  return static_cast<std::int64_t>(twice_rest > du ? floor_v + 1 : floor_v);  // == du: a tie, keep the smaller
}

bool x_major(int x0, int y0, int x1, int y1) {
  return std::llabs(std::int64_t{x1} - x0) >= std::llabs(std::int64_t{y1} - y0);
}

// Pixel at major coordinate u of the line, in (x, y).
Pixel reference_pixel(int x0, int y0, int x1, int y1, std::int64_t u) {
  if (x0 == x1 && y0 == y1) return {x0, y0};
  if (x_major(x0, y0, x1, y1))
    return {static_cast<int>(u), static_cast<int>(nearest_minor(x0, y0, std::int64_t{x1} - x0, std::int64_t{y1} - y0, u))};
  return {static_cast<int>(nearest_minor(y0, x0, std::int64_t{y1} - y0, std::int64_t{x1} - x0, u)), static_cast<int>(u)};
}

// The whole reference line, first endpoint to second.
Pixels reference_line(int x0, int y0, int x1, int y1) {
  const bool xm = x_major(x0, y0, x1, y1);
  const std::int64_t u0 = xm ? x0 : y0, u1 = xm ? x1 : y1;
  const std::int64_t step = u1 >= u0 ? 1 : -1;
  Pixels pixels;
  for (std::int64_t u = u0;; u += step) {
    pixels.push_back(reference_pixel(x0, y0, x1, y1, u));
    if (u == u1) break;
  }
  return pixels;
}

Pixels midpoint_line(int x0, int y0, int x1, int y1) {
  Pixels pixels;
  for_each_midpoint_line_pixel(x0, y0, x1, y1, [&](int x, int y) { pixels.emplace_back(x, y); });
  return pixels;
}

template <class Real>
Pixels dda_line(int x0, int y0, int x1, int y1) {
  Pixels pixels;
  for_each_dda_line_pixel<Real>(x0, y0, x1, y1, [&](int x, int y) { pixels.emplace_back(x, y); });
  return pixels;
}

TEST(LineMidpoint, TieGoesToTheSmallerMinorCoordinateInBothDirections) {
  // (0,0)-(2,1) passes through (1, 0.5): the upper pixel (1, 0) wins, whichever end is first.
  EXPECT_EQ(midpoint_line(0, 0, 2, 1), (Pixels{{0, 0}, {1, 0}, {2, 1}}));
  EXPECT_EQ(midpoint_line(2, 1, 0, 0), (Pixels{{2, 1}, {1, 0}, {0, 0}}));
  // Steep: (0,0)-(1,2) passes through (0.5, 1): the left pixel (0, 1) wins.
  EXPECT_EQ(midpoint_line(0, 0, 1, 2), (Pixels{{0, 0}, {0, 1}, {1, 2}}));
  EXPECT_EQ(midpoint_line(1, 2, 0, 0), (Pixels{{1, 2}, {0, 1}, {0, 0}}));
  // Going up: (0,1)-(2,0) through (1, 0.5): again the upper pixel.
  EXPECT_EQ(midpoint_line(0, 1, 2, 0), (Pixels{{0, 1}, {1, 0}, {2, 0}}));
}

TEST(LineMidpoint, SinglePointAndAxisLinesIncludeBothEndpoints) {
  EXPECT_EQ(midpoint_line(5, -3, 5, -3), (Pixels{{5, -3}}));
  EXPECT_EQ(midpoint_line(0, 0, 3, 0), (Pixels{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_EQ(midpoint_line(0, 0, 0, -2), (Pixels{{0, 0}, {0, -1}, {0, -2}}));
  EXPECT_EQ(midpoint_line(0, 0, -2, 2), (Pixels{{0, 0}, {-1, 1}, {-2, 2}}));
}

TEST(LineMidpoint, EqualsTheExactReferenceInEveryOctant) {
  // Every direction from a centre to a square ring of radius up to 24: all octants, all slopes,
  // every kind of tie.
  for (int d = 1; d <= 24; ++d)
    for (int t = -d; t <= d; ++t)
      for (const Pixel& end : {Pixel{d, t}, Pixel{-d, t}, Pixel{t, d}, Pixel{t, -d}}) {
        const int x1 = 7 + end.first, y1 = -3 + end.second;
        ASSERT_EQ(midpoint_line(7, -3, x1, y1), reference_line(7, -3, x1, y1)) << "to (" << x1 << ", " << y1 << ")";
      }
}

TEST(LineMidpoint, EqualsTheExactReferenceOnRandomLines) {
  std::mt19937 rng(51);
  for (const int range : {8, 100, 3000}) {
    std::uniform_int_distribution<int> coordinate(-range, range);
    for (int i = 0; i < 2000 * sightline::testing::test_scale(); ++i) {
      const int x0 = coordinate(rng), y0 = coordinate(rng), x1 = coordinate(rng), y1 = coordinate(rng);
      ASSERT_EQ(midpoint_line(x0, y0, x1, y1), reference_line(x0, y0, x1, y1))
          << "(" << x0 << ", " << y0 << ") -> (" << x1 << ", " << y1 << ")";
    }
  }
}

TEST(LineMidpoint, ReversedLineSetsTheSamePixels) {
  std::mt19937 rng(52);
  std::uniform_int_distribution<int> coordinate(-200, 200);
  for (int i = 0; i < 1000; ++i) {
    const int x0 = coordinate(rng), y0 = coordinate(rng), x1 = coordinate(rng), y1 = coordinate(rng);
    Pixels forward = midpoint_line(x0, y0, x1, y1), backward = midpoint_line(x1, y1, x0, y0);
    std::reverse(backward.begin(), backward.end());
    ASSERT_EQ(forward, backward);
  }
}

// The canvas version sets exactly the reference pixels that are on the canvas, and nothing else.
void expect_canvas_line(int x0, int y0, int x1, int y1, int width, int height) {
  Canvas canvas = make_canvas(width, height, {0, 0, 0, 255});
  const Rgba8 ink{255, 255, 255, 255};
  const std::size_t written = draw_line_midpoint(canvas, x0, y0, x1, y1, ink);
  // Reference pixels on the canvas, per major coordinate on it (the line may be astronomically long).
  std::set<Pixel> expected;
  const bool xm = !(x0 == x1 && y0 == y1) && x_major(x0, y0, x1, y1);
  const std::int64_t u0 = xm ? x0 : y0, u1 = xm ? x1 : y1;
  const std::int64_t lo = std::max<std::int64_t>(std::min(u0, u1), 0);
  const std::int64_t hi = std::min<std::int64_t>(std::max(u0, u1), (xm ? width : height) - 1);
  for (std::int64_t u = lo; u <= hi; ++u) {
    const Pixel p = reference_pixel(x0, y0, x1, y1, u);
    if (p.first >= 0 && p.second >= 0 && p.first < width && p.second < height) expected.insert(p);
  }
  ASSERT_EQ(pixels_of(canvas, ink), expected) << "(" << x0 << ", " << y0 << ") -> (" << x1 << ", " << y1 << ")";
  EXPECT_EQ(written, expected.size());
}

TEST(LineMidpoint, CanvasLineIsClippedWithoutMovingAPixel) {
  std::mt19937 rng(53);
  std::uniform_int_distribution<int> near(-90, 150);
  for (int i = 0; i < 1500; ++i) expect_canvas_line(near(rng), near(rng), near(rng), near(rng), 61, 47);
  // Far outside, both ends, through the canvas at every angle; and the whole int range.
  std::uniform_int_distribution<int> far(-2000000000, 2000000000);
  for (int i = 0; i < 300; ++i) {
    const int x0 = far(rng), y0 = far(rng);
    // A line through a random point of the canvas: extend (x0, y0) -> (px, py) past it.
    const int px = near(rng) % 40 + 10, py = near(rng) % 30 + 10;
    const std::int64_t x1 = 2 * std::int64_t{px} - x0, y1 = 2 * std::int64_t{py} - y0;
    if (std::llabs(x1) > 2147483647 || std::llabs(y1) > 2147483647) continue;
    expect_canvas_line(x0, y0, static_cast<int>(x1), static_cast<int>(y1), 61, 47);
  }
  // Long lines (walked in four chains) on a larger canvas, inside and crossing it.
  std::uniform_int_distribution<int> wide(-200, 500);
  for (int i = 0; i < 300; ++i) expect_canvas_line(wide(rng), wide(rng), wide(rng), wide(rng), 300, 260);
  expect_canvas_line(0, 0, 299, 259, 300, 260);
  expect_canvas_line(299, 0, 0, 128, 300, 260);
  expect_canvas_line(-2147483647 - 1, -2147483647 - 1, 2147483647, 2147483647, 16, 16);
  expect_canvas_line(2147483647, -5, -2147483647 - 1, 20, 16, 16);
  expect_canvas_line(3, 4, 3, 4, 16, 16);
  expect_canvas_line(-1, 4, -1, 4, 16, 16);
}

TEST(LineDda, PlotsOnePixelPerMajorStepCloseToTheExactLine) {
  // Every step lands on the exact major coordinate; the minor one drifts by accumulated rounding,
  // within one pixel for float64 on any line here and for float32 on short ones.
  std::mt19937 rng(54);
  for (const int range : {500, 5000}) {
    std::uniform_int_distribution<int> coordinate(-range, range);
    for (int i = 0; i < 300; ++i) {
      const int x0 = coordinate(rng), y0 = coordinate(rng), x1 = coordinate(rng), y1 = coordinate(rng);
      const Pixels reference = reference_line(x0, y0, x1, y1);
      const bool xm = x_major(x0, y0, x1, y1);
      for (const bool single : {true, false}) {
        if (single && range > 500) continue;
        const Pixels dda = single ? dda_line<float>(x0, y0, x1, y1) : dda_line<double>(x0, y0, x1, y1);
        ASSERT_EQ(dda.size(), reference.size());
        EXPECT_EQ(dda.front(), reference.front());
        for (std::size_t k = 0; k < dda.size(); ++k) {
          const Pixel& d = dda[k];
          const Pixel& r = reference[k];
          ASSERT_EQ(xm ? d.first : d.second, xm ? r.first : r.second);
          ASSERT_LE(std::abs(xm ? d.second - r.second : d.first - r.first), 1) << (single ? "float32" : "float64");
        }
      }
    }
  }
}

TEST(LineDda, IsExactWhereTheIncrementsAre) {
  // Axis-aligned, diagonal and power-of-two slopes accumulate without rounding.
  for (const auto& [x1, y1] : std::vector<Pixel>{{1000, 0}, {0, -700}, {-900, 900}, {1024, 256}, {-64, 2048}})
    EXPECT_EQ(dda_line<float>(3, 5, 3 + x1, 5 + y1), reference_line(3, 5, 3 + x1, 5 + y1));
}

TEST(LineDda, Float32DriftsFromTheExactLineOnLongLinesAndFloat64DoesMuchLess) {
  // The run-time-against-error figure of the benchmark, in miniature: count differing pixels.
  std::mt19937 rng(55);
  std::uniform_int_distribution<int> coordinate(-30000, 30000);
  std::size_t pixels = 0, wrong32 = 0, wrong64 = 0;
  for (int i = 0; i < 40; ++i) {
    const int x0 = coordinate(rng), y0 = coordinate(rng), x1 = coordinate(rng), y1 = coordinate(rng);
    const Pixels reference = reference_line(x0, y0, x1, y1);
    const Pixels d32 = dda_line<float>(x0, y0, x1, y1), d64 = dda_line<double>(x0, y0, x1, y1);
    pixels += reference.size();
    for (std::size_t k = 0; k < reference.size(); ++k) {
      wrong32 += d32[k] != reference[k];
      wrong64 += d64[k] != reference[k];
    }
  }
  EXPECT_GT(wrong32, pixels / 100);  // float32 goes visibly wrong
  EXPECT_LT(wrong64 * 100, wrong32);
}

}  // namespace
}  // namespace sightline::raster
