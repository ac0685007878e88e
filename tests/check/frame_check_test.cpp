// Checker::check_frame: frames made "elsewhere" (here: the z-buffer's, rewritten in each depth kind
// and then corrupted in known ways) are classified to the pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <string>
#include <tuple>
#include <glm/geometric.hpp>

#include <sightline/checker.hpp>
#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "core/view_transform.hpp"
#include "tests/support/calibrated_camera.hpp"
#include "tests/support/scene_builder.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

struct Fixture {
  Renderer renderer{load_scene(testing::data_dir() / "default" / "scene.json")};
  Camera camera = renderer.scene().camera("", 200, 150);
  Frame frame = renderer.render(camera, Method::ZBuffer).frame;
  Checker checker{renderer};

  ExternalFrame external(bool depth, bool ids) const {
    ExternalFrame f;
    f.width = frame.width;
    f.height = frame.height;
    if (depth) f.depth.assign(frame.depth.begin(), frame.depth.end());
    if (ids) f.id = frame.id;
    return f;
  }
  std::pair<int, int> covered_block(int side) const;
};

// The top-left corner of a block of side x side pixels inside the frame's coverage, away from its
// border; (-1, -1) when there is none.
std::pair<int, int> covered_block(const Frame& frame, int side) {
  for (int y = frame.height / 3; y + side < frame.height; ++y)
    for (int x = frame.width / 3; x + side < frame.width; ++x) {
      bool all = true;
      for (int dy = 0; dy < side && all; ++dy)
        for (int dx = 0; dx < side && all; ++dx) all = frame.hit(frame.index(x + dx, y + dy));
      if (all) return {x, y};
    }
  return {-1, -1};
}

std::pair<int, int> Fixture::covered_block(int side) const { return sightline::covered_block(frame, side); }

// Each of `frames` (the frame of `camera`, with or without ids) with its depth 1% off on a 10x10
// block inside the coverage has exactly that block's 100 pixels wrong, all of class depth.
void expect_an_offset_block_is_depth(const Checker& checker, const Camera& camera, const Frame& frame,
                                     std::initializer_list<const ExternalFrame*> frames, const FrameConvention& convention,
                                     const std::string& what) {
  const auto [bx, by] = covered_block(frame, 10);
  ASSERT_GE(bx, 0) << what;
  for (const ExternalFrame* e : frames) {
    ExternalFrame off = *e;
    for (int y = by; y < by + 10; ++y)
      for (int x = bx; x < bx + 10; ++x) off.depth[frame.index(x, y)] *= 1.01;
    const FrameCheck c = checker.check_frame(camera, off, convention);
    EXPECT_EQ(c.count(PixelClass::Depth), 100u) << "ids " << !e->id.empty() << ", " << what;
    EXPECT_EQ(c.wrong_pixels(), 100u) << "ids " << !e->id.empty() << ", " << what;
  }
}

Fixture& fixture() {
  static Fixture f;
  return f;
}

std::uint64_t total(const FrameCheck& c) {
  std::uint64_t n = 0;
  for (std::uint64_t k : c.counts) n += k;
  return n;
}

TEST(FrameCheck, TheZBuffersOwnFrameHasNoWrongPixelsWithDepthIdsOrBoth) {
  Fixture& f = fixture();
  for (const auto& [depth, ids] : {std::pair{true, true}, std::pair{true, false}, std::pair{false, true}}) {
    const FrameCheck c = f.checker.check_frame(f.camera, f.external(depth, ids), {});
    EXPECT_EQ(c.wrong_pixels(), 0u) << "depth " << depth << " ids " << ids;
    EXPECT_GT(c.count(PixelClass::Agree), f.frame.pixel_count() * 9 / 10);
    EXPECT_EQ(total(c), f.frame.pixel_count());
    EXPECT_EQ(c.classes.size(), f.frame.pixel_count());
    EXPECT_TRUE(c.diagnosis.empty());
  }
}

TEST(FrameCheck, EveryDepthKindOfTheSameFrameAgrees) {
  Fixture& f = fixture();
  const double n = 0.05, fa = 200.0;
  const FrameConvention window{.depth_kind = DepthKind::Window, .near = n, .far = fa};
  const FrameConvention window24{.depth_kind = DepthKind::Window, .near = n, .far = fa, .depth_bits = 24};
  const FrameConvention reversed{.depth_kind = DepthKind::Reversed, .near = n, .far = fa};
  const FrameConvention distance{.depth_kind = DepthKind::Distance};
  const FrameConvention millimetres{.depth_scale = 1e-3, .depth_bits = 16};
  const CameraIntrinsics k = intrinsics_of(f.camera, PixelCenters::Integer);
  ExternalFrame w = f.external(true, false), w24 = w, r = w, t = w, mm = w;
  for (std::size_t i = 0; i < w.depth.size(); ++i) {
    const double z = w.depth[i];
    const bool hit = std::isfinite(z);
    const double u = static_cast<double>(i % w.width), v = static_cast<double>(i / w.width);
    const double a = (u - k.k[2][0]) / k.k[0][0], b = (v - k.k[2][1]) / k.k[1][1];
    const double window_value = fa * (z - n) / (z * (fa - n));
    w.depth[i] = hit ? double(float(window_value)) : 1.0;
    w24.depth[i] = hit ? std::round(window_value * 16777215.0) / 16777215.0 : 1.0;
    r.depth[i] = hit ? double(float(n * (fa - z) / (z * (fa - n)))) : 0.0;
    t.depth[i] = hit ? double(float(z * std::sqrt(1.0 + a * a + b * b))) : INFINITY;
    mm.depth[i] = hit ? std::round(z * 1000.0) : 0.0;
  }
  EXPECT_EQ(f.checker.check_frame(f.camera, w, window).wrong_pixels(), 0u);
  EXPECT_EQ(f.checker.check_frame(f.camera, w24, window24).wrong_pixels(), 0u);
  EXPECT_EQ(f.checker.check_frame(f.camera, r, reversed).wrong_pixels(), 0u);
  EXPECT_EQ(f.checker.check_frame(f.camera, t, distance).wrong_pixels(), 0u);
  EXPECT_EQ(f.checker.check_frame(f.camera, mm, millimetres).wrong_pixels(), 0u);
  // Read in the wrong kind they are wrong nearly everywhere the frame hits.
  EXPECT_GT(f.checker.check_frame(f.camera, w, {}).wrong_pixels(), covered_pixels(f.frame) * 9 / 10);
  EXPECT_GT(f.checker.check_frame(f.camera, t, {}).count(PixelClass::Depth), covered_pixels(f.frame) / 4);
}

TEST(FrameCheck, AnOrthographicFrameInEveryDepthKindAgreesAndItsCorruptionsAreCaught) {
  // Parallel rays: glOrtho's window depth is affine in the depth, distance along a ray is depth.
  Fixture& f = fixture();
  const Camera ortho = testing::orthographic_variant(f.camera);
  const Frame frame = f.renderer.render(ortho, Method::ZBuffer).frame;
  ASSERT_GT(covered_pixels(frame), frame.pixel_count() / 10);
  const double n = 0.05, fa = 200.0;
  const FrameConvention window{.depth_kind = DepthKind::Window, .near = n, .far = fa};
  const FrameConvention window24{.depth_kind = DepthKind::Window, .near = n, .far = fa, .depth_bits = 24};
  const FrameConvention reversed{.depth_kind = DepthKind::Reversed, .near = n, .far = fa};
  const FrameConvention distance{.depth_kind = DepthKind::Distance};
  ExternalFrame z{frame.width, frame.height, std::vector<double>(frame.depth.begin(), frame.depth.end()), frame.id};
  ExternalFrame w = z, w24 = z, r = z;
  for (std::size_t i = 0; i < z.depth.size(); ++i) {
    const double d = z.depth[i];
    const bool hit = std::isfinite(d);
    const double window_value = (d - n) / (fa - n);
    w.depth[i] = hit ? double(float(window_value)) : 1.0;
    w24.depth[i] = hit ? std::round(window_value * 16777215.0) / 16777215.0 : 1.0;
    r.depth[i] = hit ? double(float(1.0 - window_value)) : 0.0;
  }
  ExternalFrame ids_only = z, depth_only = z;
  ids_only.depth.clear();
  depth_only.id.clear();
  for (const auto& [name, e, convention] :
       {std::tuple{"z", &z, FrameConvention{}}, std::tuple{"ids", &ids_only, FrameConvention{}},
        std::tuple{"depth", &depth_only, FrameConvention{}}, std::tuple{"distance", &z, distance},
        std::tuple{"window", &w, window}, std::tuple{"window24", &w24, window24}, std::tuple{"reversed", &r, reversed}}) {
    const FrameCheck c = f.checker.check_frame(ortho, *e, convention);
    EXPECT_EQ(c.wrong_pixels(), 0u) << name;
    EXPECT_GT(c.count(PixelClass::Agree), frame.pixel_count() * 9 / 10) << name;
  }
  EXPECT_GT(f.checker.check_frame(ortho, w, {}).wrong_pixels(), covered_pixels(frame) * 9 / 10);  // window read as z
  // A 1% depth offset on a block, with and without ids: exactly the block.
  expect_an_offset_block_is_depth(f.checker, ortho, frame, {&z, &depth_only}, {}, "orthographic");
}

TEST(FrameCheck, AFrameThroughALensIsJudgedOnEachPixelsOwnRay) {
  // The distorted z-buffer's frame as another renderer's: ids and depth, either alone, depth along
  // the ray; a 1% depth offset on a block is exactly the block; the unlensed frame is wrong. At the
  // tolerance of 7 sub-pixel bits: that z-buffer snaps its samples as well as the vertices to 8.
  Fixture& f = fixture();
  const FrameConvention seven{.subpixel_bits = 7};
  for (int variant = 0; variant < 3; ++variant) {
    const Camera lensed = testing::lens_variant(f.camera, variant);
    const Frame frame = f.renderer.render(lensed, Method::ZBuffer).frame;
    ASSERT_GT(covered_pixels(frame), frame.pixel_count() / 10);
    const ViewTransform view = make_view_transform(lensed);
    ExternalFrame z{frame.width, frame.height, std::vector<double>(frame.depth.begin(), frame.depth.end()), frame.id};
    ExternalFrame ids_only = z, depth_only = z, distance = z;
    ids_only.depth.clear();
    depth_only.id.clear();
    for (std::size_t i = 0; i < z.depth.size(); ++i)
      distance.depth[i] = double(float(z.depth[i] * glm::length(view.pixel_ray_direction(int(i % z.width), int(i / z.width)))));
    for (const auto& [name, e, convention] :
         {std::tuple{"z", &z, seven}, std::tuple{"ids", &ids_only, seven}, std::tuple{"depth", &depth_only, seven},
          std::tuple{"distance", &distance, FrameConvention{.depth_kind = DepthKind::Distance, .subpixel_bits = 7}}}) {
      const FrameCheck c = f.checker.check_frame(lensed, *e, convention);
      EXPECT_EQ(c.wrong_pixels(), 0u) << name << " through lens " << variant;
      EXPECT_GT(c.count(PixelClass::Agree), frame.pixel_count() * 9 / 10) << name;
    }
    expect_an_offset_block_is_depth(f.checker, lensed, frame, {&z, &depth_only}, seven, "lens " + std::to_string(variant));
    Camera pinhole = lensed;
    pinhole.distortion.reset();
    const Frame unlensed = f.renderer.render(pinhole, Method::ZBuffer).frame;
    const ExternalFrame wrong{unlensed.width, unlensed.height, std::vector<double>(unlensed.depth.begin(), unlensed.depth.end()), unlensed.id};
    EXPECT_GT(f.checker.check_frame(lensed, wrong, seven).wrong_pixels(), covered_pixels(frame) / 20) << "lens " << variant;
  }
}

TEST(FrameCheck, IdsSwappedToATriangleFarAwayAreEachAnError) {
  Fixture& f = fixture();
  const auto [bx, by] = f.covered_block(6);
  ASSERT_GE(bx, 0);
  // A visible triangle whose every pixel is far from the block: none of its edges is near.
  std::uint32_t other = kNoHit;
  for (int y = 0; y < f.frame.height && other == kNoHit; ++y)
    for (int x = 0; x < f.frame.width && other == kNoHit; ++x)
      if (f.frame.hit(f.frame.index(x, y)) && std::abs(x - bx) + std::abs(y - by) > 60) other = f.frame.id[f.frame.index(x, y)];
  ASSERT_NE(other, kNoHit);
  ExternalFrame e = f.external(false, true);
  for (int y = by; y < by + 6; ++y)
    for (int x = bx; x < bx + 6; ++x) e.id[f.frame.index(x, y)] = other;
  const FrameCheck c = f.checker.check_frame(f.camera, e, {});
  EXPECT_EQ(c.count(PixelClass::Error), 36u);
  EXPECT_EQ(c.wrong_pixels(), 36u);
  for (int y = by; y < by + 6; ++y)
    for (int x = bx; x < bx + 6; ++x) EXPECT_EQ(c.classes[f.frame.index(x, y)], PixelClass::Error);
  ASSERT_EQ(c.listed.size(), 32u);  // the 32 worst of the 36
  for (std::size_t k = 0; k < c.listed.size(); ++k) {
    EXPECT_EQ(c.listed[k].frame_id, other);
    EXPECT_TRUE(c.listed[k].x >= bx && c.listed[k].x < bx + 6 && c.listed[k].y >= by && c.listed[k].y < by + 6);
    if (k > 0) {
      EXPECT_GE(c.listed[k - 1].edge_distance_px, c.listed[k].edge_distance_px);  // farthest from an edge first
    }
  }
  for (const FramePixel& p : c.listed)  // not edges: beyond 8-bit snapping from every edge of both
    EXPECT_GT(p.edge_distance_px, Checker::snap_tolerance_px(8)) << p.x << ", " << p.y;
}

TEST(FrameCheck, ADepthOffsetOfOnePercentIsDepthAtEveryPixelOfTheRegionWithOrWithoutIds) {
  Fixture& f = fixture();
  const auto [bx, by] = f.covered_block(10);
  ASSERT_GE(bx, 0);
  for (const bool ids : {true, false}) {
    ExternalFrame e = f.external(true, ids);
    for (int y = by; y < by + 10; ++y)
      for (int x = bx; x < bx + 10; ++x) e.depth[f.frame.index(x, y)] *= 1.01;
    const FrameCheck c = f.checker.check_frame(f.camera, e, {});
    EXPECT_EQ(c.count(PixelClass::Depth), 100u) << "ids " << ids;
    EXPECT_EQ(c.wrong_pixels(), 100u) << "ids " << ids;
    ASSERT_FALSE(c.listed.empty());
    EXPECT_EQ(c.listed[0].cls, PixelClass::Depth);
    EXPECT_NEAR(c.listed[0].frame_depth, 1.01 * c.listed[0].reference_depth, 1e-4 * c.listed[0].reference_depth);
  }
}

// Two squares facing the eye at depth 300, `gap` apart, the farther one larger; a frame of ids that
// shows the farther square everywhere (as a renderer whose depth test cannot tell them apart).
struct StackedSquares {
  explicit StackedSquares(double gap) {
    scene.source = "stacked squares";
    const auto square = [](double half, double z) {
      return std::vector<glm::dvec3>{{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
    };
    Scene farther_alone;
    farther_alone.source = "farther square";
    for (Scene* s : {&scene, &farther_alone}) testing::append_mesh(*s, square(60, -300 - gap), {{0, 1, 2}, {0, 2, 3}}, "farther");
    testing::append_mesh(scene, square(40, -300), {{0, 1, 2}, {0, 2, 3}}, "nearer");  // triangles 2, 3
    camera.eye = {0.3, 0.2, 0};
    camera.target = {0.3, 0.2, -1};
    camera.fov_y_deg = 25;
    camera.width = 64;
    camera.height = 48;
    camera.near = 0.4;
    camera.far = 3000;
    const Frame f = Renderer(farther_alone).render(camera, Method::ZBuffer).frame;
    frame = {f.width, f.height, {}, f.id};
  }
  Scene scene;
  Camera camera;
  ExternalFrame frame;
};

FrameConvention window_24(const Camera& camera) {
  FrameConvention c;
  c.depth_kind = DepthKind::Window;
  c.near = camera.near;
  c.far = camera.far;
  c.depth_bits = 24;
  return c;
}

// A 24-bit window depth buffer with near 0.4 resolves about 0.067 at depth 300 (z^2 / n 2^-22 and
// change): squares 0.02 apart are one depth to it, and either is its answer; 1.0 apart they are not.
// Float z (the default convention) resolves 2^-20 z, 0.0003: the farther square is wrong.
TEST(FrameCheck, SurfacesWithinTheRenderersDepthPrecisionTieAndFartherApartAreErrors) {
  const StackedSquares close(0.02);
  const Renderer renderer(close.scene);
  const Checker checker(renderer);
  const FrameCheck tie = checker.check_frame(close.camera, close.frame, window_24(close.camera));
  EXPECT_EQ(tie.wrong_pixels(), 0u);
  EXPECT_GT(tie.count(PixelClass::DepthTie), std::uint64_t(close.camera.width * close.camera.height / 4));
  const FrameCheck as_float_z = checker.check_frame(close.camera, close.frame, {});
  EXPECT_EQ(as_float_z.count(PixelClass::Error), tie.count(PixelClass::DepthTie));
  EXPECT_EQ(as_float_z.count(PixelClass::DepthTie), 0u);

  const StackedSquares apart(1.0);
  const Renderer apart_renderer(apart.scene);
  const FrameCheck wrong = Checker(apart_renderer).check_frame(apart.camera, apart.frame, window_24(apart.camera));
  EXPECT_EQ(wrong.count(PixelClass::Error), tie.count(PixelClass::DepthTie));
  EXPECT_EQ(wrong.count(PixelClass::DepthTie), 0u);
}

TEST(FrameCheck, BackgroundWhereTheSceneIsAndHitsOnBackgroundAreCoverage) {
  Fixture& f = fixture();
  const auto [bx, by] = f.covered_block(5);
  ASSERT_GE(bx, 0);
  ExternalFrame e = f.external(true, true);
  for (int y = by; y < by + 5; ++y)
    for (int x = bx; x < bx + 5; ++x) {
      e.id[f.frame.index(x, y)] = 0xFFFFFFFFu;
      e.depth[f.frame.index(x, y)] = INFINITY;
    }
  const FrameCheck c = f.checker.check_frame(f.camera, e, {});
  EXPECT_GE(c.count(PixelClass::Coverage), 20u);  // the block's border pixels may lie on edges
  EXPECT_EQ(c.wrong_pixels(), c.count(PixelClass::Coverage));
  EXPECT_LE(c.wrong_pixels() + c.count(PixelClass::Edge), 25u + f.checker.check_frame(f.camera, f.external(true, true), {}).count(PixelClass::Edge));
}

TEST(FrameCheck, AFrameFlippedUpsideDownIsDiagnosedAsSuch) {
  Fixture& f = fixture();
  for (const bool ids : {true, false}) {
    const ExternalFrame e = f.external(true, ids);
    ExternalFrame flipped = e;
    for (int y = 0; y < e.height; ++y)
      for (int x = 0; x < e.width; ++x) {
        const std::size_t from = f.frame.index(x, e.height - 1 - y), to = f.frame.index(x, y);
        flipped.depth[to] = e.depth[from];
        if (ids) flipped.id[to] = e.id[from];
      }
    const FrameCheck c = f.checker.check_frame(f.camera, flipped, {});
    EXPECT_GT(c.wrong_pixels(), 100u);
    EXPECT_NE(c.diagnosis.find("flipped vertically"), std::string::npos) << c.diagnosis;
  }
}

TEST(FrameCheck, AFrameOfACameraMovedSidewaysIsWrongAtMostPixels) {
  Fixture& f = fixture();
  Camera other = f.camera;
  other.eye += 0.05 * glm::length(f.camera.target - f.camera.eye) * glm::normalize(glm::cross(f.camera.target - f.camera.eye, f.camera.up));
  const Frame moved = f.renderer.render(other, Method::ZBuffer).frame;
  ExternalFrame e{moved.width, moved.height, std::vector<double>(moved.depth.begin(), moved.depth.end()), moved.id};
  const FrameCheck c = f.checker.check_frame(f.camera, e, {});
  EXPECT_GT(c.wrong_pixels(), covered_pixels(f.frame) / 2);
  EXPECT_TRUE(c.diagnosis.empty());  // not a flip
}

TEST(FrameCheck, IdOffsetAndNoHitIdFollowTheRenderersConvention) {
  Fixture& f = fixture();
  ExternalFrame e = f.external(false, true);
  for (std::uint32_t& id : e.id) id = id == kNoHit ? 0u : id + 1u;  // nvdiffrast: 0 is background
  EXPECT_EQ(f.checker.check_frame(f.camera, e, {.id_offset = 1, .no_hit_id = 0}).wrong_pixels(), 0u);
  EXPECT_THROW(f.checker.check_frame(f.camera, e, {}), Error);  // ids beyond the scene as given
}

void expect_invalid(const std::function<void()>& call, const std::string& needle) {
  try {
    call();
    ADD_FAILURE() << "no error; expected one mentioning " << needle;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
    EXPECT_EQ(e.subject(), "their.exr");
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(FrameCheck, BadFramesAreRefusedNamingTheFrameAndTheProblem) {
  Fixture& f = fixture();
  const auto check = [&](const ExternalFrame& e, const FrameConvention& c = {}) { f.checker.check_frame(f.camera, e, c, "their.exr"); };
  ExternalFrame small = f.external(true, true);
  small.width = 100;
  expect_invalid([&] { check(small); }, "the frame is 100x150, the camera 200x150");
  expect_invalid([&] { check(f.external(false, false)); }, "neither depth nor ids");
  ExternalFrame nan = f.external(true, false);
  nan.depth[f.frame.index(7, 9)] = std::nan("");
  expect_invalid([&] { check(nan); }, "pixel (7, 9) has a NaN depth");
  ExternalFrame beyond = f.external(false, true);
  beyond.id[f.frame.index(3, 2)] = static_cast<std::uint32_t>(f.renderer.scene().triangles.size());
  expect_invalid([&] { check(beyond); }, "pixel (3, 2) holds id");
  expect_invalid([&] { check(f.external(false, true), {.id_offset = UINT32_MAX - 5}); }, "do not fit in 32-bit ids");
  expect_invalid([&] { check(f.external(true, false), {.depth_kind = DepthKind::Window}); }, "near and far");
  expect_invalid([&] { check(f.external(true, false), {.subpixel_bits = 0}); }, "subpixel bits");
  // Bits on float linear depth: the precision would be a whole stored unit (a depth 10% off passed).
  expect_invalid([&] { check(f.external(true, false), {.depth_bits = 16}); }, "depth bits 16 say the z depth holds integers");
}

}  // namespace
}  // namespace sightline
