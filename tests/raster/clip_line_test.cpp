// Cohen-Sutherland and Liang-Barsky against each other and against an exact rational clip: the
// kept part of a segment is the range of its parameter t whose points are inside, and its ends
// are among t = 0, 1 and the crossings with the four border lines.
#include "raster/clip_line.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <optional>
#include <random>
#include <vector>

#include "raster2d_test_util.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::raster {
namespace {

using testing::floor_div_positive;
using testing::Int128;

struct Rational {
  Int128 num = 0, den = 1;  // den > 0
  friend bool operator<(const Rational& a, const Rational& b) { return a.num * b.den < b.num * a.den; }
  friend bool operator<=(const Rational& a, const Rational& b) { return !(b < a); }
};

Rational ratio(Int128 num, Int128 den) { return den < 0 ? Rational{-num, -den} : Rational{num, den}; }

struct ExactClip {
  Rational x0, y0, x1, y1;  // kept ends
};

// a + t (b - a) as a rational, one coordinate.
Rational at(std::int64_t a, std::int64_t b, const Rational& t) { return {a * t.den + t.num * (b - a), t.den}; }

std::optional<ExactClip> exact_clip(glm::ivec2 a, glm::ivec2 b, const PixelRect& w) {
  std::vector<Rational> candidates{{0, 1}, {1, 1}};
  for (const int x : {w.xmin, w.xmax})
    if (b.x != a.x) candidates.push_back(ratio(x - a.x, b.x - a.x));
  for (const int y : {w.ymin, w.ymax})
    if (b.y != a.y) candidates.push_back(ratio(y - a.y, b.y - a.y));
  std::optional<Rational> lo, hi;
  for (const Rational& t : candidates) {
    if (t < Rational{0, 1} || Rational{1, 1} < t) continue;
    const Rational x = at(a.x, b.x, t), y = at(a.y, b.y, t);
    const bool inside = Rational{w.xmin, 1} <= x && x <= Rational{w.xmax, 1} && Rational{w.ymin, 1} <= y &&
                        y <= Rational{w.ymax, 1};
    if (!inside) continue;
    if (!lo || t < *lo) lo = t;
    if (!hi || *hi < t) hi = t;
  }
  if (!lo) return std::nullopt;
  return ExactClip{at(a.x, b.x, *lo), at(a.y, b.y, *lo), at(a.x, b.x, *hi), at(a.y, b.y, *hi)};
}

double to_double(const Rational& r) { return static_cast<double>(static_cast<long double>(r.num) / static_cast<long double>(r.den)); }

// Exact nearest integer, ties down: ceil(x - 1/2) = -floor((d - 2n) / 2d).
int exact_nearest(const Rational& r) { return static_cast<int>(-floor_div_positive(r.den - 2 * r.num, 2 * r.den)); }

void expect_exact(glm::ivec2 a, glm::ivec2 b, const PixelRect& w) {
  const auto exact = exact_clip(a, b, w);
  const glm::dvec2 da(a), db(b);
  const auto cs = clip_line_cohen_sutherland(da, db, to_clip_rect(w));
  const auto lb = clip_line_liang_barsky(da, db, to_clip_rect(w));
  const auto where = [&] {
    return ::testing::Message() << "(" << a.x << ", " << a.y << ") -> (" << b.x << ", " << b.y << ")";
  };
  ASSERT_EQ(cs.has_value(), exact.has_value()) << "Cohen-Sutherland " << where();
  ASSERT_EQ(lb.has_value(), exact.has_value()) << "Liang-Barsky " << where();
  if (!exact) return;
  // The two algorithms compute their crossings the same way: bit-identical results.
  EXPECT_EQ(cs->from, lb->from) << where();
  EXPECT_EQ(cs->to, lb->to) << where();
  const double scale = 1e-12 * (1.0 + std::max({std::abs(da.x), std::abs(da.y), std::abs(db.x), std::abs(db.y)}));
  for (const ClippedSegment& s : {*cs, *lb}) {
    EXPECT_NEAR(s.from.x, to_double(exact->x0), scale) << where();
    EXPECT_NEAR(s.from.y, to_double(exact->y0), scale) << where();
    EXPECT_NEAR(s.to.x, to_double(exact->x1), scale) << where();
    EXPECT_NEAR(s.to.y, to_double(exact->y1), scale) << where();
    // Rounded to pixels, exactly the exact ends' pixels.
    EXPECT_EQ(nearest_pixel(s.from), glm::ivec2(exact_nearest(exact->x0), exact_nearest(exact->y0))) << where();
    EXPECT_EQ(nearest_pixel(s.to), glm::ivec2(exact_nearest(exact->x1), exact_nearest(exact->y1))) << where();
  }
}

const PixelRect kWindow{0, 5, 20, 15};

TEST(ClipLine, HandWorkedCases) {
  const ClipRect w = to_clip_rect(kWindow);
  // Wholly inside, wholly outside, crossing.
  auto r = clip_line_liang_barsky({1, 6}, {19, 14}, w);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->from, glm::dvec2(1, 6));
  EXPECT_FALSE(clip_line_cohen_sutherland({-5, 0}, {-1, 30}, w));
  r = clip_line_cohen_sutherland({-10, 10}, {30, 10}, w);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->from, glm::dvec2(0, 10));
  EXPECT_EQ(r->to, glm::dvec2(20, 10));
  // Touching the top-left corner only: one point kept.
  for (const auto& clip : {clip_line_cohen_sutherland, clip_line_liang_barsky}) {
    r = clip({-5, 10}, {5, 0}, w);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->from, glm::dvec2(0, 5));
    EXPECT_EQ(r->to, glm::dvec2(0, 5));
    // Along the border: kept whole (the window is closed).
    r = clip({-4, 15}, {30, 15}, w);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->from, glm::dvec2(0, 15));
    EXPECT_EQ(r->to, glm::dvec2(20, 15));
    // Just outside the border, parallel: rejected.
    EXPECT_FALSE(clip({-4, 15.5}, {30, 15.5}, w));
  }
}

TEST(ClipLine, PointSegmentsAreKeptExactlyWhenInsideOrOnTheBorder) {
  for (int y = 3; y <= 17; ++y)
    for (int x = -2; x <= 22; ++x) expect_exact({x, y}, {x, y}, kWindow);
}

TEST(ClipLine, RandomIntegerSegmentsMatchTheExactClip) {
  // Small coordinates around a small window: many segments run along the border, end on it or
  // pass exactly through a corner.
  std::mt19937 rng(91);
  std::uniform_int_distribution<int> coordinate(-12, 32);
  for (int i = 0; i < 20000 * sightline::testing::test_scale(); ++i)
    expect_exact({coordinate(rng), coordinate(rng)}, {coordinate(rng), coordinate(rng)}, kWindow);
}

TEST(ClipLine, SegmentsThroughCornersMatchTheExactClip) {
  // Lines through each corner from every direction on a ring, extended past it.
  const glm::ivec2 corners[4] = {{kWindow.xmin, kWindow.ymin}, {kWindow.xmax, kWindow.ymin},
                                 {kWindow.xmin, kWindow.ymax}, {kWindow.xmax, kWindow.ymax}};
  for (const glm::ivec2 c : corners)
    for (int dx = -7; dx <= 7; ++dx)
      for (int dy = -7; dy <= 7; ++dy) {
        expect_exact(c - glm::ivec2(dx, dy), c + glm::ivec2(2 * dx, 2 * dy), kWindow);
        expect_exact(c, c + glm::ivec2(dx, dy), kWindow);
      }
}

TEST(ClipLine, LargeIntegerCoordinatesStayExact) {
  std::mt19937 rng(92);
  const int limit = static_cast<int>(kExactClipCoordinate);
  std::uniform_int_distribution<int> coordinate(-limit, limit), window(-1000, 1000);
  for (int i = 0; i < 5000; ++i) {
    PixelRect w{window(rng), window(rng), 0, 0};
    w.xmax = w.xmin + std::abs(window(rng));
    w.ymax = w.ymin + std::abs(window(rng));
    expect_exact({coordinate(rng), coordinate(rng)}, {coordinate(rng), coordinate(rng)}, w);
  }
}

TEST(ClipLine, ContinuousSegmentsAgreeBetweenTheAlgorithms) {
  std::mt19937 rng(93);
  std::uniform_real_distribution<double> coordinate(-50.0, 80.0);
  const ClipRect w{0.5, -3.25, 31.0, 17.75};
  for (int i = 0; i < 20000; ++i) {
    const glm::dvec2 a{coordinate(rng), coordinate(rng)}, b{coordinate(rng), coordinate(rng)};
    const auto cs = clip_line_cohen_sutherland(a, b, w), lb = clip_line_liang_barsky(a, b, w);
    ASSERT_EQ(cs.has_value(), lb.has_value()) << i;
    if (!cs) continue;
    EXPECT_NEAR(cs->from.x, lb->from.x, 1e-12);
    EXPECT_NEAR(cs->from.y, lb->from.y, 1e-12);
    EXPECT_NEAR(cs->to.x, lb->to.x, 1e-12);
    EXPECT_NEAR(cs->to.y, lb->to.y, 1e-12);
    for (const glm::dvec2& p : {cs->from, cs->to}) EXPECT_EQ(clip_outcode(p, w), 0u);
  }
}

TEST(ClipLine, EmptyWindowAndNonFiniteInputKeepNothing) {
  EXPECT_FALSE(clip_line_cohen_sutherland({0, 0}, {1, 1}, ClipRect{2, 0, 1, 5}));
  EXPECT_FALSE(clip_line_liang_barsky({0, 0}, {1, 1}, ClipRect{0, 2, 5, 1}));
  EXPECT_FALSE(clip_line_liang_barsky({0, 0}, {std::nan(""), 1}, to_clip_rect(kWindow)));
  EXPECT_FALSE(clip_line_cohen_sutherland({INFINITY, 0}, {1, 1}, to_clip_rect(kWindow)));
}

}  // namespace
}  // namespace sightline::raster
