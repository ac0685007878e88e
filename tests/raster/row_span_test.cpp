#include "raster/row_span.hpp"

#include <gtest/gtest.h>
#include <random>

#include "raster/rasterize_triangle.hpp"
#include "raster_test_util.hpp"

namespace sightline::raster {
namespace {

TEST(RowSpan, EqualsTheCoveredPixelsOfEveryRow) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(-20.0, 84.0);
  for (int bits : {1, 8, 16}) {
    const ScreenMapping m = make_screen_mapping(64, 48, bits);
    for (int trial = 0; trial < 400; ++trial) {
      TriangleSetup t;
      const auto p = [&] { return testing::at_pixel(coord(rng), coord(rng), m); };
      if (!setup_triangle({p(), p(), p()}, m, t)) continue;
      std::vector<std::pair<int, int>> brute(48, {1 << 30, -1});
      for_each_covered_pixel(t, m, [&](int x, int y, std::int64_t, std::int64_t, std::int64_t) {
        brute[y].first = std::min(brute[y].first, x);
        brute[y].second = std::max(brute[y].second, x);
      });
      for (int y = 0; y < 48; ++y) {
        int x0 = 0, x1 = 0;
        const bool any = row_span(t, m, y, x0, x1);
        ASSERT_EQ(any, brute[y].second >= 0) << "row " << y << " trial " << trial << " bits " << bits;
        if (any) {
          EXPECT_EQ(x0, brute[y].first);
          EXPECT_EQ(x1, brute[y].second);
        }
      }
    }
  }
}

TEST(RowSpan, FloorAndCeilDivisionRoundTowardMinusAndPlusInfinity) {
  EXPECT_EQ(floor_div(-7, 2), -4);
  EXPECT_EQ(floor_div(7, 2), 3);
  EXPECT_EQ(ceil_div(-7, 2), -3);
  EXPECT_EQ(ceil_div(7, 2), 4);
  EXPECT_EQ(floor_div(-8, 2), -4);
  EXPECT_EQ(ceil_div(8, 2), 4);
}

}  // namespace
}  // namespace sightline::raster
