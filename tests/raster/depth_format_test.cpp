#include <cmath>
#include <gtest/gtest.h>

#include <sightline/error.hpp>
#include "raster/depth_format.hpp"
#include "raster/render_zbuffer.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::raster {
namespace {

constexpr double kNear = 0.1, kFar = 1000.0;

// Half the spacing of the stored values around `key`: what rounding to the format can move a depth.
double half_step(DepthFormat f, double key) {
  switch (f) {
    case DepthFormat::Fixed16: return 0.5 / 65535.0;
    case DepthFormat::Fixed24: return 0.5 / 16777215.0;
    default: return std::ldexp(std::abs(key), -24) + 1e-45;
  }
}

TEST(DepthFormat, NamesRoundTripAndUnknownNamesAreRefused) {
  for (const DepthFormat f : depth_formats()) EXPECT_EQ(parse_depth_format(depth_format_name(f)), f);
  try {
    parse_depth_format("fixed32");
    FAIL() << "accepted fixed32";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fixed24"), std::string::npos) << e.what();
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
  }
}

TEST(DepthFormat, StandardFormatsMapNearToZeroAndFarToFullScale) {
  EXPECT_EQ(DepthEncoder(DepthFormat::Fixed16, kNear, kFar).encode(1.0 / kNear), 0.0);
  EXPECT_EQ(DepthEncoder(DepthFormat::Fixed16, kNear, kFar).encode(1.0 / kFar), -65535.0);
  EXPECT_EQ(DepthEncoder(DepthFormat::Fixed24, kNear, kFar).encode(1.0 / kFar), -16777215.0);
  EXPECT_EQ(DepthEncoder(DepthFormat::Float32Standard, kNear, kFar).encode(1.0 / kFar), -1.0);
  EXPECT_FLOAT_EQ(static_cast<float>(DepthEncoder(DepthFormat::Float32Reversed, kNear, kFar).encode(1.0 / kNear)), 1.0f);
  EXPECT_EQ(DepthEncoder(DepthFormat::Float32Reversed, kNear, kFar).encode(1.0 / kFar), 0.0);
}

TEST(DepthFormat, NearerDepthsNeverGetSmallerKeys) {
  for (const DepthFormat f : depth_formats()) {
    const DepthEncoder e(f, kNear, kFar);
    double previous = kClearedKey;
    for (double w = kFar; w >= kNear; w *= 0.999) {
      const double key = e.encode(1.0 / w);
      ASSERT_GE(key, previous) << depth_format_name(f) << " at w = " << w;
      ASSERT_GT(key, kClearedKey);
      previous = key;
    }
  }
}

TEST(DepthFormat, DecodingLosesNoMoreThanHalfAStoredStep) {
  // dw/dz01 = w^2 (f - n) / (f n) for the standard window depth and its reverse; for 1/w storage
  // the relative step of float32 carries straight over to w.
  for (const DepthFormat f : depth_formats()) {
    const DepthEncoder e(f, kNear, kFar);
    for (double w = kNear; w <= kFar; w *= 1.07) {
      const double key = e.encode(1.0 / w), back = e.decode(key);
      // w(z) is convex: its slope over the rounding interval is largest at the farther end.
      const double m = std::max(w, back);
      const double bound = f == DepthFormat::InverseW ? std::ldexp(w, -23)
                                                       : 1.01 * m * m * (kFar - kNear) / (kFar * kNear) * half_step(f, key) + 1e-12 * w;
      ASSERT_LE(std::abs(back - w), bound) << depth_format_name(f) << " at w = " << w;
    }
  }
}

// Two facing quads at depth `depth`, the back one drawn first, the front one `gap` nearer
// (relative); returns which one the centre pixel shows (0 back, 1 front).
std::uint32_t winner_at_centre(DepthFormat format, double depth, double gap, RasterPath path = RasterPath::Reference) {
  Scene scene;
  scene.source = "test";
  const double s = depth;  // 90 degree view: a quad of half-size `depth` fills the image
  testing::append_mesh(scene, {{-s, -s, -depth}, {s, -s, -depth}, {s, s, -depth}, {-s, s, -depth}}, {{0, 1, 2}, {0, 2, 3}}, "back");
  const double z = -depth * (1.0 - gap);
  testing::append_mesh(scene, {{-s, -s, z}, {s, -s, z}, {s, s, z}, {-s, s, z}}, {{0, 1, 2}, {0, 2, 3}}, "front");
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {0, 0, -1};
  c.fov_y_deg = 90;
  c.width = c.height = 16;
  c.near = kNear;
  c.far = kFar;
  ZBufferOptions options;
  options.path = path;
  options.depth_format = format;
  const Frame f = render_zbuffer(scene, c, options);
  return f.id[f.index(8, 8)] / 2;
}

// How many of 32 depths spread over [lo, hi] show the front quad of a pair `gap` apart.
int front_wins(DepthFormat format, double lo, double hi, double gap) {
  int wins = 0;
  for (int k = 0; k < 32; ++k) wins += static_cast<int>(winner_at_centre(format, lo + (hi - lo) * k / 31.0, gap));
  return wins;
}

TEST(DepthFormat, OnlyTheReversedFormatsSeparateAPairFarAwayThatTheOthersMerge) {
  // Around w = 500 with n = 0.1, f = 1000, one stored step spans dw = w^2 (f - n) / (f n) * step:
  // fixed16 ~38, fixed24 and float32 (step 2^-24 near 1) ~0.15, thirty times the gap of
  // 500 * 1e-5: the two keys are equal nearly always and the back quad, drawn first, keeps the
  // pixel. The reversed formats resolve ~1e-7 relative: the front quad always wins.
  for (const DepthFormat f : {DepthFormat::Fixed16, DepthFormat::Fixed24, DepthFormat::Float32Standard})
    EXPECT_LE(front_wins(f, 450, 550, 1e-5), 4) << depth_format_name(f);
  EXPECT_EQ(front_wins(DepthFormat::Float32Reversed, 450, 550, 1e-5), 32);
  EXPECT_EQ(front_wins(DepthFormat::InverseW, 450, 550, 1e-5), 32);
}

TEST(DepthFormat, NearTheCameraOnlySixteenBitsMergeThePair) {
  // Around w = 1, dw = 10 * step: fixed16 1.5e-4, fifteen times the gap of 1e-5; fixed24 and
  // float32 6e-7, well below it (a gap above one step always gives the nearer key).
  EXPECT_LE(front_wins(DepthFormat::Fixed16, 0.9, 1.1, 1e-5), 4);
  for (const DepthFormat f : {DepthFormat::Fixed24, DepthFormat::Float32Standard, DepthFormat::Float32Reversed, DepthFormat::InverseW})
    EXPECT_EQ(front_wins(f, 0.9, 1.1, 1e-5), 32) << depth_format_name(f);
}

TEST(DepthFormat, FastPathAskedForAnotherFormatRunsItOnTheReference) {
  for (const DepthFormat f : depth_formats())
    for (const double depth : {1.0, 500.0})
      EXPECT_EQ(winner_at_centre(f, depth, 1e-4, RasterPath::Fast), winner_at_centre(f, depth, 1e-4, RasterPath::Reference))
          << depth_format_name(f);
}

TEST(DepthFormat, EngineFormatThroughTheOptionIsTheDefaultBufferBitForBit) {
  Scene scene;
  scene.source = "test";
  testing::append_box(scene, {-1, -1, -3}, {1, 1, -1});
  testing::append_mesh(scene, {{-2, -2, -2.5}, {2, -1, -1.5}, {0, 2, -2}}, {{0, 1, 2}}, "crossing");
  Camera c;
  c.eye = {0.3, 0.4, 2};
  c.target = {0, 0, -2};
  c.width = 48;
  c.height = 32;
  ZBufferOptions plain, explicit_format;
  plain.path = explicit_format.path = RasterPath::Reference;
  explicit_format.depth_format = DepthFormat::InverseW;
  const Frame a = render_zbuffer(scene, c, plain), b = render_zbuffer(scene, c, explicit_format);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.depth, b.depth);
  // The other formats read back depths within their step of the engine's.
  for (const DepthFormat f : depth_formats()) {
    ZBufferOptions o = plain;
    o.depth_format = f;
    const Frame g = render_zbuffer(scene, c, o);
    const DepthEncoder e(f, c.near, c.far);
    for (std::size_t i = 0; i < a.depth.size(); ++i) {
      if (a.id[i] == kNoHit) {
        EXPECT_EQ(g.id[i], kNoHit);
        continue;
      }
      const double w = a.depth[i];
      const double step = f == DepthFormat::InverseW ? std::ldexp(w, -22)
                                                     : 1.01 * w * w * (c.far - c.near) / (c.far * c.near) * half_step(f, e.encode(1.0 / w));
      EXPECT_NEAR(g.depth[i], w, 2.0 * step + 4e-7 * w) << depth_format_name(f) << " pixel " << i;
    }
  }
}

}  // namespace
}  // namespace sightline::raster
