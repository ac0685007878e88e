// The certified reference against brute force: every triangle tested exactly at every pixel centre
// (pixel_ray_coverage, nearer_plane_along_pixel_ray; coincident planes to the smaller id) gives
// the same id at every pixel, on scenes made to fool float32: random soups with slivers and
// interpenetration, duplicated triangles, and stacks of layers 1e-7 .. 1e-12 apart.
#include "check/certified_reference.hpp"

#include <climits>
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <random>
#include <set>

#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>

#include "core/exact_predicates.hpp"
#include "core/pixel_ray_table.hpp"
#include "raster/plane_groups.hpp"
#include "raycast/ray_caster.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline::check {
namespace {

// The pixels a triangle may cover: its projection's bounding box and a pixel more when every
// vertex is in front of the eye (a sound filter: the exact test decides), else the whole plane.
// Pixel (x, y) is tested when its sample lies in [x0, x1 + 1] x [y0, y1 + 1].
struct PixelBox {
  int x0, y0, x1, y1;
};
PixelBox pixel_box(const ViewTransform& view, const PlanePoints& plane) {
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (const glm::dvec3& p : plane) {
    const ClipPoint c = view.to_clip(p);
    if (!(c.w > 1e-9)) return {INT_MIN / 2, INT_MIN / 2, INT_MAX / 2, INT_MAX / 2};
    const double x = (c.x / c.w + 1.0) * 0.5 * view.width, y = (1.0 - c.y / c.w) * 0.5 * view.height;
    lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
  }
  // Clamped as doubles: a far-projected corner (a huge focal length) is past any int.
  const auto to_int = [](double v) { return static_cast<int>(std::clamp(v, double(INT_MIN / 2), double(INT_MAX / 2))); };
  return {to_int(std::floor(lo_x - 1.5)), to_int(std::floor(lo_y - 1.5)), to_int(std::ceil(hi_x + 1.5)), to_int(std::ceil(hi_y + 1.5))};
}

// The exact answer at every pixel centre, by testing every triangle.
std::vector<std::uint32_t> brute_force_ids(const Scene& scene, const Camera& camera) {
  ViewTransform view = make_view_transform(camera);
  if (view.distortion) view = with_lens(view, std::make_shared<const LensPoints>(make_lens_points(view)));
  std::vector<PixelBox> boxes;
  for (const Triangle& t : scene.triangles)
    boxes.push_back(pixel_box(view, {scene.vertices[t[0]], scene.vertices[t[1]], scene.vertices[t[2]]}));
  std::vector<std::uint32_t> ids(static_cast<std::size_t>(camera.width) * camera.height, kNoHit);
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      std::uint32_t best = kNoHit;
      PlanePoints best_plane{};
      for (std::uint32_t id = 0; id < scene.triangles.size(); ++id) {
        // The box is on the pinhole plane, where a distorted pixel's centre is its sample.
        const PixelBox& b = boxes[id];
        const glm::dvec2 sample = view.pixel_sample(x, y);
        if (sample.x < b.x0 || sample.x > b.x1 + 1 || sample.y < b.y0 || sample.y > b.y1 + 1) continue;
        const Triangle& t = scene.triangles[id];
        const PlanePoints plane{scene.vertices[t[0]], scene.vertices[t[1]], scene.vertices[t[2]]};
        if (pixel_ray_coverage(view, x, y, plane[0], plane[1], plane[2]) == RayCoverage::Outside) continue;
        if (best == kNoHit || nearer_plane_along_pixel_ray(view, x, y, plane, best_plane) > 0) {
          best = id;
          best_plane = plane;
        }
      }
      ids[static_cast<std::size_t>(y) * camera.width + x] = best;
    }
  return ids;
}

void expect_exact_everywhere(const Scene& scene, const Camera& camera, const std::string& what,
                             ReferenceStats* stats_out = nullptr) {
  const Renderer renderer(scene);
  ReferenceStats stats;
  const Frame reference = Checker(renderer).reference(camera, 0, &stats);
  const std::vector<std::uint32_t> exact = brute_force_ids(scene, camera);
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < exact.size(); ++i)
    if (reference.id[i] != exact[i] && wrong++ < 5)
      ADD_FAILURE() << what << ": pixel (" << i % camera.width << ", " << i / camera.width << ") reference "
                    << reference.id[i] << ", exact " << exact[i];
  EXPECT_EQ(wrong, 0u) << what;
  EXPECT_LE(stats.corrected, stats.decided);
  EXPECT_EQ(stats.decided, stats.near_edge + stats.near_tie);
  if (stats_out) *stats_out = stats;
  std::printf("%s: %llu decided, %llu corrected, %.2f ms\n", what.c_str(), (unsigned long long)stats.decided,
              (unsigned long long)stats.corrected, stats.certify_ms);
}

TEST(CertifiedReference, RandomSoupsMatchBruteForceAtEveryPixel) {
  for (unsigned seed = 1; seed <= 6; ++seed)
    expect_exact_everywhere(testing::random_soup(seed, 200), testing::random_camera(seed, 72, 54),
                            "soup " + std::to_string(seed));
}

// A calibrated camera with the look-at camera's pose and about its field of view, through a lens.
Camera through_a_lens(Camera camera, const Distortion& lens) {
  camera.fov_y_deg = std::min(camera.fov_y_deg, 70.0);  // the fisheye's corners stay short of 90 degrees
  const double f = 0.5 * camera.height / std::tan(0.5 * camera.fov_y_deg * 3.141592653589793 / 180.0);
  camera.pinhole = Pinhole{f * 1.02, f, 0.53 * camera.width, 0.47 * camera.height, PixelCenters::Half};
  camera.distortion = lens;
  return camera;
}

TEST(CertifiedReference, RandomSoupsThroughALensMatchBruteForceAtEveryPixel) {
  const Distortion barrel{.k1 = -0.28, .k2 = 0.09, .p1 = 0.002, .p2 = -0.001};
  const Distortion pincushion{.k1 = 0.2, .k2 = 0.05, .k3 = 0.01};
  const Distortion fisheye{.model = Distortion::Model::Fisheye, .k1 = 0.05, .k2 = -0.01, .k3 = 0.002};
  for (unsigned seed = 1; seed <= 3; ++seed)
    for (const auto& [lens, name] : {std::pair{barrel, "barrel"}, std::pair{pincushion, "pincushion"}, std::pair{fisheye, "fisheye"}})
      expect_exact_everywhere(testing::random_soup(seed, 200), through_a_lens(testing::random_camera(seed, 72, 54), lens),
                              std::string(name) + " soup " + std::to_string(seed));
  expect_exact_everywhere(testing::with_duplicates(testing::random_soup(21, 60)), through_a_lens(testing::random_camera(5, 40, 30), barrel),
                          "duplicated soup through a lens");
}

// A grid whose vertex (i, j) lies on the pixel-centre ray of pixel (2i, 2j), at depth 3 plus up
// to `jitter`: every other pixel's sample is a vertex of the grid, to within the double rounding.
Scene grid_on_the_pixel_rays(const Camera& camera, double jitter) {
  ViewTransform view = make_view_transform(camera);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int columns = (camera.width - 1) / 2, rows = (camera.height - 1) / 2;
  std::vector<glm::dvec3> vertices;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= columns; ++i) vertices.push_back(view.eye + (3.0 + jitter * unit(rng)) * view.pixel_ray_direction(2 * i, 2 * j));
  Scene scene;
  scene.source = "grid on the pixel rays";
  testing::append_mesh(scene, vertices, testing::grid_triangles(columns, rows, rng), "grid");
  return scene;
}

TEST(CertifiedReference, AGridWithAVertexOnEveryOtherPixelRayThroughALensMatchesBruteForce) {
  Camera camera;
  camera.eye = {0.1, 0.2, 4};
  camera.target = {0, 0, 0};
  camera.fov_y_deg = 60;
  camera.width = 33;
  camera.height = 25;
  camera.near = 1;
  camera.far = 10;
  for (const Distortion& lens : {Distortion{.k1 = -0.3, .k2 = 0.1, .p1 = 0.003}, Distortion{.model = Distortion::Model::Fisheye, .k1 = 0.08}})
    for (const double jitter : {0.0, 0.5}) {
      const Camera lensed = through_a_lens(camera, lens);
      ReferenceStats stats;
      expect_exact_everywhere(grid_on_the_pixel_rays(lensed, jitter), lensed,
                              fmt::format("{} grid, jitter {}", distortion_model_name(lens.model), jitter), &stats);
      EXPECT_GE(stats.near_edge, 16u * 12u) << "every vertex is on a sample";
    }
}

// Straight down onto triangle_grid(_, 32, _) over [-1, 1]^2 from 4 units: one grid cell per pixel.
Camera one_pixel_per_grid_cell() {
  Camera camera;
  camera.eye = {0, 0, 4};
  camera.target = {0, 0, 0};
  camera.fov_y_deg = 2.0 * std::atan(0.25) * 180.0 / 3.141592653589793;
  camera.width = camera.height = 32;
  camera.near = 1;
  camera.far = 10;
  return camera;
}

TEST(CertifiedReference, AGridWhoseDiagonalsPassThroughPixelCentresMatchesBruteForce) {
  // One grid cell per pixel, seen straight from above: each cell's diagonal runs through its
  // pixel's centre, to within the double rounding of the camera, so float32 cannot decide it.
  for (const double jitter : {0.0, 1e-3}) {
    const Camera camera = one_pixel_per_grid_cell();
    ReferenceStats stats;
    const Scene grid = testing::triangle_grid(5, 32, jitter);
    expect_exact_everywhere(grid, camera, "grid, jitter " + std::to_string(jitter), &stats);
    if (jitter == 0.0) {
      EXPECT_GT(stats.near_edge, 32u * 32u / 2) << "most centres lie on a diagonal";
    }
  }
}

TEST(CertifiedReference, CoincidentSquaresBeforeAGridOfHiddenEdgesGoToTheSmallerIdAtEveryPixel) {
  // The grid's diagonals pass through most pixel centres, so those pixels are decided exactly,
  // though the grid is hidden behind a square drawn twice in one plane (split both ways): the
  // pixel's hit is no edge's, and the decision must still gather the square's other copy, a tie
  // at the hit's own depth, to give it the smaller id.
  const Camera camera = one_pixel_per_grid_cell();
  Scene scene = testing::triangle_grid(5, 32, 0.0);
  const std::vector<glm::dvec3> square{{-3, -3, 0.5}, {3, -3, 0.5}, {3, 3, 0.5}, {-3, 3, 0.5}};
  testing::append_mesh(scene, square, {{0, 1, 2}, {0, 2, 3}}, "square");
  testing::append_mesh(scene, square, {{0, 1, 3}, {1, 2, 3}}, "square again");
  ReferenceStats stats;
  expect_exact_everywhere(scene, camera, "coincident squares before a grid", &stats);
  EXPECT_GT(stats.near_edge, 32u * 32u / 2) << "most centres lie on a hidden diagonal";
}

TEST(CertifiedReference, DuplicatedTrianglesGoToTheSmallerIdAtEveryPixel) {
  for (unsigned seed = 1; seed <= 3; ++seed)
    expect_exact_everywhere(testing::with_duplicates(testing::random_soup(seed + 10, 60)), testing::random_camera(seed, 40, 30),
                            "duplicated soup " + std::to_string(seed));
}

// A focal length of 5e12 pixels (within the camera's limits) projects the triangle's far corners
// past any int: the edge sweep lost every column, decided nothing, and the float32 answer (every
// pixel covered) stood. Now the pixels near the corner in view are decided exactly.
TEST(CertifiedReference, AHugeFocalLengthIsStillDecidedExactly) {
  const Scene scene = testing::scene_from_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
  Camera camera;
  camera.eye = {0, 0, 3};
  camera.target = {0, 0, 0};
  camera.width = 8;
  camera.height = 6;
  camera.near = 0.1;
  camera.far = 10;
  camera.pinhole = Pinhole{5e12, 5e12, 4, 3};
  ReferenceStats stats;
  expect_exact_everywhere(scene, camera, "focal 5e12", &stats);
  EXPECT_GT(stats.decided, 0u);
}

// A square drawn three times in one plane (split along either diagonal, and as a fan about its
// centre), a tilted square cutting through it (the windows along the cut mix planes) and a small
// square just in front: with the scene's plane groups each tie among the copies is the id rule at
// once, without them it is tested; both give the brute-force answer, bit for bit the same frame.
TEST(CertifiedReference, PlaneGroupsGiveTheSameFrameAsTestingEveryTie) {
  Scene scene;
  scene.source = "coplanar copies";
  const std::vector<glm::dvec3> square{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 0}};
  testing::append_mesh(scene, square, {{0, 1, 2}, {0, 2, 3}}, "first");
  testing::append_mesh(scene, square, {{0, 1, 3}, {1, 2, 3}}, "second");
  testing::append_mesh(scene, square, {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}, "fan");
  testing::append_mesh(scene, {{-0.6, -0.2, -0.3}, {0.6, -0.2, 0.3}, {0.6, 0.4, 0.3}, {-0.6, 0.4, -0.3}}, {{0, 1, 2}, {0, 2, 3}}, "tilted");
  testing::append_mesh(scene, {{0.3, -0.8, 1e-9}, {0.7, -0.8, 1e-9}, {0.7, -0.4, 1e-9}, {0.3, -0.4, 1e-9}}, {{0, 1, 2}, {0, 2, 3}},
                       "just in front");
  Camera camera;
  camera.eye = {0.13, 0.07, 3.1};
  camera.target = {0, 0, 0};
  camera.width = 96;
  camera.height = 80;
  camera.near = 0.5;
  camera.far = 10;

  const raster::PlaneGroups planes = raster::build_plane_groups(scene);
  ASSERT_EQ(planes.group[0], planes.group[7]) << "the copies form one group";
  const raycast::RayCaster caster(scene);
  const raycast::AllHitsCaster all_hits(scene);
  Frame tested = caster.render(camera, nullptr, nullptr, false), grouped = tested;
  const ReferenceStats without = certify_reference(scene, camera, all_hits, caster.local_origin(), tested);
  const ReferenceStats with = certify_reference(scene, camera, all_hits, caster.local_origin(), grouped, nullptr, nullptr, &planes);
  EXPECT_GT(with.near_tie, std::uint64_t(camera.width * camera.height / 4));
  EXPECT_EQ(with.decided, without.decided);
  EXPECT_EQ(with.corrected, without.corrected);
  EXPECT_EQ(grouped.id, tested.id);
  EXPECT_EQ(grouped.depth, tested.depth);
  const std::vector<std::uint32_t> exact = brute_force_ids(scene, camera);
  EXPECT_EQ(grouped.id, exact);
  std::set<std::uint32_t> shown(exact.begin(), exact.end());
  for (const std::uint32_t id : {0u, 8u, 10u}) EXPECT_TRUE(shown.count(id)) << "triangle " << id << " is seen somewhere";
}

// Four layers `gap` apart (relative to their depth), tilted, the front one drawn last so that ids
// alone never pick it; seen straight through from the origin.
Scene layer_stack(double gap) {
  Scene scene;
  scene.source = "stack";
  const double depth = 5.0;
  for (int k = 3; k >= 0; --k) {
    const double z = -depth * (1.0 + k * gap);
    const double tilt = 0.4;  // depth changes across the layer: z + tilt * x
    testing::append_mesh(scene, {{-9, -9, z - 9 * tilt}, {9, -9, z + 9 * tilt}, {9, 9, z + 9 * tilt}, {-9, 9, z - 9 * tilt}},
                         {{0, 1, 2}, {0, 2, 3}}, "layer" + std::to_string(k));
  }
  return scene;
}

TEST(CertifiedReference, LayerStacksShowTheFrontLayerInEveryPixelDownToGapsOf1e12) {
  Camera camera;
  camera.eye = {0, 0, 0};
  camera.target = {0.05, 0.02, -1};
  camera.fov_y_deg = 50;
  camera.width = 64;
  camera.height = 48;
  camera.near = 0.5;
  camera.far = 50;
  for (const double gap : {1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12}) {
    const Scene scene = layer_stack(gap);
    const Renderer renderer(scene);
    ReferenceStats stats;
    const Frame reference = Checker(renderer).reference(camera, 0, &stats);
    std::size_t front = 0;
    for (std::uint32_t id : reference.id) front += id == 6 || id == 7;  // the last mesh's two triangles
    EXPECT_EQ(front, reference.pixel_count()) << "gap " << gap;
    EXPECT_EQ(stats.decided, reference.pixel_count()) << "gap " << gap;  // every pixel is within float32 reach of a tie
    RecordProperty("corrected_at_gap_" + std::to_string(static_cast<int>(-std::log10(gap))), static_cast<int>(stats.corrected));
  }
  // Far apart, nothing is uncertain but the edge between the two triangles of each layer.
  const Scene apart = layer_stack(1e-2);
  ReferenceStats stats;
  const Renderer apart_renderer(apart);
  const Frame reference = Checker(apart_renderer).reference(camera, 0, &stats);
  EXPECT_EQ(stats.near_tie, 0u);
  EXPECT_LT(stats.decided, reference.pixel_count() / 10);
}

}  // namespace
}  // namespace sightline::check
