// The diff image: class colours, and an outline around every 8-connected region of disagreement.
#include "check/diff_image.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace sightline::check {
namespace {

constexpr int kW = 48, kH = 40;

std::size_t at(int x, int y) { return static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x); }

TEST(DiffImage, AgreementAloneIsGreyWithNoOutline) {
  const Frame reference = make_frame(kW, kH);
  const std::vector<PixelClass> classes(reference.pixel_count(), PixelClass::Agree);
  DiffImageStats stats;
  const std::vector<Rgba8> image = make_diff_image(reference, classes, &stats);
  EXPECT_EQ(stats.regions, 0u);
  for (const Rgba8& p : image) EXPECT_EQ(p, image[0]);
  EXPECT_EQ(image[0].r, image[0].g);
}

TEST(DiffImage, ASinglePixelGetsARingAroundItInItsClassColour) {
  const Frame reference = make_frame(kW, kH);
  std::vector<PixelClass> classes(reference.pixel_count(), PixelClass::Agree);
  classes[at(20, 15)] = PixelClass::Error;
  DiffImageStats stats;
  const std::vector<Rgba8> image = make_diff_image(reference, classes, &stats);
  EXPECT_EQ(stats.regions, 1u);
  EXPECT_EQ(image[at(20, 15)], kErrorColor);
  // The ring: error-coloured pixels other than the pixel itself, all at distance 3..5 from it,
  // on every side.
  int ring = 0;
  bool left = false, right = false, up = false, down = false;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (image[at(x, y)] != kErrorColor || (x == 20 && y == 15)) continue;
      ++ring;
      const double d = std::hypot(x - 20, y - 15);
      EXPECT_GE(d, 3.0);
      EXPECT_LE(d, 5.0);
      left |= x < 17;
      right |= x > 23;
      up |= y < 12;
      down |= y > 18;
    }
  EXPECT_GE(ring, 16);
  EXPECT_TRUE(left && right && up && down);
}

TEST(DiffImage, DiagonalNeighboursAreOneRegionAndOutlinesNeverHideDisagreements) {
  const Frame reference = make_frame(kW, kH);
  std::vector<PixelClass> classes(reference.pixel_count(), PixelClass::Agree);
  classes[at(10, 10)] = PixelClass::Edge;
  classes[at(11, 11)] = PixelClass::DepthTie;  // diagonal: the same 8-connected region
  classes[at(14, 10)] = PixelClass::Edge;      // on that region's ring: a region of its own
  // A long run: a box, not a ring.
  for (int x = 25; x < 45; ++x) classes[at(x, 30)] = PixelClass::Edge;
  DiffImageStats stats;
  const std::vector<Rgba8> image = make_diff_image(reference, classes, &stats);
  EXPECT_EQ(stats.regions, 3u);
  EXPECT_EQ(image[at(10, 10)], kEdgeColor);
  EXPECT_EQ(image[at(11, 11)], kDepthTieColor);
  EXPECT_EQ(image[at(14, 10)], kEdgeColor);  // not overdrawn by the cyan ring
  // The run's box two pixels outside it, in edge yellow.
  EXPECT_EQ(image[at(30, 28)], kEdgeColor);
  EXPECT_EQ(image[at(30, 32)], kEdgeColor);
  EXPECT_EQ(image[at(23, 30)], kEdgeColor);
  EXPECT_EQ(image[at(46, 30)], kEdgeColor);
  EXPECT_NE(image[at(30, 29)], kEdgeColor);
  // The first region's ring is cyan (depth_tie outranks edge).
  int cyan = 0;
  for (const Rgba8& p : image) cyan += p == kDepthTieColor;
  EXPECT_GT(cyan, 10);
}

}  // namespace
}  // namespace sightline::check
