// The fast z-buffer equals the scalar reference bit for bit (id and depth buffers, and the
// primitive and pixel-write counters), with every instruction set this CPU has, at one and two
// threads, with and without the scene's clusters (raster/clusters.hpp): on every scene and camera in data/, on random scenes with fixed seeds (triangles
// crossing the near plane, huge, slivers, sub-pixel, exact depth ties) and on the real meshes.
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "mesh/camera_fit.hpp"
#include <sightline/error.hpp>
#include <sightline/scene.hpp>
#include "raster/clusters.hpp"
#include "raster/render_zbuffer.hpp"
#include "raster/zbuffer_renderer.hpp"
#include "tests/support/random_scenes.hpp"
#include "tests/support/scene_builder.hpp"
#include "tests/support/calibrated_camera.hpp"
#include "tests/support/shared_meshes.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::raster {
namespace {

namespace fs = std::filesystem;
using sightline::testing::append_mesh;

std::vector<RasterIsa> available_isas() {
  std::vector<RasterIsa> isas;
  for (RasterIsa isa : {RasterIsa::Scalar, RasterIsa::Avx2, RasterIsa::Avx512})
    if (isa_supported(isa)) isas.push_back(isa);
  return isas;
}

// "" when the id and depth buffers are bit-identical, else where and how they first differ.
std::string first_difference(const Frame& fast, const Frame& reference) {
  if (fast.width != reference.width || fast.height != reference.height) return "frame sizes differ";
  std::size_t count = 0, first = 0;
  for (std::size_t i = 0; i < reference.pixel_count(); ++i)
    if (fast.id[i] != reference.id[i] || std::memcmp(&fast.depth[i], &reference.depth[i], sizeof(float)) != 0)
      if (count++ == 0) first = i;
  if (count == 0) return "";
  return fmt::format("{} pixels differ; first ({}, {}): id {} vs {}, depth {:a} vs {:a}", count,
                     first % reference.width, first / reference.width, fast.id[first], reference.id[first],
                     fast.depth[first], reference.depth[first]);
}

void expect_same_primitive_stats(const PrimitiveStats& f, const PrimitiveStats& r, const std::string& what) {
  EXPECT_EQ(f.triangles_in, r.triangles_in) << what;
  EXPECT_EQ(f.culled_backface, r.culled_backface) << what;
  EXPECT_EQ(f.rejected_outcode, r.rejected_outcode) << what;
  EXPECT_EQ(f.clipped, r.clipped) << what;
  EXPECT_EQ(f.clipped_away, r.clipped_away) << what;
  EXPECT_EQ(f.degenerate, r.degenerate) << what;
  EXPECT_EQ(f.rasterized, r.rasterized) << what;
}

// A pinhole camera at `eye` looking at the origin, far plane at 10.
Camera looking_at_origin(const glm::dvec3& eye, int width, int height, double near) {
  Camera camera;
  camera.eye = eye;
  camera.target = {0, 0, 0};
  camera.width = width;
  camera.height = height;
  camera.near = near;
  camera.far = 10;
  return camera;
}

// Renders with the reference, then with the fast path on every instruction set at 1 and 2
// threads, and expects identical ids, depth bits, colours and counters. Returns the number of
// covered pixels (so callers can check the view shows something).
std::size_t expect_fast_equals_reference(const Scene& scene, const Camera& camera, int subpixel_bits, CullMode cull,
                                         const std::string& what) {
  ZBufferOptions options;
  options.subpixel_bits = subpixel_bits;
  options.cull = cull;
  options.path = RasterPath::Reference;
  ZBufferStats reference_stats;
  const Frame reference = render_zbuffer(scene, camera, options, &reference_stats);
  options.path = RasterPath::Fast;
  const ClusterSet clusters = build_clusters(scene);
  for (RasterIsa isa : available_isas())
    for (int threads : {1, 2}) {
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
      options.isa = isa;
      ZBufferStats stats;
      const Frame fast = render_zbuffer(scene, camera, options, &stats);
      const std::string where = fmt::format("{} (S={}, {}, {} thread(s))", what, subpixel_bits, isa_name(isa), threads);
      EXPECT_EQ(first_difference(fast, reference), "") << where;
      EXPECT_TRUE(fast.color == reference.color) << where;
      EXPECT_EQ(stats.pixels_written, reference_stats.pixels_written) << where;
      EXPECT_LE(stats.pixels_tested, reference_stats.pixels_tested) << where;
      expect_same_primitive_stats(stats.primitives, reference_stats.primitives, where);
      // The same frame when whole clusters are skipped: they hold no triangle that reaches the
      // rasterizer, and every triangle is still counted once.
      // Fresh renderers: render_zbuffer's per-thread one still holds this camera's vertices, which
      // would hide a vertex the clustered frame forgot to transform.
      options.clusters = &clusters;
      options.occlusion = OcclusionMode::Off;
      ZBufferStats clustered_stats;
      Frame clustered;
      ZBufferRenderer().render(scene, camera, options, clustered, &clustered_stats);
      EXPECT_EQ(first_difference(clustered, reference), "") << where << " with clusters";
      EXPECT_TRUE(clustered.color == reference.color) << where << " with clusters";
      EXPECT_EQ(clustered_stats.pixels_written, reference_stats.pixels_written) << where << " with clusters";
      EXPECT_EQ(clustered_stats.primitives.triangles_in, reference_stats.primitives.triangles_in) << where;
      EXPECT_EQ(clustered_stats.primitives.rasterized, reference_stats.primitives.rasterized) << where;
      EXPECT_LE(clustered_stats.primitives.culled_backface, reference_stats.primitives.culled_backface) << where;
      // (An orthographic view does not test clusters: it sets up every triangle.)
      EXPECT_EQ(clustered_stats.clusters.clusters, camera.orthographic ? 0 : clusters.clusters.size()) << where;
      // And when the clusters hidden behind the nearest ones are skipped as well (the test forced
      // to run): the same frame; fewer pixel writes and triangles rasterized, each still counted.
      options.occlusion = OcclusionMode::Always;
      ZBufferStats occluded_stats;
      Frame occluded;
      ZBufferRenderer().render(scene, camera, options, occluded, &occluded_stats);
      options.clusters = nullptr;
      EXPECT_EQ(first_difference(occluded, reference), "") << where << " with occlusion culling";
      EXPECT_TRUE(occluded.color == reference.color) << where << " with occlusion culling";
      EXPECT_EQ(occluded_stats.primitives.triangles_in, reference_stats.primitives.triangles_in) << where;
      EXPECT_LE(occluded_stats.primitives.rasterized, reference_stats.primitives.rasterized) << where;
      EXPECT_LE(occluded_stats.clusters.occlusion_culled + occluded_stats.clusters.occluders, clusters.clusters.size()) << where;
    }
  return covered_pixels(reference);
}

TEST(ZBufferFast, EqualsTheReferenceOnEveryDataSceneAndCamera) {
  int views = 0;
  for (const auto& entry : fs::recursive_directory_iterator(sightline::testing::data_dir())) {
    if (entry.path().filename() != "scene.json") continue;
    const Scene scene = load_scene(entry.path());
    for (const NamedCamera& named : scene.cameras) {
      const Camera camera = resolve_camera(named.spec, scene.bounds, named.name);
      for (int s : {4, 8, 16})
        EXPECT_GT(expect_fast_equals_reference(scene, camera, s, CullMode::Auto, entry.path().string() + " " + named.name), 0u);
      ++views;
    }
  }
  EXPECT_GE(views, 5);
}

TEST(ZBufferFast, EqualsTheReferenceOnRandomSoupsIncludingNearPlaneCuts) {
  const int cases = 6 * sightline::testing::test_scale();
  for (int seed = 1; seed <= cases; ++seed) {
    const Scene scene = sightline::testing::random_soup(static_cast<unsigned>(seed), 400);
    // Odd sizes leave partial tiles and blocks at the right and bottom edges.
    const Camera camera = sightline::testing::random_camera(static_cast<unsigned>(seed), 203 + 16 * seed, 117 + 9 * seed);
    for (int s : {4, 8, 16})
      expect_fast_equals_reference(scene, camera, s, CullMode::Off, fmt::format("soup seed {}", seed));
  }
}

TEST(ZBufferFast, EqualsTheReferenceOnTinyAndOddImages) {
  const Scene scene = sightline::testing::random_soup(21, 300);
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {7, 3}, {3, 65}, {64, 64}, {65, 129}, {130, 1}}) {
    const Camera camera = sightline::testing::random_camera(21, w, h);
    for (int s : {1, 8, 16}) expect_fast_equals_reference(scene, camera, s, CullMode::Off, fmt::format("{}x{}", w, h));
  }
}

TEST(ZBufferFast, EqualsTheReferenceOnHugeTrianglesThatCrossTheNearPlaneAndTheGuardBand) {
  const int cases = 4 * sightline::testing::test_scale();
  std::uint64_t tiers[3] = {0, 0, 0}, clipped = 0;
  for (int seed = 1; seed <= cases; ++seed) {
    const Scene scene = sightline::testing::huge_triangle_soup(static_cast<unsigned>(seed), 60, seed % 2 ? 1e3 : 1e7);
    const Camera camera = sightline::testing::random_camera(static_cast<unsigned>(seed) + 100, 256, 192);
    for (int s : {4, 8, 16}) {
      expect_fast_equals_reference(scene, camera, s, CullMode::Off, fmt::format("huge seed {}", seed));
      ZBufferOptions options;
      options.subpixel_bits = s;
      options.cull = CullMode::Off;
      ZBufferStats stats;
      render_zbuffer(scene, camera, options, &stats);
      for (int t = 0; t < 3; ++t) tiers[t] += stats.binning.kernel_tier[t];
      clipped += stats.primitives.clipped;
    }
  }
  // Every kernel tier (int32, double, int64 lanes) and the clipping path were exercised.
  EXPECT_GT(tiers[0], 0u);
  EXPECT_GT(tiers[1], 0u);
  EXPECT_GT(tiers[2], 0u);
  EXPECT_GT(clipped, 0u);
}

TEST(ZBufferFast, EqualsTheReferenceOnSubPixelGridsAndExactTies) {
  for (int n : {8, 60, 300}) {
    const Scene grid = sightline::testing::triangle_grid(static_cast<unsigned>(n), n, 0.02);
    const Camera camera = looking_at_origin({0.3, -0.4, 2.2}, 173, 131, 0.5);
    for (int s : {4, 8, 16}) {
      EXPECT_GT(expect_fast_equals_reference(grid, camera, s, CullMode::Off, fmt::format("grid {}", n)), 0u);
      expect_fast_equals_reference(sightline::testing::with_duplicates(grid), camera, s, CullMode::Off,
                                   fmt::format("grid {} twice", n));
    }
  }
}

TEST(ZBufferFast, EqualsTheReferenceOnNeedlesDrawnRowByRow) {
  // Needles and fans cross tiles at a pixel or less across: drawn row by row, not by blocks, and
  // still the reference's frame (fans from their axis and aslant, soups from random directions,
  // once more duplicated for exact ties; every edge tier through the sub-pixel precisions).
  const Camera axial = looking_at_origin({0.05, -0.02, 3}, 320, 200, 0.1);
  const Camera aslant = looking_at_origin({1.2, -2.1, 1.4}, 320, 200, 0.1);
  std::uint64_t thin_rows = 0;
  const auto check = [&](const Scene& scene, const Camera& camera, const std::string& what) {
    for (int s : {4, 8, 16}) {
      EXPECT_GT(expect_fast_equals_reference(scene, camera, s, CullMode::Off, what), 0u) << what;
      ZBufferOptions options;
      options.subpixel_bits = s;
      options.cull = CullMode::Off;
      ZBufferStats stats;
      render_zbuffer(scene, camera, options, &stats);
      thin_rows += stats.binning.thin_rows;
    }
  };
  for (const double wave : {0.0, 0.05}) {
    const Scene fan = sightline::testing::needle_fan(4000, wave);
    check(fan, axial, fmt::format("fan, wave {}, axial", wave));
    check(fan, aslant, fmt::format("fan, wave {}, aslant", wave));
  }
  {
    // Needles along the image's axes seen straight on: long edges exactly horizontal or vertical
    // after snapping (rows where such an edge holds or not, exactly), some through sample rows.
    const Camera straight = looking_at_origin({0, 0, 3}, 320, 200, 0.1);
    std::vector<glm::dvec3> v;
    std::vector<Triangle> t;
    for (int k = 0; k < 24; ++k) {
      const double at = -0.9 + 0.075 * k, width = std::pow(10.0, -1.0 - 0.2 * k), skew = 0.05 * (k % 5);
      const auto base = static_cast<std::uint32_t>(v.size());
      v.insert(v.end(), {{-1.2, at, 0}, {1.2, at, 0}, {skew, at + (k % 2 ? width : -width), 0}});    // horizontal
      v.insert(v.end(), {{at, -1.2, 0.01}, {at, 1.2, 0.01}, {at + (k % 2 ? width : -width), skew, 0.01}});  // vertical
      t.push_back({base, base + 1, base + 2});
      t.push_back({base + 3, base + 4, base + 5});
    }
    Scene axes;
    axes.source = "axis-aligned needles";
    append_mesh(axes, v, t, "needles");
    check(axes, straight, "axis-aligned needles");
  }
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Scene needles = sightline::testing::needle_soup(seed, 400);
    const Camera camera = sightline::testing::random_camera(seed + 40, 320, 200);
    check(needles, camera, fmt::format("needles {}", seed));
    check(sightline::testing::with_duplicates(needles), camera, fmt::format("needles {} twice", seed));
  }
  EXPECT_GT(thin_rows, 0u);
}

TEST(ZBufferFast, EqualsTheReferenceWithOrthographicCameras) {
  // Random soups seen along random directions (some eyes inside the soup: the near plane cuts),
  // huge triangles (clipping and the guard band), duplicated grids (exact ties along parallel
  // rays) and the data scenes' closed meshes (back faces culled towards -forward).
  std::size_t covered = 0;
  std::uint64_t clipped = 0;
  for (int seed = 1; seed <= 4 * sightline::testing::test_scale(); ++seed) {
    const Camera camera = sightline::testing::orthographic_variant(
        sightline::testing::random_camera(static_cast<unsigned>(seed), 203 + 16 * seed, 117 + 9 * seed));
    const Scene soup = sightline::testing::random_soup(static_cast<unsigned>(seed), 400);
    for (int s : {4, 8, 16}) covered += expect_fast_equals_reference(soup, camera, s, CullMode::Off, fmt::format("orthographic soup {}", seed));
    const Scene huge = sightline::testing::huge_triangle_soup(static_cast<unsigned>(seed), 60, seed % 2 ? 1e3 : 1e7);
    expect_fast_equals_reference(huge, camera, 8, CullMode::Off, fmt::format("orthographic huge {}", seed));
    ZBufferStats stats;
    ZBufferOptions options;
    options.cull = CullMode::Off;
    render_zbuffer(huge, camera, options, &stats);
    clipped += stats.primitives.clipped;
  }
  const Scene grid = sightline::testing::with_duplicates(sightline::testing::triangle_grid(60, 60, 0.02));
  Camera look;
  look.eye = {0.3, -0.4, 2.2};
  look.width = 173;
  look.height = 131;
  look.near = 0.5;
  look.far = 10;
  covered += expect_fast_equals_reference(grid, sightline::testing::orthographic_variant(look), 8, CullMode::Off, "orthographic grid twice");
  for (const auto& entry : fs::recursive_directory_iterator(sightline::testing::data_dir())) {
    if (entry.path().filename() != "scene.json") continue;
    const Scene scene = load_scene(entry.path());
    for (const NamedCamera& named : scene.cameras) {
      const Camera camera = sightline::testing::orthographic_variant(resolve_camera(named.spec, scene.bounds, named.name));
      for (const CullMode cull : {CullMode::Auto, CullMode::On})
        covered += expect_fast_equals_reference(scene, camera, 8, cull, entry.path().string() + " " + named.name + " orthographic");
    }
  }
  EXPECT_GT(covered, 10000u);
  EXPECT_GT(clipped, 0u);
}

TEST(ZBufferFast, TiesGoToTheTriangleDrawnFirstAcrossTileBoundaries) {
  // Two coplanar copies of a quad spanning many tiles: every covered pixel must keep mesh "first".
  Scene scene;
  scene.source = "test";
  const std::vector<glm::dvec3> quad{{-3, -2, -5}, {3, -2, -5}, {3, 2, -6}, {-3, 2, -6}};
  append_mesh(scene, quad, {{0, 1, 2}, {0, 2, 3}}, "first");
  append_mesh(scene, quad, {{0, 1, 2}, {0, 2, 3}}, "second");
  Camera camera;
  camera.eye = {0, 0, 0};
  camera.target = {0, 0, -1};
  camera.width = 300;
  camera.height = 200;
  camera.near = 0.5;
  camera.far = 50;
  const Frame f = render_zbuffer(scene, camera);
  std::size_t covered = 0;
  for (std::size_t i = 0; i < f.pixel_count(); ++i)
    if (f.id[i] != kNoHit) {
      ++covered;
      ASSERT_LT(f.id[i], 2u);
    }
  EXPECT_GT(covered, f.pixel_count() / 2);
  expect_fast_equals_reference(scene, camera, 8, CullMode::Off, "coplanar copies");
}

TEST(ZBufferFast, EqualsTheReferenceOnEveryRealMeshAndSuggestedCamera) {
  SL_REQUIRE_SHARED_MESHES();
  const fs::path dir = sightline::testing::shared_meshes_dir();
  int views = 0;
  for (const auto& view : sightline::testing::shared_mesh_views(dir)) {
    const Scene scene = load_scene(dir / view.file);
    const Camera camera = resolve_camera(view.spec, scene.bounds, view.file, 480, 360);
    const std::string what = view.file + " " + view.camera_name;
    EXPECT_GT(expect_fast_equals_reference(scene, camera, 8, CullMode::Auto, what), 0u) << what;
    // The same view through a calibrated K: fx != fy, the principal point off centre.
    const Camera calibrated = sightline::testing::calibrated_variant(camera, views);
    expect_fast_equals_reference(scene, calibrated, 8, CullMode::Auto, what + " calibrated");
    // And along the same line of sight with parallel rays.
    expect_fast_equals_reference(scene, sightline::testing::orthographic_variant(camera), 8, CullMode::Auto, what + " orthographic");
    ++views;
  }
  EXPECT_GE(views, 60);
}

TEST(ZBufferFast, EqualsTheReferenceOnLargeMeshesAtFullHdAndEverySubpixelPrecision) {
  SL_REQUIRE_SHARED_MESHES();
  const fs::path dir = sightline::testing::shared_meshes_dir();
  for (const auto& view : sightline::testing::shared_mesh_views(dir)) {
    const bool chosen = view.file == "objects/stanford_bunny.ply" ||
                        (view.file == "scenes/oa_sago2.ply" && view.camera_name == "inside_spawn") ||
                        (view.file == "scenes/q3_20kdm2.ply" && view.camera_name == "inside_spawn");
    if (!chosen) continue;
    const Scene scene = load_scene(dir / view.file);
    const Camera camera = resolve_camera(view.spec, scene.bounds, view.file, 1920, 1080);
    for (int s : {4, 16}) expect_fast_equals_reference(scene, camera, s, CullMode::Auto, view.file + " " + view.camera_name);
  }
}

TEST(ZBufferFast, ARendererReusedAcrossSizesAndScenesGivesFreshResults) {
  ZBufferRenderer renderer;
  Frame frame;
  for (int seed = 1; seed <= 3; ++seed) {
    const Scene scene = sightline::testing::random_soup(static_cast<unsigned>(seed), 300);
    const Camera camera = sightline::testing::random_camera(static_cast<unsigned>(seed), 100 + 60 * seed, 250 - 50 * seed);
    ZBufferOptions options;
    options.cull = CullMode::Off;
    renderer.render(scene, camera, options, frame);
    options.path = RasterPath::Reference;
    EXPECT_EQ(first_difference(frame, render_zbuffer(scene, camera, options)), "") << "seed " << seed;
  }
}

TEST(ZBufferFast, RejectsBadOptionsLikeTheReference) {
  const Scene scene = sightline::testing::random_soup(1, 10);
  const Camera camera = sightline::testing::random_camera(1, 32, 32);
  ZBufferOptions options;
  options.subpixel_bits = 0;
  EXPECT_THROW(render_zbuffer(scene, camera, options), Error);
  options.subpixel_bits = 17;
  EXPECT_THROW(render_zbuffer(scene, camera, options), Error);
}

TEST(ZBufferFast, CountsWhatItSkips) {
  // A closed box seen from outside behind a wall: back faces culled, the box hidden behind
  // the wall rejected by the coarse depth test, most tiles of a wide image untouched.
  Scene scene;
  scene.source = "test";
  append_mesh(scene, {{-0.6, -0.6, -3}, {0.6, -0.6, -3}, {0.6, 0.6, -3}, {-0.6, 0.6, -3}}, {{0, 1, 2}, {0, 2, 3}}, "wall");
  sightline::testing::append_box(scene, {-0.5, -0.5, -8}, {0.5, 0.5, -7});
  append_mesh(scene, {{-1, -1, 5}, {1, -1, 5}, {0, 1, 5}}, {{0, 1, 2}}, "behind the eye");
  Camera camera;
  camera.eye = {0, 0, 0};
  camera.target = {0, 0, -1};
  camera.fov_y_deg = 20;
  camera.width = 1024;
  camera.height = 256;
  camera.near = 0.5;
  camera.far = 50;
  ZBufferStats stats;
  render_zbuffer(scene, camera, {}, &stats);
  EXPECT_EQ(stats.primitives.culled_backface, 10u);  // all but the box's face towards the eye
  EXPECT_EQ(stats.primitives.rejected_outcode, 1u);
  EXPECT_GT(stats.binning.triangles_depth_rejected, 0u);
  EXPECT_GT(stats.binning.tiles_untouched, 0u);
  EXPECT_EQ(stats.binning.tiles, 16u * 4u);
  expect_fast_equals_reference(scene, camera, 8, CullMode::Auto, "wall and box");
}

}  // namespace
}  // namespace sightline::raster
