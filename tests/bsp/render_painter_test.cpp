// The painter against the ray caster, per pixel: zero error pixels on every data/ scene, on random
// interpenetrating soups, far from the origin and on the shared real meshes; the z-buffer's depth
// bit for bit where both chose the same triangle; frustum culling changes nothing; translucent
// meshes blend like the all-hits reference.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include "check/check_views.hpp"
#include "check/color_comparison.hpp"
#include "check/frame_comparison.hpp"
#include "bsp/build_tree.hpp"
#include "bsp/render_painter.hpp"
#include "mesh/camera_fit.hpp"
#include <sightline/scene.hpp>
#include "raster/render_zbuffer.hpp"
#include "raycast/all_hits.hpp"
#include "raycast/ray_caster.hpp"
#include "tests/support/calibrated_camera.hpp"
#include "tests/bsp/stress_scenes.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::bsp {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> data_scenes() {
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::recursive_directory_iterator(sightline::testing::data_dir()))
    if (entry.path().filename() == "scene.json") scenes.push_back(entry.path());
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

// Depth agrees to 1e-6 of itself; an orthographic view stores depth affinely in float32, to
// 2^-23 of the clip range (docs/cameras.md), so there to a few of those steps at the near plane.
void expect_no_errors(const Scene& scene, const Tree& tree, const raycast::RayCaster& caster, const Camera& camera,
                      const std::string& what) {
  const double depth_bound = camera.orthographic ? std::max(1e-6, 0x1p-21 * (camera.far - camera.near) / camera.near) : 1e-6;
  const Frame reference = caster.render(camera);
  const Frame method = render_painter(scene, tree, camera, {});
  const FrameComparison c =
      check::compare_frames(scene, camera, method, reference, kDefaultSubpixelBits, caster.local_origin());
  EXPECT_EQ(c.stats.all().error, 0u) << what << (c.errors.empty() ? "" : ": " + c.errors[0].reason);
  EXPECT_LT(c.stats.depth_rel_max, depth_bound) << what;
  EXPECT_GT(c.stats.covered_reference, 0u) << what;
}

TEST(RenderPainter, NoErrorPixelsOnEveryDataSceneAndCamera) {
  const auto scenes = data_scenes();
  ASSERT_FALSE(scenes.empty());
  for (const fs::path& path : scenes) {
    const Scene scene = load_scene(path);
    const Tree tree = build_tree(scene, {});
    const raycast::RayCaster caster(scene);
    for (const NamedCamera& named : scene.cameras)
      expect_no_errors(scene, tree, caster, resolve_camera(named.spec, scene.bounds, named.name),
                       path.string() + " camera " + named.name);
    int k = 0;
    for (const Camera& camera : check::sphere_views(scene.bounds, 8, 320, 240))
      expect_no_errors(scene, tree, caster, camera, path.string() + " sphere view " + std::to_string(k++));
  }
}

TEST(RenderPainter, NoErrorPixelsOnRandomSoupsAndTheStressSet) {
  std::vector<Scene> scenes = testing::stress_scenes();
  for (const unsigned seed : {1u, 2u, 3u}) scenes.push_back(testing::random_soup(seed, 150));
  for (const Scene& scene : scenes) {
    const Tree tree = build_tree(scene, {});
    const raycast::RayCaster caster(scene);
    for (unsigned k = 0; k < 3; ++k) {
      Camera camera = testing::random_camera(k + 1, 200, 150);
      // Aim at the scene wherever it is (the stress set includes copies 1e6 from the origin).
      const glm::dvec3 shift = scene.bounds.center();
      camera.eye = shift + camera.eye * std::max(1.0, scene.bounds.diagonal() / 3.0);
      camera.target = shift + camera.target;
      fit_clip_planes(camera, scene.bounds);
      expect_no_errors(scene, tree, caster, camera, scene.source.string() + " camera " + std::to_string(k));
    }
  }
}

// Convex sets are placed as a chain of hull faces (tree_builder_p.hpp): seen from outside and,
// for the room and the dented sphere, from inside.
TEST(RenderPainter, NoErrorPixelsOnConvexAndNearlyConvexSets) {
  for (const Scene& scene : testing::convex_scenes()) {
    const Tree tree = build_tree(scene, {});
    const raycast::RayCaster caster(scene);
    int k = 0;
    for (const Camera& camera : check::sphere_views(scene.bounds, 4, 200, 150))
      expect_no_errors(scene, tree, caster, camera, scene.source.string() + " view " + std::to_string(k++));
    Camera inside = check::sphere_views(scene.bounds, 1, 200, 150)[0];
    inside.eye = scene.bounds.center() + glm::dvec3(0.1, 0.2, 0.15) * scene.bounds.diagonal() / 4.0;
    inside.target = scene.bounds.center() + glm::dvec3(1.0, -0.2, 0.3);
    fit_clip_planes(inside, scene.bounds);
    const std::string name = scene.source.string();
    if (name.find("inside-out") != std::string::npos || name.find("dented") != std::string::npos)
      expect_no_errors(scene, tree, caster, inside, name + " from inside");
  }
}

TEST(RenderPainter, DepthEqualsTheZBufferBitForBitWhereBothDrawTheSameTriangle) {
  const Scene scene = load_scene(testing::data_dir() / "default" / "scene.json");
  const Tree tree = build_tree(scene, {});
  for (const NamedCamera& named : scene.cameras) {
    const Camera camera = resolve_camera(named.spec, scene.bounds, named.name);
    const Frame painter = render_painter(scene, tree, camera, {});
    const Frame zbuffer = raster::render_zbuffer_reference(scene, camera, {});
    std::size_t same = 0;
    for (std::size_t i = 0; i < painter.pixel_count(); ++i) {
      if (painter.id[i] != zbuffer.id[i] || painter.id[i] == kNoHit) continue;
      ++same;
      EXPECT_EQ(painter.depth[i], zbuffer.depth[i]) << named.name << " pixel " << i;
      if (scene.mesh_of(painter.id[i]).opacity == 1.0f) {
        EXPECT_EQ(painter.color[i], zbuffer.color[i]);
      }
    }
    EXPECT_GT(same, painter.pixel_count() / 10) << named.name;
  }
}

TEST(RenderPainter, FrustumCullingSkipsSubtreesAndChangesNoPixel) {
  const Scene scene = load_scene(testing::data_dir() / "default" / "scene.json");
  const Tree tree = build_tree(scene, {});
  std::uint64_t culled = 0;
  for (const NamedCamera& named : scene.cameras) {
    const Camera camera = resolve_camera(named.spec, scene.bounds, named.name);
    PainterOptions all;
    all.frustum_culling = false;
    PainterStats with, without;
    const Frame a = render_painter(scene, tree, camera, {}, &with);
    const Frame b = render_painter(scene, tree, camera, all, &without);
    EXPECT_EQ(a.id, b.id) << named.name;
    EXPECT_EQ(a.depth, b.depth) << named.name;
    EXPECT_EQ(a.color, b.color) << named.name;
    EXPECT_EQ(without.traversal.subtrees_culled, 0u);
    EXPECT_LE(with.traversal.fragments_visited, without.traversal.fragments_visited);
    culled += with.traversal.subtrees_culled;
  }
  EXPECT_GT(culled, 0u) << "the near_cut and top cameras see part of the scene only";
}

TEST(RenderPainter, SameFrameLayersAndCountsAtOneAndTwoThreads) {
  // The fragments are set up in parallel chunks and drawn in parallel bands of rows: every pixel
  // must still see its fragments in drawing order (the veil blends, so order shows in colour).
  const Scene scene = load_scene(testing::data_dir() / "default" / "scene.json");
  const Tree tree = build_tree(scene, {});
  for (const NamedCamera& named : scene.cameras) {
    const Camera camera = resolve_camera(named.spec, scene.bounds, named.name);
    Frame frames[2];
    PixelLayers layers[2];
    PainterStats stats[2];
    for (int threads : {1, 2}) {
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
      frames[threads - 1] = render_painter(scene, tree, camera, {}, &stats[threads - 1], &layers[threads - 1]);
    }
    EXPECT_EQ(frames[0].id, frames[1].id) << named.name;
    EXPECT_EQ(frames[0].depth, frames[1].depth) << named.name;
    EXPECT_EQ(frames[0].color, frames[1].color) << named.name;
    EXPECT_EQ(layers[0], layers[1]) << named.name;
    EXPECT_EQ(stats[0].pixels_written, stats[1].pixels_written) << named.name;
    EXPECT_EQ(stats[0].pixels_blended, stats[1].pixels_blended) << named.name;
    EXPECT_EQ(stats[0].primitives.rasterized, stats[1].primitives.rasterized) << named.name;
    EXPECT_GT(stats[0].pixels_written, 0u) << named.name;
  }
}

TEST(RenderPainter, AKeptFrameAndNoColourChangeNoIdOrDepth) {
  // A caller's frame is drawn into as it is (larger or smaller than the camera's image, colour or
  // none): the ids and depth must be those of a fresh frame, and no colour is made when none is
  // asked for.
  const Scene scene = load_scene(testing::data_dir() / "default" / "scene.json");
  const Tree tree = build_tree(scene, {});
  ASSERT_GE(scene.cameras.size(), 2u);
  const Camera first = resolve_camera(scene.cameras[0].spec, scene.bounds, scene.cameras[0].name);
  Camera large = resolve_camera(scene.cameras[1].spec, scene.bounds, scene.cameras[1].name);
  large.width = first.width * 2;
  large.height = first.height + 7;
  const Frame fresh = render_painter(scene, tree, first, {});
  PainterOptions no_color;
  no_color.color = false;
  Frame kept;
  render_painter(scene, tree, large, {}, kept);
  render_painter(scene, tree, first, no_color, kept);
  EXPECT_EQ(kept.width, first.width);
  EXPECT_EQ(kept.height, first.height);
  EXPECT_EQ(kept.id, fresh.id);
  EXPECT_EQ(kept.depth, fresh.depth);
  EXPECT_TRUE(kept.color.empty());
  render_painter(scene, tree, first, {}, kept);
  EXPECT_EQ(kept.id, fresh.id);
  EXPECT_EQ(kept.color, fresh.color);
  EXPECT_GT(covered_pixels(fresh), fresh.pixel_count() / 10);
}

TEST(RenderPainter, TranslucentMeshesBlendLikeTheAllHitsReference) {
  const Scene scene = load_scene(testing::data_dir() / "default" / "scene.json");
  ASSERT_TRUE(has_translucency(scene));  // the veil
  const Tree tree = build_tree(scene, {});
  const raycast::RayCaster caster(scene);
  const raycast::AllHitsCaster all_hits(scene);
  std::uint64_t blended = 0;
  for (const NamedCamera& named : scene.cameras) {
    const Camera camera = resolve_camera(named.spec, scene.bounds, named.name);
    PainterStats stats;
    PixelLayers layers;
    const Frame painter = render_painter(scene, tree, camera, {}, &stats, &layers);
    const ColorStats c = check::compare_colors(scene, camera, painter, layers, all_hits.render(camera), all_hits,
                                                      kDefaultSubpixelBits, caster.local_origin());
    EXPECT_EQ(c.unexplained(), 0u) << named.name << ": pixel (" << c.unexplained_x << ", " << c.unexplained_y << ")";
    EXPECT_LT(c.above_one_level, painter.pixel_count() / 200) << named.name;
    blended += stats.pixels_blended;
  }
  EXPECT_GT(blended, 1000u);
}

// Scenes and cameras of the shared corpus that stress the painter: coplanar faces back to back,
// levels full of coplanar walls seen from inside, a closed scan. Skipped when the corpus is absent.
TEST(RenderPainter, NoErrorPixelsOnSharedMeshes) {
  SL_REQUIRE_SHARED_MESHES();
  const fs::path root = testing::shared_meshes_dir();
  const nlohmann::json manifest = nlohmann::json::parse(std::ifstream(root / "manifest.json"));
  for (const char* id : {"osc_back_to_back", "osc_back_to_back2", "caret_double_cube", "cornell_box", "oa_dm4", "fandisk"}) {
    const auto entry = std::find_if(manifest.begin(), manifest.end(), [&](const nlohmann::json& e) { return e["id"] == id; });
    ASSERT_NE(entry, manifest.end()) << id;
    const Scene scene = load_scene(root / (*entry)["file"].get<std::string>());
    const Tree tree = build_tree(scene, {});
    const raycast::RayCaster caster(scene);
    std::vector<Camera> cameras = check::sphere_views(scene.bounds, 3, 320, 240);
    for (const auto& [name, c] : (*entry)["cameras"].items()) {
      CameraSpec spec;
      for (int a = 0; a < 3; ++a) {
        spec.camera.eye[a] = c["eye"][a];
        spec.camera.target[a] = c["target"][a];
        spec.camera.up[a] = c["up"][a];
      }
      spec.camera.fov_y_deg = c["fov_y_deg"];
      cameras.push_back(resolve_camera(spec, scene.bounds, name, 320, 240));
    }
    for (std::size_t k = 0; k < cameras.size(); ++k) {
      expect_no_errors(scene, tree, caster, cameras[k], std::string(id) + " camera " + std::to_string(k));
      expect_no_errors(scene, tree, caster, testing::calibrated_variant(cameras[k], static_cast<int>(k)),
                       std::string(id) + " calibrated camera " + std::to_string(k));
      expect_no_errors(scene, tree, caster, testing::orthographic_variant(cameras[k]),
                       std::string(id) + " orthographic camera " + std::to_string(k));
    }
  }
}

}  // namespace
}  // namespace sightline::bsp
