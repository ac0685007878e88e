// The distorted camera's z-buffer against three oracles: the pinhole z-buffer (a lens with zero
// coefficients samples the pixel centres, so the frames are equal bit for bit), the ray caster
// (per pixel: the same surface except within snapping of an edge, the same depth), and itself at
// other thread counts and poses.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <sightline/error.hpp>
#include <sightline/scene.hpp>

#include "core/view_transform.hpp"
#include "raster/irregular_zbuffer.hpp"
#include "raycast/ray_caster.hpp"
#include "tests/support/calibrated_camera.hpp"
#include "tests/support/shared_paths.hpp"

namespace sightline::raster {
namespace {

const Scene& default_scene() {
  static const Scene scene = load_scene(testing::data_dir() / "default" / "scene.json");
  return scene;
}

Camera main_view(int width, int height) {
  Camera c;
  c.eye = {3.2, 2.4, 5.2};
  c.target = {0, 0.7, 0};
  c.up = {0, 1, 0};
  c.width = width;
  c.height = height;
  c.near = 0.1;
  c.far = 30;
  return c;
}

Distortion opencv_lens() {
  Distortion d;
  d.k1 = -0.12;
  d.k2 = 0.02;
  d.p1 = 0.001;
  d.p2 = -0.0005;
  return d;
}

Distortion fisheye_lens() {
  Distortion d;
  d.model = Distortion::Model::Fisheye;
  d.k1 = 0.05;
  d.k2 = -0.01;
  return d;
}

Camera with_lens(Camera c, const Distortion& d) {
  c.distortion = d;
  validate_camera(c, "test camera");
  return c;
}

ZBufferOptions options_without_colour() {
  ZBufferOptions o;
  o.cull = CullMode::Off;
  o.resolve_colors = false;
  return o;
}

TEST(IrregularZBuffer, ZeroCoefficientsGiveThePinholeFrameBitForBit) {
  for (int variant = 0; variant < 4; ++variant) {  // both pixel-centre conventions, off-centre K
    const Camera pinhole = testing::calibrated_variant(main_view(240, 136), variant);
    const Camera lens = with_lens(pinhole, Distortion{});
    const Frame expected = render_zbuffer_reference(default_scene(), pinhole, options_without_colour());
    const Frame got = render_zbuffer_irregular(default_scene(), lens, options_without_colour());
    ASSERT_EQ(got.id, expected.id) << "variant " << variant;
    for (std::size_t i = 0; i < got.depth.size(); ++i)
      ASSERT_TRUE(got.depth[i] == expected.depth[i] || (std::isinf(got.depth[i]) && std::isinf(expected.depth[i])))
          << "variant " << variant << " pixel " << i;
  }
}

// Where the pixel's undistorted ray meets the plane, and the distance there from the projected
// boundary of triangle `id` (plane pixels; infinite for a triangle reaching behind the eye).
struct PlaneProbe {
  const Scene& scene;
  ViewTransform lens, plane;

  glm::dvec2 project(const glm::dvec3& p) const {
    const ClipPoint c = plane.to_clip(p);
    return {(c.x / c.w + 1.0) * 0.5 * plane.width, (1.0 - c.y / c.w) * 0.5 * plane.height};
  }
  double distance_to_boundary(int x, int y, std::uint32_t id) const {
    if (id == kNoHit) return INFINITY;
    const glm::dvec2 s = project(lens.eye + lens.pixel_ray_direction(x, y));
    double nearest = INFINITY;
    for (int i = 0; i < 3; ++i) {
      const glm::dvec3& a = scene.vertices[scene.triangles[id][i]];
      const glm::dvec3& b = scene.vertices[scene.triangles[id][(i + 1) % 3]];
      if (plane.depth_of(a) <= 0.0 || plane.depth_of(b) <= 0.0) return INFINITY;
      const glm::dvec2 pa = project(a), pb = project(b);
      const glm::dvec2 ab = pb - pa;
      const double t = std::clamp(glm::dot(s - pa, ab) / std::max(glm::dot(ab, ab), 1e-300), 0.0, 1.0);
      nearest = std::min(nearest, glm::length(s - (pa + t * ab)));
    }
    return nearest;
  }
};

// Per pixel against the ray caster's undistorted rays: ids differ only where the ray passes within
// the z-buffer's snapping (1/256 pixel, with float slack) of an edge of one of the two surfaces,
// and rarely; where the ids agree, so does the depth, to float32's interpolation.
void expect_agrees_with_the_ray_caster(const Camera& camera) {
  const Frame z = render_zbuffer_irregular(default_scene(), camera, options_without_colour());
  const Frame cast = raycast::RayCaster(default_scene()).render(camera, nullptr, nullptr, false);
  const PlaneProbe probe{default_scene(), make_view_transform(camera),
                         make_view_transform(undistorted_plane_camera(camera, make_distorted_samples(camera, 8)))};
  std::size_t differ = 0, hits = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const std::size_t i = z.index(x, y);
      if (z.id[i] == cast.id[i]) {
        if (z.id[i] != kNoHit) {
          ++hits;
          EXPECT_NEAR(z.depth[i], cast.depth[i], 2e-6 * cast.depth[i]) << x << "," << y;
        }
        continue;
      }
      ++differ;
      const double edge = std::min(probe.distance_to_boundary(x, y, z.id[i]), probe.distance_to_boundary(x, y, cast.id[i]));
      EXPECT_LT(edge, 0.01) << "pixel " << x << "," << y << ": z-buffer " << z.id[i] << ", ray caster " << cast.id[i];
    }
  EXPECT_GT(hits, z.id.size() / 4);
  EXPECT_LT(differ, z.id.size() / 1000) << differ << " pixels differ";
}

TEST(IrregularZBuffer, AgreesWithTheRayCasterPerPixelThroughOpenCvAndFisheyeLenses) {
  for (int variant = 0; variant < 2; ++variant) {
    const Camera pinhole = testing::calibrated_variant(main_view(480, 270), variant);
    expect_agrees_with_the_ray_caster(with_lens(pinhole, opencv_lens()));
    expect_agrees_with_the_ray_caster(with_lens(pinhole, fisheye_lens()));
  }
}

TEST(IrregularZBuffer, SamplesDependOnTheLensNotThePose) {
  const Camera a = with_lens(testing::calibrated_variant(main_view(200, 120), 1), opencv_lens());
  Camera b = a;
  b.eye = {-4.1, 1.3, 2.2};
  b.target = {0.3, 0.2, -0.4};
  const DistortedSamples sa = make_distorted_samples(a, 8), sb = make_distorted_samples(b, 8);
  EXPECT_TRUE(sa.fit(b, 8));
  EXPECT_FALSE(sa.fit(b, 9));
  ASSERT_EQ(sa.samples.size(), sb.samples.size());
  for (std::size_t i = 0; i < sa.samples.size(); ++i) {
    EXPECT_EQ(sa.samples[i].x, sb.samples[i].x);
    EXPECT_EQ(sa.samples[i].pixel, sb.samples[i].pixel);
    EXPECT_EQ(sa.samples[i].dx, sb.samples[i].dx);
  }
  // Given samples give the frame computed ones give, for another pose too.
  const Frame own = render_zbuffer_irregular(default_scene(), b, options_without_colour());
  const Frame given = render_zbuffer_irregular(default_scene(), b, options_without_colour(), nullptr, &sa);
  EXPECT_EQ(own.id, given.id);
  EXPECT_EQ(own.depth, given.depth);
}

TEST(IrregularZBuffer, TheFrameIsTheSameAtAnyThreadCount) {
  const Camera camera = with_lens(testing::calibrated_variant(main_view(320, 180), 2), fisheye_lens());
  Frame one;
  tbb::task_arena(1).execute([&] { one = render_zbuffer_irregular(default_scene(), camera, options_without_colour()); });
  const Frame all = render_zbuffer_irregular(default_scene(), camera, options_without_colour());
  EXPECT_EQ(one.id, all.id);
  EXPECT_EQ(one.depth, all.depth);
}

TEST(IrregularZBuffer, ALensWhosePlaneIsTooLargeIsRefusedNamingTheRayCaster) {
  // A fisheye reaching 88 degrees off axis at the image's sides: its plane is tan(88) fx wide.
  Camera c = main_view(1000, 40);
  const double fx = 500.0 / (88.0 * M_PI / 180.0);
  c.pinhole = Pinhole{fx, fx, 499.5, 19.5, PixelCenters::Integer};
  Distortion d;
  d.model = Distortion::Model::Fisheye;
  c = with_lens(c, d);
  try {
    (void)render_zbuffer_irregular(default_scene(), c, options_without_colour());
    FAIL() << "rendered";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("method raycast"), std::string::npos) << e.what();
  }
}

TEST(IrregularZBuffer, OtherDepthFormatsAreRefused) {
  ZBufferOptions o = options_without_colour();
  o.depth_format = DepthFormat::Fixed24;
  EXPECT_THROW((void)render_zbuffer_irregular(default_scene(), with_lens(testing::calibrated_variant(main_view(64, 48), 0), Distortion{}), o), Error);
}

}  // namespace
}  // namespace sightline::raster
