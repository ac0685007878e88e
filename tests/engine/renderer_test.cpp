// The Renderer against the layers it wraps (same frames bit for bit), across threads, and at its
// boundary (bad cameras, options and scenes are errors naming what is wrong).
#include <sightline/renderer.hpp>

#include <algorithm>
#include <cstring>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <span>
#include <thread>
#include <tuple>
#include <vector>

#include <sightline/error.hpp>

#include "core/view_transform.hpp"
#include "raster/render_zbuffer.hpp"
#include "raycast/ray_caster.hpp"
#include "tests/engine/test_scenes.hpp"
#include "tests/support/scene_builder.hpp"

namespace sightline {
namespace {

using testing::default_camera;
using testing::default_scene;

bool same_ids_and_depths(const Frame& a, const Frame& b) {
  return a.width == b.width && a.height == b.height && a.id == b.id &&
         std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0;
}

TEST(Renderer, ZBufferFramesEqualTheReferenceRasterizerBitForBit) {
  const Renderer renderer(default_scene());
  for (const char* name : {"main", "top", "grazing", "near_cut", "inside_sphere"}) {
    const Camera camera = default_camera(name);
    const RenderResult fast = renderer.render(camera, Method::ZBuffer);
    raster::ZBufferOptions reference;
    reference.path = RasterPath::Reference;
    EXPECT_TRUE(same_ids_and_depths(fast.frame, raster::render_zbuffer_reference(default_scene(), camera, reference))) << name;
    EXPECT_TRUE(std::get<ZBufferStats>(fast.stats.detail).fast_path);
    EXPECT_EQ(fast.stats.method, Method::ZBuffer);
  }
}

TEST(Renderer, RayCastFramesEqualTheCastersOwn) {
  const Renderer renderer(default_scene());
  const raycast::RayCaster caster(default_scene());
  const Camera camera = default_camera("main");
  EXPECT_TRUE(same_ids_and_depths(renderer.render(camera, Method::RayCast).frame, caster.render(camera)));
}

TEST(Renderer, EveryMethodFillsAFrameOfTheCamerasSize) {
  const Renderer renderer(default_scene());
  const Camera camera = default_camera("main", 64, 48);
  for (const Method m : all_methods()) {
    const RenderResult r = renderer.render(camera, m);
    EXPECT_EQ(r.frame.width, 64);
    EXPECT_EQ(r.frame.height, 48);
    EXPECT_EQ(r.frame.id.size(), 64u * 48u);
    EXPECT_GT(covered_pixels(r.frame), 0u) << method_name(m);
    EXPECT_EQ(r.composited, m == Method::Bsp);
  }
}

TEST(Renderer, ConcurrentCallsGiveTheSameFramesAsOneAfterAnother) {
  const Renderer renderer(default_scene());
  const std::vector<std::pair<Method, const char*>> jobs{
      {Method::ZBuffer, "main"}, {Method::ZBuffer, "top"}, {Method::Bsp, "grazing"}, {Method::RayCast, "near_cut"},
      {Method::ZBuffer, "inside_sphere"}, {Method::Scanline, "main"}};
  std::vector<Frame> serial;
  for (const auto& [m, name] : jobs) serial.push_back(renderer.render(default_camera(name), m).frame);
  std::vector<Frame> parallel(jobs.size());
  std::vector<std::thread> threads;
  for (int round = 0; round < 3; ++round) {
    threads.clear();
    for (std::size_t i = 0; i < jobs.size(); ++i)
      threads.emplace_back([&, i] { parallel[i] = renderer.render(default_camera(jobs[i].second), jobs[i].first).frame; });
    for (std::thread& t : threads) t.join();
    for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_TRUE(same_ids_and_depths(serial[i], parallel[i])) << i;
  }
}

TEST(Renderer, TheThreadCountDoesNotChangeTheFrame) {
  const Renderer renderer(default_scene());
  const Camera camera = default_camera("main", 320, 180);
  RenderOptions one;
  one.threads = 1;
  for (const Method m : {Method::ZBuffer, Method::Bsp, Method::RayCast})
    EXPECT_TRUE(same_ids_and_depths(renderer.render(camera, m).frame, renderer.render(camera, m, one).frame)) << method_name(m);
}

TEST(Renderer, WithoutColourOnlyIdsAndDepthAreFilled) {
  const Renderer renderer(default_scene());
  RenderOptions ids_only;
  ids_only.color = false;
  const Camera camera = default_camera("main");
  for (const Method m : all_methods()) {
    const RenderResult r = renderer.render(camera, m, ids_only);
    EXPECT_TRUE(r.frame.color.empty()) << method_name(m);
    EXPECT_TRUE(same_ids_and_depths(r.frame, renderer.render(camera, m).frame)) << method_name(m);
  }
}

TEST(Renderer, AFrameRenderedIntoAnEarlierResultIsTheFreshFrame) {
  // The result keeps the last frame's buffers: every pixel, colour and stat must still be the new
  // frame's, whatever was there (another view, size, method, or colour left out).
  const Renderer renderer(default_scene());
  RenderOptions ids_only;
  ids_only.color = false;
  RenderOptions layers;
  layers.record_layers = true;
  const std::vector<std::tuple<Method, const char*, int, const RenderOptions*>> frames{
      {Method::ZBuffer, "main", 96, nullptr},       {Method::ZBuffer, "top", 96, nullptr},
      {Method::Bsp, "grazing", 96, &layers},        {Method::ZBuffer, "near_cut", 64, &ids_only},
      {Method::ZBuffer, "inside_sphere", 64, nullptr}, {Method::RayCast, "main", 128, nullptr},
      {Method::ZBuffer, "main", 128, nullptr}};
  RenderResult reused;
  for (const auto& [m, name, width, options] : frames) {
    const Camera camera = default_camera(name, width, width * 3 / 4);
    const RenderOptions o = options ? *options : RenderOptions{};
    renderer.render(camera, m, o, reused);
    const RenderResult fresh = renderer.render(camera, m, o);
    EXPECT_TRUE(same_ids_and_depths(reused.frame, fresh.frame)) << name;
    EXPECT_EQ(reused.frame.color, fresh.frame.color) << name;
    EXPECT_EQ(reused.layers, fresh.layers) << name;
    EXPECT_EQ(reused.composited, fresh.composited) << name;
    EXPECT_EQ(reused.stats.method, m) << name;
  }
}

TEST(Renderer, ABatchGivesEachViewTheFrameOfASingleRender) {
  const Renderer renderer(default_scene());
  std::vector<Camera> cameras;
  for (const char* name : {"main", "top", "grazing", "near_cut", "inside_sphere", "main"}) cameras.push_back(default_camera(name));
  cameras[5].width = 64;  // views of different sizes in one batch
  for (const Method method : {Method::ZBuffer, Method::RayCast, Method::Bsp})
    for (const int threads : {1, 2}) {
      RenderOptions options;
      options.threads = threads;
      const std::vector<RenderResult> batch = renderer.render(cameras, method, options);
      ASSERT_EQ(batch.size(), cameras.size());
      for (std::size_t i = 0; i < cameras.size(); ++i) {
        const RenderResult single = renderer.render(cameras[i], method, options);
        EXPECT_TRUE(same_ids_and_depths(batch[i].frame, single.frame)) << method_name(method) << " view " << i;
        EXPECT_EQ(batch[i].frame.color.size(), single.frame.color.size());
        EXPECT_EQ(batch[i].stats.method, method);
      }
    }
}

TEST(Renderer, ABatchIntoEarlierResultsReusesThemAndResizes) {
  const Renderer renderer(default_scene());
  std::vector<Camera> cameras{default_camera("main"), default_camera("top")};
  std::vector<RenderResult> results(5);  // more than needed: resized
  renderer.render(cameras, Method::ZBuffer, {}, results);
  ASSERT_EQ(results.size(), 2u);
  std::swap(cameras[0], cameras[1]);
  renderer.render(cameras, Method::ZBuffer, {}, results);
  EXPECT_TRUE(same_ids_and_depths(results[0].frame, renderer.render(cameras[0], Method::ZBuffer).frame));
  EXPECT_TRUE(same_ids_and_depths(results[1].frame, renderer.render(cameras[1], Method::ZBuffer).frame));
}

TEST(Renderer, ABatchNamesItsFirstBadCameraBeforeRenderingAny) {
  const Renderer renderer(default_scene());
  std::vector<Camera> cameras(4, default_camera("main"));
  cameras[2].width = 0;
  cameras[3].near = -1.0;
  try {
    (void)renderer.render(cameras, Method::ZBuffer);
    FAIL() << "a batch with a zero-width camera rendered";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
    EXPECT_EQ(e.subject(), "cameras[2]") << e.what();
  }
}

TEST(Renderer, ABatchBeyondTheBudgetIsRefusedAsAWhole) {
  const Renderer renderer(default_scene());
  const std::vector<Camera> cameras(64, default_camera("main", 1024, 1024));
  RenderOptions options;
  options.memory_budget_bytes = 256ull << 20;  // one frame fits, 64 do not
  try {
    (void)renderer.render(cameras, Method::ZBuffer, options);
    FAIL() << "64 1024x1024 frames fit in 256 MiB";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BudgetExceeded);
    EXPECT_EQ(e.subject(), "cameras") << e.what();
  }
  EXPECT_NO_THROW((void)renderer.render(std::span(cameras).first(1), Method::ZBuffer, options));
}

TEST(Renderer, ABatchStopsWhenItsProgressSaysSo) {
  const Renderer renderer(default_scene());
  const std::vector<Camera> cameras(400, default_camera("main", 320, 180));
  std::uint64_t reports = 0, last_done = 0, total = 0;
  try {
    (void)renderer.render(cameras, Method::ZBuffer, {}, [&](std::uint64_t done, std::uint64_t all) {
      ++reports;
      last_done = done;
      total = all;
      return false;  // stop at the first report
    });
    FAIL() << "the batch ran to its end";
  } catch (const Cancelled& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Cancelled);
  }
  EXPECT_EQ(reports, 1u);
  EXPECT_EQ(total, cameras.size());
  EXPECT_LT(last_done, cameras.size());
}

TEST(Renderer, CastRaysNamesTheFirstBadRayAndStopsOnRequest) {
  const Renderer renderer(default_scene());
  const Camera camera = default_camera("main");
  std::vector<Ray> rays(2'000'000, Ray{camera.eye, glm::normalize(camera.target - camera.eye)});
  rays[1234].direction = glm::dvec3(0.0);
  try {
    (void)renderer.cast_rays(rays);
    FAIL() << "a zero direction was cast";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
    EXPECT_EQ(e.subject(), "rays[1234]");
  }
  rays[1234] = rays[0];
  EXPECT_THROW((void)renderer.cast_rays(rays, [](std::uint64_t, std::uint64_t) { return false; }), Cancelled);
}

TEST(Renderer, PrepareReportsTheBvhBuildAndStopsItOnRequest) {
  {
    const Renderer renderer(default_scene());
    EXPECT_THROW(renderer.prepare(Method::RayCast, [](std::uint64_t, std::uint64_t) { return false; }), Cancelled);
    // Not left half built: the next use builds it whole.
    EXPECT_TRUE(same_ids_and_depths(renderer.render(default_camera("main"), Method::RayCast).frame,
                                    raycast::RayCaster(default_scene()).render(default_camera("main"))));
  }
  const Renderer renderer(default_scene());
  std::uint64_t last_done = 0, last_total = 0, reports = 0;
  renderer.prepare(Method::RayCast, [&](std::uint64_t done, std::uint64_t total) {
    ++reports;
    last_done = done;
    last_total = total;
    return true;
  });
  EXPECT_GE(reports, 1u);  // at least the report at the end
  EXPECT_EQ(last_total, 1000u);
  EXPECT_LE(last_done, 1000u);
}

TEST(Renderer, PrepareWithATypicalViewLeavesLaterFramesUnchanged) {
  const Renderer plain(default_scene());
  RenderOptions ids_only;
  ids_only.color = false;
  for (const Method method : {Method::ZBuffer, Method::RayCast}) {
    const Renderer prepared(default_scene());
    // A typical view of another size and with colour: the spare frame it leaves only lends its
    // buffers; the next frames are what a renderer without it gives, colour left out as asked.
    prepared.prepare(method, default_camera("top", 320, 180));
    for (const char* name : {"main", "grazing"}) {
      const RenderResult got = prepared.render(default_camera(name), method, ids_only);
      const RenderResult want = plain.render(default_camera(name), method, ids_only);
      EXPECT_TRUE(same_ids_and_depths(got.frame, want.frame)) << name;
      EXPECT_TRUE(got.frame.color.empty()) << name;
    }
    const RenderResult coloured = prepared.render(default_camera("main"), method);
    EXPECT_EQ(coloured.frame.color, plain.render(default_camera("main"), method).frame.color);
  }
  const Renderer renderer(default_scene());
  Camera impossible = default_camera("main");
  impossible.near = -1.0;
  EXPECT_THROW(renderer.prepare(Method::ZBuffer, impossible), Error);
}

TEST(Renderer, EveryMethodAndAntiAliasingRenderAnOrthographicCamera) {
  const Renderer renderer(default_scene());
  const Camera main = default_camera("main");
  const Camera ortho = orthographic_camera(main.eye, main.target, main.up, 0.05, main.width, main.height, main.near, main.far);
  const RenderResult cast = renderer.render(ortho, Method::RayCast);
  const auto hits = [](const Frame& f) { return std::count_if(f.id.begin(), f.id.end(), [](std::uint32_t id) { return id != kNoHit; }); };
  EXPECT_GT(hits(cast.frame), 100);
  // Per pixel each agrees with the ray caster away from edges (the stress suite's orthographic
  // test, tests/app/stress/); here, as a whole: the same pixels to within the edge pixels, and
  // the rasterizing methods exactly the z-buffer's frame (the same snapping, fill rule and ties).
  const RenderResult z = renderer.render(ortho, Method::ZBuffer);
  for (const Method method : {Method::ZBuffer, Method::Bsp, Method::DepthSort, Method::Scanline, Method::Warnock}) {
    const RenderResult r = renderer.render(ortho, method);
    std::size_t same = 0;
    for (std::size_t i = 0; i < r.frame.pixel_count(); ++i) same += r.frame.id[i] == cast.frame.id[i];
    EXPECT_GT(same, r.frame.pixel_count() * 97 / 100) << method_name(method);
    if (method != Method::Bsp) {
      EXPECT_EQ(r.frame.id, z.frame.id) << method_name(method);
    }
  }
  // Anti-aliasing too: one centre sample through the z-buffer is the aliased frame's colour.
  const AntialiasResult aa = renderer.antialias(ortho, AntiAliasing{});  // the centre, a box filter
  ASSERT_EQ(aa.image.color.size(), z.frame.pixel_count());
  const RenderResult shaded = renderer.render(ortho, Method::ZBuffer, RenderOptions{});
  std::size_t equal = 0;
  for (std::size_t i = 0; i < z.frame.pixel_count(); ++i)
    equal += glm::all(glm::lessThan(glm::abs(glm::vec3(aa.image.color[i]) - shaded.frame.color[i]), glm::vec3(1e-6f)));
  EXPECT_EQ(equal, z.frame.pixel_count());
}

TEST(Renderer, SceneCamerasComeComplete) {
  const Scene& scene = default_scene();
  const Camera main = scene.camera("main", 160, 90);
  EXPECT_EQ(main.width, 160);
  EXPECT_NE(main.far, 100.0);  // fitted to the scene, not the spec's placeholder
  const Camera first = scene.camera();
  EXPECT_EQ(first.eye, scene.camera(scene.cameras.front().name).eye);
  try {
    (void)scene.camera("no such camera");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
  }
}

TEST(Renderer, BadCamerasAndOptionsAreErrorsNamingTheField) {
  const Renderer renderer(default_scene());
  Camera bad = default_camera("main");
  bad.target = bad.eye;
  try {
    (void)renderer.render(bad, Method::ZBuffer);
    FAIL() << "accepted eye == target";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "camera");
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
  }
  RenderOptions options;
  options.subpixel_bits = 0;
  try {
    (void)renderer.render(default_camera("main"), Method::ZBuffer, options);
    FAIL() << "accepted 0 sub-pixel bits";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "RenderOptions::subpixel_bits");
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
  }
  options = {};
  for (const int threads : {-1, kMaxThreads + 1, 1000000}) {
    options.threads = threads;
    for (const Method method : {Method::ZBuffer, Method::RayCast}) {
      try {
        (void)renderer.render(default_camera("main"), method, options);
        FAIL() << "accepted " << threads << " threads";
      } catch (const Error& e) {
        EXPECT_EQ(e.subject(), "RenderOptions::threads");
        EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
      }
    }
  }
}

// At 16 sub-pixel bits an image side over 14,336 pixels leaves the fixed-point range (the guard
// band would be narrower than the image, and triangles near its border were clipped away): every
// raster method refuses it, naming the limit; at the limit a triangle near the border is drawn
// where the ray caster sees it.
TEST(Renderer, SubpixelBitsThatOverflowTheFixedPointRangeOfAnImageAreRefused) {
  Scene scene = testing::scene_from_triangles({{-0.3, 0.9, 0}, {0.3, 0.9, 0}, {0, 0.98, 0}}, {{0, 1, 2}});
  Camera camera;
  camera.eye = {0, 0, 2};
  camera.target = {0, 0, 0};
  camera.fov_y_deg = 60;
  camera.width = 2;
  camera.height = 16384;
  camera.near = 0.1;
  camera.far = 10;
  const Renderer renderer(scene);
  RenderOptions options;
  options.subpixel_bits = 16;
  for (const Method method : {Method::ZBuffer, Method::Bsp, Method::Scanline, Method::DepthSort, Method::Warnock}) {
    try {
      (void)renderer.render(camera, method, options);
      ADD_FAILURE() << method_name(method) << " rendered 16 bits on a side of 16384";
    } catch (const Error& e) {
      EXPECT_EQ(e.subject(), "RenderOptions::subpixel_bits");
      EXPECT_NE(std::string(e.what()).find("use at most 15 bits, or a side of at most 14336"), std::string::npos) << e.what();
    }
  }
  camera.height = 14336;
  const Frame raycast = renderer.render(camera, Method::RayCast).frame;
  const Frame zbuffer = renderer.render(camera, Method::ZBuffer, options).frame;
  const auto covered = [](const Frame& f) { return std::count_if(f.id.begin(), f.id.end(), [](std::uint32_t id) { return id != kNoHit; }); };
  EXPECT_GT(covered(raycast), 100);
  EXPECT_NEAR(double(covered(zbuffer)), double(covered(raycast)), 8.0);
  options.subpixel_bits = 15;
  camera.height = 16384;
  EXPECT_GT(covered(renderer.render(camera, Method::ZBuffer, options).frame), 100);
}

// An orthographic view 1e-50 units across of a triangle a unit off: the clipper's doubles lost
// the vertices and every raster method drew a quarter of the pixels. Refused, naming a pixel size
// that works; at that size the frame is the ray caster's.
TEST(Renderer, AnOrthographicImageTooSmallForTheScenesReachIsRefused) {
  const Scene scene = testing::scene_from_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
  const Renderer renderer(scene);
  Camera camera = orthographic_camera({0.3, 0.3, 3}, {0.3, 0.3, 0}, {0, 1, 0}, 1e-50, 32, 24, 0.1, 10);
  for (const Method method : {Method::ZBuffer, Method::Bsp, Method::Scanline, Method::DepthSort, Method::Warnock}) {
    try {
      (void)renderer.render(camera, method);
      ADD_FAILURE() << method_name(method) << " rendered a view 2.4e-49 across";
    } catch (const Error& e) {
      EXPECT_EQ(e.subject(), "camera");
      EXPECT_NE(std::string(e.what()).find("cannot place its vertices to a pixel"), std::string::npos) << e.what();
    }
  }
  const Frame ray = renderer.render(camera, Method::RayCast).frame;
  EXPECT_EQ(std::count(ray.id.begin(), ray.id.end(), 0u), 32 * 24);
  camera = orthographic_camera({0.3, 0.3, 3}, {0.3, 0.3, 0}, {0, 1, 0}, 1e-11, 32, 24, 0.1, 10);
  const Frame z = renderer.render(camera, Method::ZBuffer).frame;
  EXPECT_EQ(std::count(z.id.begin(), z.id.end(), 0u), 32 * 24);
}

TEST(Renderer, AMemoryBudgetBelowTheFrameIsRefusedBeforeRendering) {
  const Renderer renderer(default_scene());
  RenderOptions options;
  options.experimental.raster = RasterPath::Reference;
  options.memory_budget_bytes = 1 << 20;  // 1 MiB: less than a 1024x768 frame needs
  try {
    (void)renderer.render(default_camera("main", 1024, 768), Method::ZBuffer, options);
    FAIL() << "rendered past the budget";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("MiB budget"), std::string::npos) << e.what();
  }
}

TEST(Renderer, ScenesThatDoNotHoldTogetherAreRefused) {
  Scene scene;
  scene.source = "hand-made";
  testing::append_box(scene, {0, 0, 0}, {1, 1, 1});
  Scene bad_index = scene;
  bad_index.triangles[3][1] = 1000;
  EXPECT_THROW(Renderer{bad_index}, Error);
  Scene nan_vertex = scene;
  nan_vertex.vertices[2].y = std::nan("");
  EXPECT_THROW(Renderer{nan_vertex}, Error);
  Scene no_mesh = scene;
  no_mesh.triangle_mesh.pop_back();
  EXPECT_THROW(Renderer{no_mesh}, Error);
  EXPECT_NO_THROW(Renderer{scene});
}

TEST(Renderer, ABspTreeOfAnotherSceneIsRefused) {
  Scene other;
  other.source = "other";
  testing::append_box(other, {0, 0, 0}, {1, 1, 1});
  Renderer renderer(default_scene());
  EXPECT_THROW(renderer.set_bsp(BspTree::build(other)), Error);
  EXPECT_THROW(renderer.set_bsp(BspTree{}), Error);
  EXPECT_FALSE(renderer.has_bsp());
}

TEST(Renderer, TheTreeBuiltOnDemandDrawsWhatAGivenTreeDraws) {
  const Renderer on_demand(default_scene());
  Renderer given(default_scene());
  given.set_bsp(BspTree::build(default_scene()));
  EXPECT_TRUE(given.has_bsp());
  const Camera camera = default_camera("grazing");
  EXPECT_TRUE(same_ids_and_depths(on_demand.render(camera, Method::Bsp).frame, given.render(camera, Method::Bsp).frame));
  EXPECT_TRUE(on_demand.has_bsp());
}

TEST(Renderer, RaysThroughPixelCentresHitWhatTheRayCastFrameShows) {
  const Renderer renderer(default_scene());
  const Camera camera = default_camera("main", 64, 36);
  const Frame frame = renderer.render(camera, Method::RayCast).frame;
  const raycast::RayCaster caster(default_scene());
  std::vector<Ray> rays;
  const ViewTransform view = make_view_transform(camera);
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) rays.push_back({camera.eye, view.pixel_ray_direction(x, y), camera.near, camera.far});
  const std::vector<RayHit> hits = renderer.cast_rays(rays);
  ASSERT_EQ(hits.size(), frame.pixel_count());
  std::size_t same = 0;
  for (std::size_t i = 0; i < hits.size(); ++i) same += hits[i].id == frame.id[i];
  // The frame's rays are made relative to the caster's local origin in float32, these in world
  // space: the two can differ only on edges.
  EXPECT_GE(same, frame.pixel_count() * 99 / 100);
  EXPECT_THROW((void)renderer.cast_ray(Ray{camera.eye, glm::dvec3(0.0)}), Error);
}

}  // namespace
}  // namespace sightline
