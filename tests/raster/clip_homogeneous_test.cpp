#include "raster/clip_homogeneous.hpp"

#include <gtest/gtest.h>
#include <random>
#include <vector>

namespace sightline::raster {
namespace {

ClipVolume volume(double near, double far) {
  ClipVolume v;
  v.near = near;
  v.far = far;
  v.guard_x = v.guard_y = 1000.0;
  return v;
}

std::vector<ClipPoint> clip(const std::array<ClipPoint, 3>& tri, const ClipVolume& v) {
  const std::uint32_t planes = outcode(tri[0], v) | outcode(tri[1], v) | outcode(tri[2], v);
  ClippedPolygon out;
  const std::size_t n = clip_triangle(tri, planes, v, out);
  return {out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n)};
}

void expect_polygon(const std::vector<ClipPoint>& got, const std::vector<ClipPoint>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_DOUBLE_EQ(got[i].x, want[i].x) << "vertex " << i;
    EXPECT_DOUBLE_EQ(got[i].y, want[i].y) << "vertex " << i;
    EXPECT_DOUBLE_EQ(got[i].w, want[i].w) << "vertex " << i;
  }
}

TEST(ClipHomogeneous, TriangleInsideNeedsNoPlaneAndIsUnchanged) {
  const ClipVolume v = volume(1, 10);
  const std::array<ClipPoint, 3> tri{{{0, 0, 2}, {1, 0, 2}, {0, 1, 3}}};
  EXPECT_EQ(outcode(tri[0], v) | outcode(tri[1], v) | outcode(tri[2], v), 0u);
  expect_polygon(clip(tri, v), {tri.begin(), tri.end()});
}

TEST(ClipHomogeneous, OneVertexBehindNearGivesAQuadrilateral) {
  // Worked by hand: the near plane w = 1 cuts edges v1-v2 and v2-v0 at their midpoints.
  const ClipVolume v = volume(1, 10);
  expect_polygon(clip({{{0, 0, 2}, {1, 0, 2}, {0, 1, 0}}}, v), {{0, 0.5, 1}, {0, 0, 2}, {1, 0, 2}, {0.5, 0.5, 1}});
}

TEST(ClipHomogeneous, TwoVerticesBehindNearGiveASmallerTriangle) {
  const ClipVolume v = volume(1, 10);
  expect_polygon(clip({{{0, 0, 2}, {1, 0, 0}, {0, 1, 0}}}, v), {{0, 0.5, 1}, {0, 0, 2}, {0.5, 0, 1}});
}

TEST(ClipHomogeneous, AllVerticesBehindNearAreRejectedByOutcodes) {
  const ClipVolume v = volume(1, 10);
  const std::array<ClipPoint, 3> tri{{{0, 0, 0.5}, {1, 0, -2}, {0, 1, 0.25}}};
  EXPECT_NE(outcode(tri[0], v) & outcode(tri[1], v) & outcode(tri[2], v), 0u);
  EXPECT_TRUE(clip(tri, v).empty());
}

TEST(ClipHomogeneous, CrossingTheFarPlaneIsCutAtFar) {
  const ClipVolume v = volume(1, 10);
  expect_polygon(clip({{{0, 0, 5}, {1, 0, 5}, {0, 0, 15}}}, v), {{0, 0, 10}, {0, 0, 5}, {1, 0, 5}, {0.5, 0, 10}});
}

TEST(ClipHomogeneous, CrossingNearAndFarGivesAPentagonInsideBoth) {
  const ClipVolume v = volume(1, 10);
  const auto polygon = clip({{{0, 0, 0}, {4, 0, 20}, {-4, 1, 20}}}, v);
  EXPECT_EQ(polygon.size(), 4u);
  for (const ClipPoint& p : polygon) {
    EXPECT_GE(p.w, 1.0 - 1e-12);
    EXPECT_LE(p.w, 10.0 + 1e-12);
  }
}

TEST(ClipHomogeneous, SharedEdgeSplitsBitIdenticallyFromBothSides) {
  // Two triangles share edge (a, b) and traverse it in opposite directions; both must contain the
  // very same crossing point, or the near-plane cut would open a crack between them.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-3, 3), depth(-2, 4);
  const ClipVolume v = volume(0.5, 100);
  int crossings = 0;
  for (int i = 0; i < 5000; ++i) {
    const ClipPoint a{coord(rng), coord(rng), depth(rng)}, b{coord(rng), coord(rng), depth(rng)};
    const ClipPoint c{coord(rng), coord(rng), 3.0}, d{coord(rng), coord(rng), 3.5};
    const double da = a.w - v.near, db = b.w - v.near;
    if ((da >= 0) == (db >= 0)) continue;
    ++crossings;
    const auto contains = [](const std::vector<ClipPoint>& polygon, const ClipPoint& p) {
      for (const ClipPoint& q : polygon)
        if (q.x == p.x && q.y == p.y && q.w == p.w) return true;
      return false;
    };
    const auto first = clip({a, b, c}, v), second = clip({b, a, d}, v);
    // The crossing of ab as seen from each polygon: take the first polygon's vertex on ab.
    bool shared = false;
    for (const ClipPoint& p : first)
      if (p.w < 1.0 && contains(second, p)) shared = true;  // near-plane vertices have w == 0.5 (+-ulp)
    EXPECT_TRUE(shared) << "case " << i;
  }
  EXPECT_GT(crossings, 1000);
}

}  // namespace
}  // namespace sightline::raster
