// Flood and boundary fill against a breadth-first connected-component reference, on random
// images, mazes (up to 2048 x 2048, the no-overflow property) and edge cases.
#include "raster/span_fill.hpp"

#include <deque>
#include <gtest/gtest.h>
#include <random>
#include <vector>

#include "tests/support/test_paths.hpp"

namespace sightline::raster {
namespace {

constexpr Rgba8 kBlack{0, 0, 0, 255}, kWhite{255, 255, 255, 255}, kRed{255, 0, 0, 255}, kBlue{0, 0, 255, 255};

// Breadth-first search over pixels for which passable(colour) holds, from the seed; returns the
// canvas with the reached pixels recoloured.
template <class Passable>
Canvas reference_fill(Canvas canvas, int sx, int sy, Rgba8 color, Connectivity connectivity, Passable&& passable) {
  if (!canvas.contains(sx, sy) || !passable(canvas.at(sx, sy))) return canvas;
  std::vector<std::uint8_t> seen(canvas.pixels.size(), 0);
  std::deque<std::pair<int, int>> queue{{sx, sy}};
  seen[canvas.index(sx, sy)] = 1;
  std::vector<std::pair<int, int>> region;
  while (!queue.empty()) {
    const auto [x, y] = queue.front();
    queue.pop_front();
    region.push_back({x, y});
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || (connectivity == Connectivity::Four && dx != 0 && dy != 0)) continue;
        const int nx = x + dx, ny = y + dy;
        if (!canvas.contains(nx, ny) || seen[canvas.index(nx, ny)] || !passable(canvas.at(nx, ny))) continue;
        seen[canvas.index(nx, ny)] = 1;
        queue.push_back({nx, ny});
      }
  }
  for (const auto& [x, y] : region) canvas.at(x, y) = color;
  return canvas;
}

Canvas reference_flood(const Canvas& canvas, int sx, int sy, Rgba8 color, Connectivity c) {
  if (!canvas.contains(sx, sy) || canvas.at(sx, sy) == color) return canvas;
  const Rgba8 from = canvas.at(sx, sy);
  return reference_fill(canvas, sx, sy, color, c, [&](Rgba8 v) { return v == from; });
}

Canvas reference_boundary(const Canvas& canvas, int sx, int sy, Rgba8 color, Rgba8 boundary, Connectivity c) {
  return reference_fill(canvas, sx, sy, color, c, [&](Rgba8 v) { return v != boundary; });
}

std::size_t differing(const Canvas& a, const Canvas& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) n += a.pixels[i] != b.pixels[i];
  return n;
}

// Random noise of `colors` colours with a bias that makes blobs of varied size.
Canvas random_canvas(std::mt19937& rng, int width, int height, int colors) {
  const Rgba8 palette[4] = {kBlack, kWhite, kRed, kBlue};
  Canvas canvas = make_canvas(width, height, kBlack);
  std::uniform_int_distribution<int> pick(0, colors - 1), keep(0, 99);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      // Copy a neighbour most of the time: connected blobs, thin bridges, diagonal-only contacts.
      const int k = keep(rng);
      if (k < 35 && x > 0) canvas.at(x, y) = canvas.at(x - 1, y);
      else if (k < 70 && y > 0) canvas.at(x, y) = canvas.at(x, y - 1);
      else canvas.at(x, y) = palette[pick(rng)];
    }
  return canvas;
}

TEST(SpanFill, FloodFillEqualsBreadthFirstSearchOnRandomImages) {
  std::mt19937 rng(81);
  for (int i = 0; i < 300 * sightline::testing::test_scale(); ++i) {
    std::uniform_int_distribution<int> side(1, 70);
    const int w = side(rng), h = side(rng);
    const Canvas original = random_canvas(rng, w, h, 2 + i % 3);
    std::uniform_int_distribution<int> sx(0, w - 1), sy(0, h - 1);
    const int x = sx(rng), y = sy(rng);
    for (const Connectivity c : {Connectivity::Four, Connectivity::Eight}) {
      Canvas canvas = original;
      const FillStats stats = flood_fill(canvas, x, y, kBlue, c);
      const Canvas expected = reference_flood(original, x, y, kBlue, c);
      ASSERT_EQ(differing(canvas, expected), 0u) << "case " << i << " connectivity " << static_cast<int>(c);
      EXPECT_EQ(stats.pixels, differing(original, expected));
    }
  }
}

TEST(SpanFill, BoundaryFillEqualsBreadthFirstSearchAndCrossesFillColouredPixels) {
  std::mt19937 rng(82);
  for (int i = 0; i < 300 * sightline::testing::test_scale(); ++i) {
    std::uniform_int_distribution<int> side(1, 70);
    const int w = side(rng), h = side(rng);
    const Canvas original = random_canvas(rng, w, h, 4);  // includes red pixels: the fill colour
    std::uniform_int_distribution<int> sx(0, w - 1), sy(0, h - 1);
    const int x = sx(rng), y = sy(rng);
    for (const Connectivity c : {Connectivity::Four, Connectivity::Eight}) {
      Canvas canvas = original;
      boundary_fill(canvas, x, y, kRed, kWhite, c);
      ASSERT_EQ(differing(canvas, reference_boundary(original, x, y, kRed, kWhite, c)), 0u) << "case " << i;
    }
  }
}

TEST(SpanFill, EightConnectedFillLeaksThroughDiagonalGapsAndFourConnectedDoesNot) {
  // A diagonal wall of white: 4-connected fill stays on one side, 8-connected crosses.
  Canvas canvas = make_canvas(8, 8, kBlack);
  for (int i = 0; i < 8; ++i) canvas.at(i, i) = kWhite;
  Canvas four = canvas, eight = canvas;
  EXPECT_EQ(flood_fill(four, 7, 0, kRed, Connectivity::Four).pixels, 28u);
  EXPECT_EQ(four.at(0, 7), kBlack);
  EXPECT_EQ(flood_fill(eight, 7, 0, kRed, Connectivity::Eight).pixels, 56u);
  EXPECT_EQ(eight.at(0, 7), kRed);
}

TEST(SpanFill, NoOpCasesChangeNothing) {
  Canvas canvas = make_canvas(5, 5, kBlack);
  const Canvas original = canvas;
  EXPECT_EQ(flood_fill(canvas, -1, 2, kRed, Connectivity::Four).pixels, 0u);
  EXPECT_EQ(flood_fill(canvas, 2, 5, kRed, Connectivity::Eight).pixels, 0u);
  EXPECT_EQ(flood_fill(canvas, 2, 2, kBlack, Connectivity::Four).pixels, 0u);  // already that colour
  canvas.at(2, 2) = kWhite;
  const Canvas with_wall = canvas;
  EXPECT_EQ(boundary_fill(canvas, 2, 2, kRed, kWhite, Connectivity::Four).pixels, 0u);  // seed on the boundary
  EXPECT_EQ(differing(canvas, with_wall), 0u);
  EXPECT_EQ(boundary_fill(canvas, 0, 0, kRed, kWhite, Connectivity::Four).pixels, 24u);
}

TEST(SpanFill, StatsGiveTheRegionsBoundingBox) {
  Canvas canvas = make_canvas(10, 10, kBlack);
  for (int y = 2; y <= 6; ++y)
    for (int x = 3; x <= 5; ++x) canvas.at(x, y) = kWhite;
  const FillStats stats = flood_fill(canvas, 4, 4, kRed, Connectivity::Four);
  EXPECT_EQ(stats.pixels, 15u);
  EXPECT_EQ(stats.spans, 5u);
  EXPECT_EQ(stats.min_x, 3);
  EXPECT_EQ(stats.max_x, 5);
  EXPECT_EQ(stats.min_y, 2);
  EXPECT_EQ(stats.max_y, 6);
}

// A serpentine corridor through the whole canvas: one path of ~side^2 / 2 pixels, the worst case
// for a recursive fill (its depth would be the path length).
Canvas serpentine(int side) {
  Canvas canvas = make_canvas(side, side, kWhite);
  for (int y = 0; y < side; y += 2)
    for (int x = 0; x < side; ++x) canvas.at(x, y) = kBlack;
  for (int y = 1; y < side; y += 2) canvas.at((y / 2) % 2 ? 0 : side - 1, y) = kBlack;  // alternate ends
  return canvas;
}

// A perfect maze on a grid of cells (binary-tree algorithm: each cell opens north or east).
Canvas binary_tree_maze(int side, unsigned seed) {
  std::mt19937 rng(seed);
  Canvas canvas = make_canvas(side, side, kWhite);
  for (int cy = 1; cy < side - 1; cy += 2)
    for (int cx = 1; cx < side - 1; cx += 2) {
      canvas.at(cx, cy) = kBlack;
      const bool north_possible = cy > 1, east_possible = cx + 2 < side - 1;
      if (north_possible && (!east_possible || (rng() & 1)))
        canvas.at(cx, cy - 1) = kBlack;
      else if (east_possible)
        canvas.at(cx + 1, cy) = kBlack;
    }
  return canvas;
}

TEST(SpanFill, LargeMazesFillCompletelyWithoutDeepRecursion) {
  for (const Connectivity c : {Connectivity::Four, Connectivity::Eight}) {
    for (const bool maze : {false, true}) {
      const Canvas original = maze ? binary_tree_maze(2048, 83) : serpentine(2048);
      Canvas canvas = original;
      const int sx = maze ? 1 : 0, sy = maze ? 1 : 0;
      const FillStats stats = flood_fill(canvas, sx, sy, kRed, c);
      const Canvas expected = reference_flood(original, sx, sy, kRed, c);
      ASSERT_EQ(differing(canvas, expected), 0u);
      EXPECT_EQ(stats.pixels, differing(original, expected));
      EXPECT_GT(stats.pixels, 2048u * 2048u / 4);  // the corridors reach nearly everywhere
      Canvas bounded = original;
      boundary_fill(bounded, sx, sy, kBlue, kWhite, c);
      ASSERT_EQ(differing(bounded, reference_boundary(original, sx, sy, kBlue, kWhite, c)), 0u);
    }
  }
}

TEST(SpanFill, MaskFloodFillLabelsComponents) {
  std::vector<std::uint8_t> mask{1, 1, 0, 1,  //
                                 0, 1, 0, 1,  //
                                 0, 0, 1, 0};
  const FillStats four = flood_fill(mask, 4, 3, 0, 0, 2, Connectivity::Four);
  EXPECT_EQ(four.pixels, 3u);
  EXPECT_EQ(mask, (std::vector<std::uint8_t>{2, 2, 0, 1, 0, 2, 0, 1, 0, 0, 1, 0}));
  const FillStats eight = flood_fill(mask, 4, 3, 3, 0, 3, Connectivity::Eight);
  EXPECT_EQ(eight.pixels, 3u);  // (3,0), (3,1) and diagonally (2,2)
  EXPECT_EQ(mask[10], 3);
}

}  // namespace
}  // namespace sightline::raster
