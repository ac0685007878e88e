#include "raster/depth_sort.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <numbers>
#include <set>
#include <string>

#include <sightline/error.hpp>

#include "mesh/generated_scenes.hpp"
#include "check/frame_comparison.hpp"
#include "raster/render_zbuffer.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/scene_builder.hpp"
#include "tests/support/test_paths.hpp"
#include "visible_surface_oracle.hpp"

namespace sightline::raster {
namespace {

using sightline::testing::append_mesh;

Camera top_down_camera(int size = 160) {
  Camera c;
  c.eye = {0.05, 0.03, 10};
  c.target = {0, 0, 0};
  c.up = {0, 1, 0};
  c.fov_y_deg = 35;
  c.width = c.height = size;
  c.near = 1;
  c.far = 30;
  return c;
}

// Three bars along the sides of a triangle, each high where it starts and low where it ends, so
// at every corner the starting bar lies over the ending one: A over B over C over A.
Scene cyclic_bars() {
  Scene scene;
  scene.source = "cyclic-bars";
  const double r = 2.0, margin = 0.9, half_width = 0.25;
  for (int i = 0; i < 3; ++i) {
    const double a0 = 2 * std::numbers::pi * i / 3 + 0.3, a1 = 2 * std::numbers::pi * (i + 1) / 3 + 0.3;
    const glm::dvec2 c0{r * std::cos(a0), r * std::sin(a0)}, c1{r * std::cos(a1), r * std::sin(a1)};
    const glm::dvec2 along = glm::normalize(c1 - c0), across{-along.y, along.x};
    const glm::dvec2 s = c0 - margin * along, e = c1 + margin * along;
    const auto p = [&](glm::dvec2 q, double z) { return glm::dvec3(q.x, q.y, z); };
    append_mesh(scene, {p(s - half_width * across, 1.0), p(e - half_width * across, 0.0), p(e + half_width * across, 0.0),
                        p(s + half_width * across, 1.0)},
                {{0, 1, 2}, {0, 2, 3}}, "bar" + std::to_string(i));
  }
  return scene;
}

TEST(DepthSort, ThreeCyclicallyOverlappingBarsAreSplitAndRenderCorrectly) {
  const Scene scene = cyclic_bars();
  const Camera camera = top_down_camera();
  DepthSortStats stats;
  const Frame f = render_depth_sort(scene, camera, {}, &stats);
  EXPECT_GT(stats.splits, 0u);  // a cycle cannot be painted without cutting
  testing::expect_no_error_pixels(scene, camera, f, "cyclic bars");
  // Each bar is visible (none painted over entirely).
  std::set<std::uint32_t> seen_meshes;
  for (std::uint32_t id : f.id)
    if (id != kNoHit) seen_meshes.insert(scene.triangle_mesh[id]);
  EXPECT_EQ(seen_meshes.size(), 3u);
}

TEST(DepthSort, InterpenetratingTrianglesAreSplitAtTheirIntersection) {
  Scene scene;
  scene.source = "x";
  // Two triangles tilted in opposite directions cross along x = 0.
  append_mesh(scene, {{-2, -2, -0.6}, {2, -2, 0.6}, {0, 2.5, 0}}, {{0, 1, 2}}, "rising");
  append_mesh(scene, {{-2, -1.5, 0.6}, {2, -1.5, -0.6}, {0.2, 2, 0}}, {{0, 1, 2}}, "falling");
  const Camera camera = top_down_camera();
  DepthSortStats stats;
  const Frame f = render_depth_sort(scene, camera, {}, &stats);
  EXPECT_GT(stats.splits, 0u);
  testing::expect_no_error_pixels(scene, camera, f, "interpenetrating");
  // Both halves are seen: the rising triangle on the right (x = +0.8), the falling one on the left.
  EXPECT_EQ(f.id[f.index(100, 80)], 0u);
  EXPECT_EQ(f.id[f.index(60, 80)], 1u);
}

TEST(DepthSort, AgreesWithTheRayCasterAndTheZBufferOnRandomScenes) {
  const int cases = 6 * sightline::testing::test_scale();
  for (int seed = 1; seed <= cases; ++seed) {
    const Scene scene = sightline::testing::random_soup(static_cast<unsigned>(100 + seed), 150);
    const Camera camera = sightline::testing::random_camera(static_cast<unsigned>(seed), 120, 90);
    const Frame f = render_depth_sort(scene, camera, {});
    testing::expect_no_error_pixels(scene, camera, f, "seed " + std::to_string(seed));
    // Away from edge and tie pixels the id buffer is the z-buffer's.
    const Frame z = render_zbuffer_reference(scene, camera, {});
    const FrameComparison c = check::compare_frames(scene, camera, f, z, kDefaultSubpixelBits, scene.bounds.center());
    EXPECT_EQ(c.stats.all().error, 0u) << "seed " << seed;
  }
}

TEST(DepthSort, OrderNeverPaintsAPolygonBeforeOneItHides) {
  // Exact pairwise check of the order on small scenes: for every pair painted P before Q, P must
  // not be in front of Q anywhere both are seen (checked at the pixel centres both cover).
  for (int seed = 1; seed <= 4; ++seed) {
    const Scene scene = sightline::testing::random_soup(static_cast<unsigned>(200 + seed), 40);
    const Camera camera = sightline::testing::random_camera(static_cast<unsigned>(seed + 50), 64, 64);
    const PreparedView prepared = prepare_view(scene, camera, kDefaultSubpixelBits, CullMode::Off);
    ViewPolygonStats vs;
    std::vector<ViewPolygon> polygons = make_view_polygons(scene, prepared, vs);
    DepthSortStats stats;
    const std::vector<std::size_t> order = depth_sort_order(polygons, prepared.view, stats);
    // Paint each polygon alone into its own buffer, then compare every later pair per pixel.
    std::vector<std::vector<float>> alone(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      std::vector<std::uint32_t> ids(64 * 64, kNoHit);
      alone[k].assign(64 * 64, 0.0f);
      PrimitiveStats ps;
      paint_view_polygon(scene, polygons[order[k]], prepared, alone[k], ids, ps);
    }
    for (std::size_t i = 0; i < order.size(); ++i)
      for (std::size_t j = i + 1; j < order.size(); ++j)
        for (std::size_t px = 0; px < 64 * 64; ++px) {
          if (alone[i][px] == 0.0f || alone[j][px] == 0.0f) continue;
          // Earlier-painted must not be nearer (larger 1/w) than later-painted beyond rounding.
          ASSERT_LE(alone[i][px], alone[j][px] * (1.0f + 1e-5f))
              << "seed " << seed << ": polygon " << polygons[order[i]].id << " painted before " << polygons[order[j]].id;
        }
  }
}

// Dense soups of large triangles (the bench's generated scene): thousands of splits, and pending
// cycles holding several pieces of one triangle. A piece's rounded vertices lie a hair off its own
// plane; they used to "straddle" it, and the split by its own plane gave one piece every pixel of
// its parent (the paint's cut test is identically zero there) while the sort reasoned on its part
// of the geometry only: 7 error pixels on the first scene, 4 on the second.
TEST(DepthSort, DenseSoupsAgreeWithTheRayCaster) {
  for (const auto& [triangles, seed] : {std::pair{1500u, 3u}, std::pair{2000u, 5u}}) {
    const Scene scene = make_soup_scene(triangles, seed);
    const Camera camera = generated_scene_camera(320, 240);
    DepthSortStats stats;
    const Frame f = render_depth_sort(scene, camera, {}, &stats);
    EXPECT_GT(stats.splits, triangles);
    testing::expect_no_error_pixels(scene, camera, f, fmt::format("soup of {} (seed {})", triangles, seed));
  }
}

// The sort reasons on each piece's geometry (test 2 on its bounding box); the paint covers the
// pixels of the original triangle on the piece's side of every cut. So every pixel a piece
// paints must lie in its screen bounding box, up to the vertex snapping (a pixel of margin).
TEST(DepthSort, EveryPiecePaintsOnlyWithinItsOwnBoundingBox) {
  const Scene scene = make_soup_scene(1500, 3);
  const Camera camera = generated_scene_camera(320, 240);
  const PreparedView prepared = prepare_view(scene, camera, kDefaultSubpixelBits, CullMode::Off);
  ViewPolygonStats vs;
  std::vector<ViewPolygon> polygons = make_view_polygons(scene, prepared, vs);
  DepthSortStats stats;
  const std::vector<std::size_t> order = depth_sort_order(polygons, prepared.view, stats);
  ASSERT_GT(stats.splits, 1000u);
  const ViewTransform& view = prepared.view;
  // Pixel-centre coordinates of a world point (the inverse of ViewTransform::pixel_ray_direction).
  const auto box_of = [&](const auto& points) {
    std::array<double, 4> box{1e300, -1e300, 1e300, -1e300};
    for (const glm::dvec3& v : points) {
      const ClipPoint c = view.to_clip(v);
      const double x = (c.x / c.w + 1.0) * 0.5 * view.width - 0.5, y = (1.0 - c.y / c.w) * 0.5 * view.height - 0.5;
      box = {std::min(box[0], x), std::max(box[1], x), std::min(box[2], y), std::max(box[3], y)};
    }
    return box;
  };
  std::vector<float> inv_w(static_cast<std::size_t>(view.width * view.height), 0.0f);
  std::vector<std::uint32_t> ids(inv_w.size(), kNoHit);
  std::size_t outside = 0;
  for (const std::size_t index : order) {
    const ViewPolygon& piece = polygons[index];
    PrimitiveStats ps;
    paint_view_polygon(scene, piece, prepared, inv_w, ids, ps);
    const std::array<double, 4> own = box_of(piece.vertices), triangle = box_of(piece.plane);
    // The triangle's box (with the snapping margin) bounds what the paint can touch: scan and clear it.
    const auto pixel = [](double v) { return static_cast<int>(std::floor(v)); };
    for (int y = std::max(0, pixel(triangle[2]) - 1); y <= std::min(view.height - 1, pixel(triangle[3]) + 2); ++y)
      for (int x = std::max(0, pixel(triangle[0]) - 1); x <= std::min(view.width - 1, pixel(triangle[1]) + 2); ++x) {
        std::uint32_t& id = ids[static_cast<std::size_t>(y * view.width + x)];
        if (id == kNoHit) continue;
        id = kNoHit;
        if (x < own[0] - 1.0 || x > own[1] + 1.0 || y < own[2] - 1.0 || y > own[3] + 1.0) ++outside;
      }
  }
  EXPECT_EQ(outside, 0u);
  EXPECT_EQ(std::count(ids.begin(), ids.end(), kNoHit), static_cast<std::ptrdiff_t>(ids.size()));  // the scan saw every pixel
}


// A fan of needles around one vertex, seen face on: every pair overlaps in depth, so the overlap
// tests grow with the square of the needles. Past its bound the sort stops naming it (the 200,000
// needle fan ran for minutes before the bound).
TEST(DepthSort, AFanOfNeedlesStopsAtTheOverlapTestBoundNamingIt) {
  std::vector<glm::dvec3> v{{0, 0, 0}};
  std::vector<Triangle> t;
  constexpr int kNeedles = 2000;
  for (int k = 0; k <= kNeedles; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kNeedles;
    v.push_back({std::cos(a), std::sin(a), 0.01 * std::sin(7.0 * a)});
  }
  for (int k = 0; k < kNeedles; ++k) t.push_back({0, static_cast<std::uint32_t>(k + 1), static_cast<std::uint32_t>(k + 2)});
  Scene scene;
  append_mesh(scene, v, t, "fan");
  Camera camera;
  camera.eye = {0.1, 0.2, 3};
  camera.target = {0, 0, 0};
  camera.width = camera.height = 64;
  camera.near = 0.1;
  camera.far = 10;
  const PreparedView prepared = prepare_view(scene, camera, kDefaultSubpixelBits, CullMode::Off);
  ViewPolygonStats vs;
  std::vector<ViewPolygon> polygons = make_view_polygons(scene, prepared, vs);
  std::vector<ViewPolygon> copy = polygons;
  DepthSortStats unbounded;
  (void)depth_sort_order(copy, prepared.view, unbounded);
  ASSERT_GT(unbounded.pairs_examined, 100'000u);
  DepthSortStats bounded;
  try {
    (void)depth_sort_order(polygons, prepared.view, bounded, 100'000);
    FAIL() << "the sort went past its bound of overlap tests";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BudgetExceeded);
    EXPECT_NE(std::string(e.what()).find("more than 100000 overlap tests for 2000 polygons"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sightline::raster
