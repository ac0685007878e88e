#include "check/stored_depth.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <limits>

#include <sightline/error.hpp>

namespace sightline::check {
namespace {

ViewTransform view_of(int w, int h) {
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {0, 0, -1};
  c.fov_y_deg = 60;
  c.width = w;
  c.height = h;
  c.near = 0.5;
  c.far = 50;
  return make_view_transform(c);
}

FrameConvention window(DepthKind kind, double n, double f, int bits = 0) {
  FrameConvention c;
  c.depth_kind = kind;
  c.near = n;
  c.far = f;
  c.depth_bits = bits;
  return c;
}

TEST(StoredDepth, EveryKindReadsBackTheDepthItWasWrittenFromWithinItsPrecision) {
  const ViewTransform view = view_of(64, 48);
  const double n = 0.1, f = 100.0;
  for (const double z : {0.1, 0.37, 1.0, 7.5, 42.0, 99.0}) {
    // Stored as a renderer would: float32 window and reversed values, 24-bit fixed point.
    const double w = f * (z - n) / (z * (f - n));
    const struct {
      FrameConvention convention;
      double stored;
    } cases[] = {
        {window(DepthKind::Window, n, f), double(float(w))},
        {window(DepthKind::Window, n, f, 24), std::round(w * 16777215.0) / 16777215.0},
        {window(DepthKind::Reversed, n, f), double(float(1.0 - w))},
    };
    for (const auto& c : cases) {
      const DepthReading r = StoredDepth(c.convention, view, "frame").read(c.stored, 10, 7);
      ASSERT_TRUE(r.hit);
      EXPECT_LE(std::abs(r.depth - z), r.tolerance) << depth_kind_name(c.convention.depth_kind) << " z=" << z;
      // The precision is the format's, not a blanket margin: well under 1% of the depth ...
      EXPECT_LT(r.tolerance, 0.01 * z + 1e-3 * z * z) << depth_kind_name(c.convention.depth_kind) << " z=" << z;
    }
  }
  // ... and an error of ten quanta is outside it.
  const FrameConvention w24 = window(DepthKind::Window, n, f, 24);
  const double z = 10.0, w = f * (z - n) / (z * (f - n));
  const DepthReading off = StoredDepth(w24, view, "frame").read(w + 10.0 * std::ldexp(1.0, -24) + 0x1p-19, 0, 0);
  EXPECT_GT(std::abs(off.depth - z), off.tolerance);
}

TEST(StoredDepth, AnOrthographicWindowDepthIsAffineInTheDepth) {
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {0, 0, -1};
  c.orthographic = Orthographic{0.01};
  c.width = 64;
  c.height = 48;
  const ViewTransform view = make_view_transform(c);
  const double n = 0.1, f = 100.0;
  for (const double z : {0.1, 0.37, 1.0, 7.5, 42.0, 99.0}) {
    const double w = (z - n) / (f - n);  // glOrtho's
    for (const auto& [convention, stored] : {std::pair{window(DepthKind::Window, n, f), double(float(w))},
                                             std::pair{window(DepthKind::Window, n, f, 24), std::round(w * 16777215.0) / 16777215.0},
                                             std::pair{window(DepthKind::Reversed, n, f), double(float(1.0 - w))}}) {
      const DepthReading r = StoredDepth(convention, view, "frame").read(stored, 10, 7);
      ASSERT_TRUE(r.hit);
      EXPECT_LE(std::abs(r.depth - z), r.tolerance) << depth_kind_name(convention.depth_kind) << " z=" << z;
      // A few quanta of the whole range, at every depth (a pinhole's grows with z^2).
      EXPECT_LT(r.tolerance, 1e-5 * (f - n) + 1e-5 * z) << depth_kind_name(convention.depth_kind) << " z=" << z;
    }
  }
  // A pinhole's formula would put the value 0.5 at 2 n f / (f + n), not at the middle of the range.
  const DepthReading middle = StoredDepth(window(DepthKind::Window, n, f, 24), view, "frame").read(0.5, 0, 0);
  EXPECT_NEAR(middle.depth, 0.5 * (n + f), middle.tolerance);
}

TEST(StoredDepth, DistanceIsAlongThePixelRayAndZAlongTheAxis) {
  const ViewTransform view = view_of(64, 48);
  FrameConvention distance;
  distance.depth_kind = DepthKind::Distance;
  const double z = 3.0;
  const double t = z * glm::length(view.pixel_ray_direction(0, 0));  // a corner pixel: the ray is oblique
  const DepthReading r = StoredDepth(distance, view, "frame").read(t, 0, 0);
  EXPECT_NEAR(r.depth, z, 1e-12);
  EXPECT_GT(t, z * 1.1);
  const DepthReading as_z = StoredDepth(FrameConvention{}, view, "frame").read(t, 0, 0);
  EXPECT_NEAR(as_z.depth, t, 1e-12);
}

TEST(StoredDepth, IntegerDepthHasOneStoredUnitOfPrecision) {
  const ViewTransform view = view_of(8, 8);
  FrameConvention mm;
  mm.depth_scale = 0.001;
  mm.depth_bits = 16;
  const DepthReading r = StoredDepth(mm, view, "frame").read(1234.0, 1, 1);
  EXPECT_DOUBLE_EQ(r.depth, 1.234);
  EXPECT_GE(r.tolerance, 0.001);
  EXPECT_LT(r.tolerance, 0.0011);
}

// The precision of a depth in each kind is the tolerance of reading the value that depth is
// stored as; a window buffer's grows as z^2 / n, so at depth 40 (near 0.1) 24 bits resolve some
// 0.005 where float z resolves 2^-22 z + 2^-20 z. A depth past the far plane keeps float32's.
TEST(StoredDepth, ThePrecisionAtADepthIsTheToleranceOfItsStoredValue) {
  const ViewTransform view = view_of(64, 48);
  const double n = 0.1, f = 100.0;
  const StoredDepth w24(window(DepthKind::Window, n, f, 24), view, "frame");
  const StoredDepth reversed(window(DepthKind::Reversed, n, f), view, "frame");
  FrameConvention distance;
  distance.depth_kind = DepthKind::Distance;
  const StoredDepth z({}, view, "frame"), along_ray(distance, view, "frame");
  for (const double depth : {0.2, 3.0, 40.0}) {
    const double w = f * (depth - n) / (depth * (f - n));
    EXPECT_DOUBLE_EQ(w24.precision_at(depth, 5, 7), w24.read(w, 5, 7).tolerance) << depth;
    EXPECT_DOUBLE_EQ(reversed.precision_at(depth, 5, 7), reversed.read(1.0 - w, 5, 7).tolerance) << depth;
    EXPECT_DOUBLE_EQ(z.precision_at(depth, 5, 7), z.read(depth, 5, 7).tolerance) << depth;
    const double length = std::sqrt(glm::dot(view.pixel_ray_direction(5, 7), view.pixel_ray_direction(5, 7)));
    EXPECT_NEAR(along_ray.precision_at(depth, 5, 7), along_ray.read(depth * length, 5, 7).tolerance, 1e-15 * depth) << depth;
  }
  EXPECT_GT(w24.precision_at(40.0, 5, 7), 0.004);
  EXPECT_LT(w24.precision_at(40.0, 5, 7), 0.01);
  EXPECT_LT(z.precision_at(40.0, 5, 7), 1e-4);
  EXPECT_DOUBLE_EQ(w24.precision_at(150.0, 5, 7), (0x1p-22 + 0x1p-20) * 150.0);
}

TEST(StoredDepth, NoHitValuesAreMisses) {
  const ViewTransform view = view_of(8, 8);
  EXPECT_FALSE(StoredDepth(FrameConvention{}, view, "f").read(0.0, 0, 0).hit);
  EXPECT_FALSE(StoredDepth(FrameConvention{}, view, "f").read(std::numeric_limits<double>::infinity(), 0, 0).hit);
  EXPECT_FALSE(StoredDepth(window(DepthKind::Window, 0.1, 10), view, "f").read(1.0, 0, 0).hit);
  EXPECT_TRUE(StoredDepth(window(DepthKind::Window, 0.1, 10), view, "f").read(0.0, 0, 0).hit);  // at the near plane
  EXPECT_FALSE(StoredDepth(window(DepthKind::Reversed, 0.1, 10), view, "f").read(0.0, 0, 0).hit);
  FrameConvention far_value;
  far_value.no_hit_depth = 65535.0;
  EXPECT_FALSE(StoredDepth(far_value, view, "f").read(65535.0, 0, 0).hit);
  EXPECT_TRUE(StoredDepth(far_value, view, "f").read(65534.0, 0, 0).hit);
}

void expect_invalid(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one mentioning " << needle;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(e.subject(), "depth.exr");
  }
}

TEST(StoredDepth, BadValuesAndConventionsAreRefusedNamingTheFrameAndPixel) {
  const ViewTransform view = view_of(8, 8);
  expect_invalid([&] { StoredDepth(FrameConvention{}, view, "depth.exr").read(std::nan(""), 3, 4); }, "pixel (3, 4) has a NaN");
  expect_invalid([&] { StoredDepth(FrameConvention{}, view, "depth.exr").read(-1.0, 3, 4); }, "negative depth");
  expect_invalid([&] { StoredDepth(window(DepthKind::Window, 0.1, 10), view, "depth.exr").read(1.5, 2, 1); }, "outside [0, 1]");
  FrameConvention no_planes;
  no_planes.depth_kind = DepthKind::Window;
  expect_invalid([&] { StoredDepth(no_planes, view, "depth.exr"); }, "needs the near and far");
  expect_invalid([&] { StoredDepth(window(DepthKind::Reversed, 1.0, 0.5), view, "depth.exr"); }, "0 < near < far");
  FrameConvention nan_no_hit;
  nan_no_hit.no_hit_depth = std::nan("");
  expect_invalid([&] { StoredDepth(nan_no_hit, view, "depth.exr"); }, "no-hit depth is NaN");
  FrameConvention z_with_planes = window(DepthKind::Window, 0.1, 10);
  z_with_planes.depth_kind = DepthKind::Z;
  expect_invalid([&] { StoredDepth(z_with_planes, view, "depth.exr"); }, "z depth has no clip planes");
  z_with_planes.depth_kind = DepthKind::Distance;
  z_with_planes.near.reset();
  expect_invalid([&] { StoredDepth(z_with_planes, view, "depth.exr"); }, "distance depth has no clip planes");
  FrameConvention zero_scale;
  zero_scale.depth_scale = 0.0;
  expect_invalid([&] { StoredDepth(zero_scale, view, "depth.exr"); }, "depth scale");
  // A scale that overflows a stored depth to infinity would pass every comparison.
  FrameConvention huge_scale;
  huge_scale.depth_scale = 1e308;
  expect_invalid([&] { StoredDepth(huge_scale, view, "depth.exr").read(5.0, 1, 2); }, "pixel (1, 2) has depth 5 times the depth scale");
}

}  // namespace
}  // namespace sightline::check
