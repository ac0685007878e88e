#include "raster/rasterize_triangle.hpp"

#include <gtest/gtest.h>
#include <random>
#include <tuple>
#include <vector>

#include "raster_test_util.hpp"

namespace sightline::raster {
namespace {

using Visit = std::tuple<int, int, std::int64_t, std::int64_t, std::int64_t>;

std::vector<Visit> visits_of_pixels(const TriangleSetup& t, const ScreenMapping& m) {
  std::vector<Visit> v;
  for_each_covered_pixel(t, m, [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) { v.emplace_back(x, y, e0, e1, e2); });
  return v;
}

std::vector<Visit> visits_of_runs(const TriangleSetup& t, const ScreenMapping& m) {
  std::vector<Visit> v;
  for_each_covered_run(t, m, [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) { v.emplace_back(x, y, e0, e1, e2); });
  return v;
}

TEST(RasterizeTriangle, RunsVisitTheSamePixelsInTheSameOrderWithTheSameEdgeValues) {
  // Triangles of every size and shape over a 160x96 image and beyond it: wide ones take the
  // runs, narrow ones the scan; needles (a third vertex just off the first two's line) too.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-40.0, 200.0), unit(0.0, 1.0), off(-0.3, 0.3);
  std::size_t wide = 0, visited = 0;
  for (int bits : {1, 4, 8, 16}) {
    const ScreenMapping m = make_screen_mapping(160, 96, bits);
    for (int trial = 0; trial < 600; ++trial) {
      const double ax = coord(rng), ay = coord(rng) * 0.6, bx = coord(rng), by = coord(rng) * 0.6;
      double cx = coord(rng), cy = coord(rng) * 0.6;
      if (trial % 3 == 0) {  // a needle
        const double s = unit(rng);
        cx = ax + s * (bx - ax) + off(rng);
        cy = ay + s * (by - ay) + off(rng);
      }
      TriangleSetup t;
      if (!setup_triangle({testing::at_pixel(ax, ay, m), testing::at_pixel(bx, by, m), testing::at_pixel(cx, cy, m)}, m, t))
        continue;
      const std::vector<Visit> pixels = visits_of_pixels(t, m);
      ASSERT_EQ(visits_of_runs(t, m), pixels) << "trial " << trial << " bits " << bits;
      wide += t.max_x - t.min_x >= 16 ? 1 : 0;
      visited += pixels.size();
    }
  }
  EXPECT_GT(wide, 500u);  // the runs were taken
  EXPECT_GT(visited, 100000u);
}

}  // namespace
}  // namespace sightline::raster
