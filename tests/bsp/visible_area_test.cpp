// Exact visible area per triangle: hand-worked cases (one triangle's shoelace area, half of a
// triangle hidden, coplanar duplicates), sub-pixel triangles between pixel centres, the total
// against exact coverage's covered area, the dense z-buffer sampler as an oracle, and thread
// independence. Every tolerance is the function's own stated bound unless the oracle's is larger.
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <limits>
#include <map>
#include <set>
#include <tbb/global_control.h>

#include "bsp/build_tree.hpp"
#include "bsp/exact_coverage.hpp"
#include "bsp/visible_area.hpp"
#include "check/check_views.hpp"
#include "mesh/camera_fit.hpp"
#include "mesh/generated_scenes.hpp"
#include "raster/render_zbuffer.hpp"
#include "tests/bsp/screen_scene.hpp"
#include "tests/support/calibrated_camera.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/shared_meshes.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::bsp {
namespace {

using testing::append_screen_polygon;
using testing::screen_camera;

constexpr double kUlp = std::numeric_limits<double>::epsilon() / 2;
const glm::vec3 kGrey{0.8f, 0.8f, 0.8f};

VisibleAreas visible(const Scene& scene, const Camera& camera, CullMode cull = CullMode::Off) {
  const Tree tree = build_tree(scene, {});
  return compute_visible_areas(scene, tree, camera, {cull});
}

std::map<std::uint32_t, double> by_id(const VisibleAreas& v) {
  std::map<std::uint32_t, double> m;
  for (const VisibleTriangle& t : v.triangles) m[t.triangle] = t.area_px2;
  return m;
}

// The triangle's vertices in pixel coordinates (all in front of the eye).
std::array<glm::dvec2, 3> project(const Scene& scene, const Camera& camera, std::uint32_t t) {
  const ViewTransform view = make_view_transform(camera);
  std::array<glm::dvec2, 3> p;
  for (int k = 0; k < 3; ++k) {
    const ClipPoint c = view.to_clip(scene.vertices[scene.triangles[t][static_cast<std::size_t>(k)]]);
    p[static_cast<std::size_t>(k)] = {(c.x / c.w + 1.0) * 0.5 * view.width, (1.0 - c.y / c.w) * 0.5 * view.height};
  }
  return p;
}

double shoelace(const std::array<glm::dvec2, 3>& p) {
  return 0.5 * std::abs((p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x));
}

double perimeter(const std::array<glm::dvec2, 3>& p) {
  return glm::length(p[1] - p[0]) + glm::length(p[2] - p[1]) + glm::length(p[0] - p[2]);
}

// A wall at depth `w` covering the whole image of `camera`, appended to the scene.
void append_wall(Scene& scene, const Camera& camera, double w) {
  const double x = camera.width, y = camera.height;
  append_screen_polygon(scene, camera, {{-1, -1}, {x + 1, -1}, {x + 1, y + 1}, {-1, y + 1}}, w, kGrey, "wall");
}

TEST(VisibleArea, TriangleFullyInViewHasItsShoelaceAreaAndSolidAngle) {
  Scene scene;
  scene.source = "one";
  testing::append_mesh(scene, {{-0.3, -0.2, -2.0}, {0.5, -0.1, -2.6}, {0.1, 0.4, -1.7}}, {{0, 1, 2}}, "tri", kGrey);
  const Camera camera = screen_camera(64, 48);
  const VisibleAreas v = visible(scene, camera);
  ASSERT_EQ(v.triangles.size(), 1u);
  const double expected = shoelace(project(scene, camera, 0));
  EXPECT_NEAR(v.triangles[0].area_px2, expected, v.error_bound_px2 + 1e-13 * expected);
  EXPECT_LT(v.error_bound_px2, 1e-9);
  // Solid angle from the world vertices directly (Van Oosterom-Strackee), a different route.
  const glm::dvec3 a = scene.vertices[0], b = scene.vertices[1], c = scene.vertices[2];
  const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
  const double omega = 2.0 * std::atan2(std::abs(glm::dot(a, glm::cross(b, c))),
                                        la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la);
  EXPECT_NEAR(v.triangles[0].solid_angle_sr, omega, 1e-12 * omega);
}

TEST(VisibleArea, FrontTriangleHidesHalfOfTheBackOne) {
  // As in the exact coverage test: the back triangle has area 4.5, the front hides x <= c of it.
  const double c = 3.5 - std::sqrt(4.5);
  const Camera camera = screen_camera();
  Scene scene;
  append_screen_polygon(scene, camera, {{0.5, 0.5}, {3.5, 0.5}, {0.5, 3.5}}, 2.0, kGrey, "back");
  append_screen_polygon(scene, camera, {{-1, -1}, {c, -1}, {c, 5}, {-1, 5}}, 1.0, kGrey, "front");
  const VisibleAreas v = visible(scene, camera);
  const std::map<std::uint32_t, double> area = by_id(v);
  EXPECT_NEAR(area.at(0), 2.25, v.error_bound_px2 + 1e-14);
  // The front quad is two triangles split along its diagonal, (-1, -1) .. (c, 5), inside the image
  // [0, c] x [0, 4]: together c * 4.
  EXPECT_NEAR(area.at(1) + area.at(2), 4.0 * c, v.error_bound_px2 + 1e-14);
  EXPECT_NEAR(v.covered_px2, 2.25 + 4.0 * c, v.error_bound_px2 + 1e-14);
}

TEST(VisibleArea, CoplanarOverlapGoesToTheSmallerId) {
  const Camera camera = screen_camera(16, 16);
  // Identical duplicates: the first (id 0) takes everything.
  Scene twins;
  for (const char* name : {"first", "second"})
    append_screen_polygon(twins, camera, {{2.3, 2.1}, {13.7, 3.2}, {6.1, 12.9}}, 3.0, kGrey, name);
  const VisibleAreas a = visible(twins, camera);
  ASSERT_EQ(a.triangles.size(), 1u);
  EXPECT_EQ(a.triangles[0].triangle, 0u);
  // A small triangle inside a big coplanar one, in both id orders: the smaller id wins the overlap.
  const std::vector<glm::dvec2> big = {{1.0, 1.0}, {15.0, 1.5}, {4.0, 15.0}}, small = {{4.2, 4.1}, {7.9, 4.6}, {5.0, 8.3}};
  const double big_area = shoelace({big[0], big[1], big[2]}), small_area = shoelace({small[0], small[1], small[2]});
  for (const bool small_first : {true, false}) {
    Scene scene;
    append_screen_polygon(scene, camera, small_first ? small : big, 3.0, kGrey, "a");
    append_screen_polygon(scene, camera, small_first ? big : small, 3.0, kGrey, "b");
    const VisibleAreas v = visible(scene, camera);
    const std::map<std::uint32_t, double> area = by_id(v);
    const double tolerance = v.error_bound_px2 + 1e-12;
    if (small_first) {
      EXPECT_NEAR(area.at(0), small_area, tolerance);
      EXPECT_NEAR(area.at(1), big_area - small_area, tolerance);
    } else {
      EXPECT_NEAR(area.at(0), big_area, tolerance);
      EXPECT_FALSE(area.count(1)) << "the later coplanar copy shows " << area.at(1);
    }
  }
}

TEST(VisibleArea, FindsEverySubPixelTriangleBetweenPixelCentres) {
  // A 32 x 24 grid of triangles a tenth of a pixel across, each between four pixel centres, in
  // front of a wall: sampling at pixel centres sees none of them, the exact method all of them.
  const Camera camera = screen_camera(32, 24);
  Scene scene;
  append_wall(scene, camera, 5.0);
  std::vector<double> expected;
  for (int j = 0; j < camera.height; ++j)
    for (int i = 0; i < camera.width; ++i) {
      const double x = i + 0.03 * (i % 7), y = j + 0.02 * (j % 5);  // pixel corners and a little off them
      const std::vector<glm::dvec2> tri = {{x - 0.05, y - 0.04}, {x + 0.07, y - 0.01}, {x, y + 0.06}};
      append_screen_polygon(scene, camera, tri, 2.0 + 0.01 * ((i + j) % 3), kGrey, "speck");
      expected.push_back(i == 0 || j == 0 ? -1.0 : shoelace({tri[0], tri[1], tri[2]}));  // clipped at the border
    }
  const VisibleAreas v = visible(scene, camera);
  const std::map<std::uint32_t, double> area = by_id(v);
  double specks = 0.0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const auto id = static_cast<std::uint32_t>(k + 2);  // after the wall's two triangles
    ASSERT_TRUE(area.count(id)) << "speck " << k << " not found";
    if (expected[k] > 0.0) {
      EXPECT_NEAR(area.at(id), expected[k], v.error_bound_px2 + 1e-14) << k;
    }
    specks += area.at(id);
  }
  EXPECT_NEAR(area.at(0) + area.at(1), camera.width * camera.height - specks, v.error_bound_px2 + 1e-10);
  EXPECT_NEAR(v.covered_px2, camera.width * camera.height, v.error_bound_px2 + 1e-10);
  // The solid angles add up to the image's: 4 asin(sin a sin b) for a pyramid of half-angles a, b.
  double solid = 0.0;
  for (const VisibleTriangle& t : v.triangles) solid += t.solid_angle_sr;
  const ViewTransform view = make_view_transform(camera);
  const double a = std::atan(1.0 / view.scale_x), b = std::atan(1.0 / view.scale_y);
  EXPECT_NEAR(solid, 4.0 * std::asin(std::sin(a) * std::sin(b)), 1e-12);
  // The sampled method misses every speck.
  raster::ZBufferOptions options;
  options.cull = CullMode::Off;
  const Frame frame = raster::render_zbuffer(scene, camera, options);
  for (const std::uint32_t id : frame.id) EXPECT_LT(id, 2u);
}

TEST(VisibleArea, FanOfNeedlesFindsEveryNeedleWithItsArea) {
  // 360 needles meeting off a pixel centre, 12 pixels long and a fifth of a pixel wide at the
  // rim, in front of a wall: each one's visible area is its shoelace area.
  const Camera camera = screen_camera(32, 32);
  Scene scene;
  append_wall(scene, camera, 5.0);
  const glm::dvec2 centre{16.3, 15.8};
  constexpr int n = 360;
  std::vector<double> expected;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2.0 * 3.141592653589793 * i / n, a1 = 2.0 * 3.141592653589793 * (i + 1) / n;
    const std::vector<glm::dvec2> needle = {centre, centre + 12.0 * glm::dvec2(std::cos(a0), std::sin(a0)),
                                            centre + 12.0 * glm::dvec2(std::cos(a1), std::sin(a1))};
    append_screen_polygon(scene, camera, needle, 2.0, kGrey, "needle");
    expected.push_back(shoelace({needle[0], needle[1], needle[2]}));
  }
  const VisibleAreas v = visible(scene, camera);
  const std::map<std::uint32_t, double> area = by_id(v);
  double fan = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto id = static_cast<std::uint32_t>(i + 2);
    ASSERT_TRUE(area.count(id)) << "needle " << i;
    EXPECT_NEAR(area.at(id), expected[static_cast<std::size_t>(i)], v.error_bound_px2 + 1e-12) << i;
    fan += area.at(id);
  }
  EXPECT_NEAR(area.at(0) + area.at(1) + fan, camera.width * camera.height, v.error_bound_px2 + 1e-10);
  // Sampling at pixel centres finds only some of them.
  raster::ZBufferOptions options;
  options.cull = CullMode::Off;
  const Frame frame = raster::render_zbuffer(scene, camera, options);
  std::set<std::uint32_t> seen(frame.id.begin(), frame.id.end());
  seen.erase(0), seen.erase(1);
  EXPECT_LT(seen.size(), static_cast<std::size_t>(n));
  std::printf("pixel centres see %zu of %d needles\n", seen.size(), n);
}

TEST(VisibleArea, FindsEverySliverBetweenPixelCentresInEveryDirection) {
  // Slivers a twentieth of a pixel wide and up to 30 pixels long, along the lines between rows and
  // columns of pixel centres and along diagonals between them (x - y = k + 1/2 passes 0.35 px from
  // every centre), in front of a wall: pixel centres see none, the exact method every one.
  const Camera camera = screen_camera(48, 40);
  Scene scene;
  append_wall(scene, camera, 5.0);
  std::vector<std::vector<glm::dvec2>> slivers;
  for (int j = 2; j < 38; j += 4) slivers.push_back({{3.0, j - 0.02}, {33.0, j + 0.03}, {3.0, j + 0.02}});     // along a row gap
  for (int i = 2; i < 46; i += 5) slivers.push_back({{i + 0.02, 4.0}, {i - 0.02, 4.0}, {i + 0.01, 35.0}});     // along a column gap
  for (int k = -4; k < 30; k += 7) {  // diagonals, inside the image
    const double c = k + 0.5;  // x - y = c, from y = 6 to y = 16
    slivers.push_back({{6 + c - 0.03, 6.0}, {16 + c + 0.03, 16.0}, {6 + c + 0.03, 6.0}});
  }
  std::vector<double> expected;
  double depth = 2.0;
  for (const auto& s : slivers) {
    append_screen_polygon(scene, camera, s, depth, kGrey, "sliver");
    depth += 0.01;  // crossing slivers: the nearer (earlier) one hides the later where they cross
    expected.push_back(shoelace({s[0], s[1], s[2]}));
  }
  const VisibleAreas v = visible(scene, camera);
  const std::map<std::uint32_t, double> area = by_id(v);
  double total = area.count(0) ? area.at(0) : 0.0;
  total += area.count(1) ? area.at(1) : 0.0;
  for (std::size_t k = 0; k < slivers.size(); ++k) {
    const auto id = static_cast<std::uint32_t>(k + 2);
    ASSERT_TRUE(area.count(id)) << "sliver " << k << " not found";
    EXPECT_LE(area.at(id), expected[k] + v.error_bound_px2) << k;  // crossings hide a little of some
    EXPECT_GT(area.at(id), 0.5 * expected[k]) << k;
    total += area.at(id);
  }
  EXPECT_NEAR(total, camera.width * camera.height, v.error_bound_px2 + 1e-10);
  raster::ZBufferOptions options;
  options.cull = CullMode::Off;
  const Frame frame = raster::render_zbuffer(scene, camera, options);
  std::set<std::uint32_t> seen(frame.id.begin(), frame.id.end());
  seen.erase(0), seen.erase(1);
  EXPECT_TRUE(seen.empty()) << seen.size() << " slivers won a pixel centre";
  std::printf("%zu slivers: exact finds %zu, pixel centres %zu\n", slivers.size(), area.size() - 2, seen.size());
}

TEST(VisibleArea, TotalEqualsExactCoverageAndFullImageOnRandomSoups) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Scene scene = testing::random_soup(seed, 40);
    const Camera camera = testing::random_camera(seed, 40, 30);
    const Tree tree = build_tree(scene, {});
    const VisibleAreas v = compute_visible_areas(scene, tree, camera, {CullMode::Off});
    const CoverageImage image = render_exact_coverage(scene, tree, camera, {{}, CullMode::Off});
    double covered = 0.0;
    for (const double c : image.coverage) covered += c;
    // The same parts summed in another order: a rounding per part at most.
    const double summing = 8.0 * kUlp * static_cast<double>(image.coverage.size()) * camera.width * camera.height;
    EXPECT_NEAR(v.covered_px2, covered, v.error_bound_px2 + summing) << "seed " << seed;
    // The near plane of seed 4 (inside the box) makes pixel coordinates, and so B, large.
    EXPECT_LT(v.error_bound_px2, 1e-5) << "seed " << seed;
    std::printf("seed %u: B = %.3g px^2, covered %.6f of %d px^2\n", seed, v.error_bound_px2, v.covered_px2, camera.width * camera.height);
  }
  // A wall behind the soup: everything is covered.
  Scene scene = testing::random_soup(5, 40);
  for (glm::dvec3& p : scene.vertices) p.z -= 3.0;  // in front of the camera at the origin
  const Camera camera = screen_camera(40, 30);
  append_wall(scene, camera, 6.0);
  const VisibleAreas v = visible(scene, camera);
  EXPECT_NEAR(v.covered_px2, camera.width * camera.height, v.error_bound_px2 + 1e-9);
}

// The dense sampler: the z-buffer at k x k samples per pixel counts each triangle's samples.
std::map<std::uint32_t, double> sampled_areas(const Scene& scene, const Camera& camera, CullMode cull, int k) {
  Camera big = camera;
  big.width *= k;
  big.height *= k;
  if (big.orthographic) big.orthographic->pixel_size /= k;
  raster::ZBufferOptions options;
  options.cull = cull;
  const Frame frame = raster::render_zbuffer(scene, big, options);
  std::map<std::uint32_t, double> area;
  for (const std::uint32_t id : frame.id)
    if (id != kNoHit) area[id] += 1.0 / (k * k);
  return area;
}

// `lens` turns each look-at camera into the camera tested (itself, or an orthographic one).
void expect_agreement_with_the_sampler(Camera (*lens)(const Camera&)) {
  // On a closed sphere with back faces culled, a front face's visible region is its projection,
  // so the sampler's error is at most the cells its edges cross: perimeter x spacing x sqrt(2).
  const Scene sphere = make_sphere_scene(3000);
  const Camera camera = lens(generated_scene_camera(64, 48));
  constexpr int k = 16;
  const VisibleAreas v = visible(sphere, camera, CullMode::Auto);
  const std::map<std::uint32_t, double> exact = by_id(v), sampled = sampled_areas(sphere, camera, CullMode::Auto, k);
  ASSERT_GT(sampled.size(), 500u);
  for (const auto& [id, area] : sampled) {
    ASSERT_TRUE(exact.count(id)) << "sampled triangle " << id << " missing from the exact set";
    const double tolerance = std::sqrt(2.0) * perimeter(project(sphere, camera, id)) / k + 2.0 / (k * k);
    EXPECT_NEAR(exact.at(id), area, tolerance) << id;
  }
  for (const auto& [id, area] : exact) {  // not sampled: small enough to fall between the samples
    if (!sampled.count(id)) {
      EXPECT_LE(area, std::sqrt(2.0) * perimeter(project(sphere, camera, id)) / k + 2.0 / (k * k)) << id;
    }
  }
  // Soups with occlusion: every sampled triangle is in the exact set and the totals agree.
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Scene scene = testing::random_soup(seed, 60);
    const Camera soup_camera = lens(testing::random_camera(seed, 40, 30));
    const VisibleAreas e = visible(scene, soup_camera);
    const std::map<std::uint32_t, double> ex = by_id(e), sa = sampled_areas(scene, soup_camera, CullMode::Off, k);
    double sampled_total = 0.0;
    for (const auto& [id, area] : sa) {
      EXPECT_TRUE(ex.count(id)) << "seed " << seed << ": sampled triangle " << id << " missing";
      sampled_total += area;
    }
    EXPECT_NEAR(e.covered_px2, sampled_total, 0.02 * soup_camera.width * soup_camera.height) << "seed " << seed;
  }
}

TEST(VisibleArea, AgreesWithTheZBufferAtSixteenBySixteenSamplesPerPixel) {
  expect_agreement_with_the_sampler([](const Camera& c) { return c; });
}

TEST(VisibleArea, AgreesWithTheZBufferThroughOrthographicCameras) {
  // Parallel rays: the tree ordered from the viewer's direction, fragments clipped on depth and
  // projected without a divide, the same sampler with pixels k times smaller.
  expect_agreement_with_the_sampler([](const Camera& c) { return testing::orthographic_variant(c); });
}

// Real meshes from several views (the manifest's and three around the bounds), back faces culled:
// every triangle the 16 x 16 sampler sees is in the exact set, and the areas agree within the
// sampler's resolution. A triangle's visible boundary is its own edges plus the occluding ones
// across it, which the projected perimeter does not count, so the per-triangle check allows a
// few exceptions and the sum is checked against the summed perimeters. Skipped without the corpus.
TEST(VisibleArea, AgreesWithTheDenseSamplerOnSharedMeshes) {
  SL_REQUIRE_SHARED_MESHES();
  constexpr int k = 16;
  for (const testing::SharedMeshView& view : testing::shared_mesh_views(testing::shared_meshes_dir())) {
    if (view.file != "objects/spot.ply" && view.file != "objects/fandisk.ply") continue;
    const Scene scene = load_scene(testing::shared_meshes_dir() / view.file);
    const Tree tree = build_tree(scene, {});
    std::vector<Camera> cameras = check::sphere_views(scene.bounds, 3, 80, 60);
    cameras.push_back(resolve_camera(view.spec, scene.bounds, view.file, 80, 60));
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      const std::string name = view.file + " camera " + std::to_string(c);
      const VisibleAreas v = compute_visible_areas(scene, tree, cameras[c], {CullMode::Auto});
      const std::map<std::uint32_t, double> exact = by_id(v), sampled = sampled_areas(scene, cameras[c], CullMode::Auto, k);
      std::size_t over = 0;
      double difference = 0.0, allowed = 0.0;
      for (const auto& [id, area] : sampled) {
        ASSERT_TRUE(exact.count(id)) << name << ": sampled triangle " << id << " missing from the exact set";
        const double tolerance = std::sqrt(2.0) * perimeter(project(scene, cameras[c], id)) / k + 2.0 / (k * k);
        over += std::abs(exact.at(id) - area) > tolerance;
        difference += std::abs(exact.at(id) - area);
        allowed += tolerance;
      }
      // The exact set's extra triangles win no sample: their visible regions hold no sample point,
      // so each must fit between samples, within the same resolution as a sampled area of 0.
      std::size_t extra = 0;
      for (const auto& [id, area] : exact) {
        if (sampled.count(id)) continue;
        ++extra;
        const double tolerance = std::sqrt(2.0) * perimeter(project(scene, cameras[c], id)) / k + 2.0 / (k * k);
        over += area > tolerance;
        difference += area;
        allowed += tolerance;
      }
      std::printf("%s: %zu sampled, %zu exact (%zu not sampled), %zu over the perimeter tolerance, sum |diff| %.3f of %.3f px^2\n",
                  name.c_str(), sampled.size(), exact.size(), extra, over, difference, allowed);
      EXPECT_LE(over, exact.size() / 50 + 1) << name;
      EXPECT_LE(difference, allowed) << name;
      EXPECT_GE(exact.size(), sampled.size()) << name;
    }
  }
}

TEST(VisibleArea, SameResultAtOneAndTwoThreads) {
  const Scene scene = make_soup_scene(400, 3);
  const Camera camera = generated_scene_camera(160, 120);
  const Tree tree = build_tree(scene, {});
  const VisibleAreas two = [&] {
    tbb::global_control two_threads(tbb::global_control::max_allowed_parallelism, 2);
    return compute_visible_areas(scene, tree, camera, {});
  }();
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const VisibleAreas one = compute_visible_areas(scene, tree, camera, {});
  ASSERT_EQ(one.triangles.size(), two.triangles.size());
  ASSERT_GT(one.triangles.size(), 100u);
  for (std::size_t i = 0; i < one.triangles.size(); ++i) {
    EXPECT_EQ(one.triangles[i].triangle, two.triangles[i].triangle);
    EXPECT_EQ(one.triangles[i].area_px2, two.triangles[i].area_px2);
    EXPECT_EQ(one.triangles[i].solid_angle_sr, two.triangles[i].solid_angle_sr);
  }
  EXPECT_EQ(one.error_bound_px2, two.error_bound_px2);
}

}  // namespace
}  // namespace sightline::bsp
