// Checker::check_frame on frames from a renderer nobody here wrote: Mesa's llvmpipe, driven through
// OSMesa as an OpenGL program drives it (tests/support/osmesa_frame.hpp). Correct GL frames have no
// wrong pixel with either depth buffer (24-bit fixed point, float32), with ids and depth, ids alone
// or depth alone; a GL frame corrupted in a known way is classified to the pixel.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>

#include "check/check_views.hpp"
#include "mesh/camera_fit.hpp"
#include "tests/support/osmesa_frame.hpp"
#include "tests/support/shared_meshes.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

using testing::GlDepthBuffer;
using testing::GlReadBack;

constexpr GlDepthBuffer kDepthBuffers[] = {GlDepthBuffer::Fixed24, GlDepthBuffer::Float32};

struct Channels {
  bool depth, ids;
  const char* name;
};
constexpr Channels kChannels[] = {{true, true, "ids+depth"}, {false, true, "ids"}, {true, false, "depth"}};

// A scene, its checker and the GL program drawing it.
struct GlScene {
  explicit GlScene(const std::filesystem::path& path) : renderer(load_scene(path)), checker(renderer), gl(renderer.scene()) {}
  const Scene& scene() const { return renderer.scene(); }

  Renderer renderer;
  Checker checker;
  testing::OsmesaFrameRenderer gl;
};

std::filesystem::path default_scene() { return testing::data_dir() / "default" / "scene.json"; }

std::uint64_t covered_pixels(const ExternalFrame& f) {
  return static_cast<std::uint64_t>(std::count_if(f.id.begin(), f.id.end(), [](std::uint32_t id) { return id != kNoHit; }));
}

// The listed wrong pixels, for a failure message.
std::string describe_listed(const FrameCheck& c) {
  std::string text;
  for (const FramePixel& p : c.listed)
    text += "\n  (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ") " + pixel_class_name(p.cls) + ", frame id " +
            std::to_string(p.frame_id) + ", reference id " + std::to_string(p.reference_id) + ", edge distance " +
            std::to_string(p.edge_distance_px) + " px: " + p.reason;
  return text;
}

// Draws `view` with both depth buffers and checks ids with depth, ids alone and depth alone: no
// pixel may be wrong. `matrix` replaces gl_clip_from_world(camera) when given. Each check's edge
// and depth-tie counts are printed and recorded as test properties.
void expect_no_wrong_pixels(GlScene& s, const std::string& view, const Camera& camera,
                            const std::optional<glm::mat4>& matrix = std::nullopt) {
  for (const GlDepthBuffer buffer : kDepthBuffers)
    for (const Channels& channels : kChannels) {
      const GlReadBack read{.depth_buffer = buffer, .depth = channels.depth, .ids = channels.ids};
      const auto start = std::chrono::steady_clock::now();
      const ExternalFrame frame = matrix ? s.gl.render(*matrix, camera.width, camera.height, read) : s.gl.render(camera, read);
      const auto drawn = std::chrono::steady_clock::now();
      const FrameCheck c = s.checker.check_frame(camera, frame, testing::gl_frame_convention(camera, buffer), view);
      const auto checked = std::chrono::steady_clock::now();
      const std::string label = view + " " + testing::gl_depth_buffer_name(buffer) + " " + channels.name;
      EXPECT_EQ(c.wrong_pixels(), 0u) << label << describe_listed(c);
      EXPECT_TRUE(c.diagnosis.empty()) << label << ": " << c.diagnosis;
      if (channels.ids) {  // the view sees the scene: the check is not comparing two empty frames
        EXPECT_GT(covered_pixels(frame), frame.id.size() / 20) << label;
      }
      const auto ms = [](auto from, auto to) { return std::chrono::duration<double, std::milli>(to - from).count(); };
      std::printf("[llvmpipe] %s: edge %llu, depth_tie %llu, agree %llu of %zu (drawn in %.0f ms, checked in %.0f ms)\n",
                  label.c_str(), static_cast<unsigned long long>(c.count(PixelClass::Edge)),
                  static_cast<unsigned long long>(c.count(PixelClass::DepthTie)),
                  static_cast<unsigned long long>(c.count(PixelClass::Agree)), c.classes.size(), ms(start, drawn), ms(drawn, checked));
      ::testing::Test::RecordProperty(label + " edge", std::to_string(c.count(PixelClass::Edge)));
    }
}

// The camera a shared mesh's manifest suggests under `name`, at width x height.
std::optional<Camera> manifest_camera(const Scene& scene, const std::string& file, const std::string& name, int width, int height) {
  for (const testing::SharedMeshView& view : testing::shared_mesh_views(testing::shared_meshes_dir()))
    if (view.file == file && view.camera_name == name) return resolve_camera(view.spec, scene.bounds, file, width, height);
  return std::nullopt;
}

// Correct frames -----------------------------------------------------------------------------

TEST(LlvmpipeFrame, DefaultSceneFromItsOwnCameraHasNoWrongPixels) {
  GlScene s(default_scene());
  std::printf("[llvmpipe] %s\n", s.gl.renderer_name().c_str());
  expect_no_wrong_pixels(s, "default main", s.scene().camera("", 320, 240));
}

// top looks straight down, grazing skims the terrain, near_cut's near plane cuts through the
// geometry, inside_sphere sees the sphere's inside (back faces: nothing is culled).
TEST(LlvmpipeFrame, DefaultSceneFromItsOtherCamerasHasNoWrongPixels) {
  GlScene s(default_scene());
  for (const char* name : {"top", "grazing", "near_cut", "inside_sphere"})
    expect_no_wrong_pixels(s, std::string("default ") + name, s.scene().camera(name, 320, 240));
}

TEST(LlvmpipeFrame, DefaultSceneFromFourViewsAroundItHasNoWrongPixels) {
  GlScene s(default_scene());
  const std::vector<Camera> views = check::sphere_views(s.scene().bounds, 4, 320, 240);
  for (std::size_t i = 0; i < views.size(); ++i) expect_no_wrong_pixels(s, "default sphere " + std::to_string(i), views[i]);
}

// Most programs compute their matrices in float with glm; the frames still have no wrong pixel.
TEST(LlvmpipeFrame, DefaultSceneWithGlmFloatMatricesHasNoWrongPixels) {
  GlScene s(default_scene());
  for (const char* name : {"main", "grazing", "near_cut"}) {
    const Camera camera = s.scene().camera(name, 320, 240);
    expect_no_wrong_pixels(s, std::string("default float ") + name, camera, testing::glm_float_clip_from_world(camera));
  }
}

TEST(LlvmpipeFrame, StanfordBunnyHasNoWrongPixels) {
  SL_REQUIRE_SHARED_MESHES();
  GlScene s(testing::shared_meshes_dir() / "objects" / "stanford_bunny.ply");
  expect_no_wrong_pixels(s, "bunny framed", frame_scene(s.scene(), 640, 480));
  expect_no_wrong_pixels(s, "bunny from +x", check::sphere_views(s.scene().bounds, 1, 640, 480)[0]);
}

// A Quake-3-engine level in Quake units (coordinates up to 1672, not re-centred): seen from outside
// its shell, and from its first spawn point (T-junctions, coplanar faces: many depth ties; at
// 320x240, since every pixel is covered there and the check of each costs more).
TEST(LlvmpipeFrame, OpenArenaLevelHasNoWrongPixelsFromOutsideAndFromItsSpawnPoint) {
  SL_REQUIRE_SHARED_MESHES();
  GlScene s(testing::shared_meshes_dir() / "scenes" / "oa_dm1.ply");
  expect_no_wrong_pixels(s, "oa_dm1 framed", frame_scene(s.scene(), 640, 480));
  const std::optional<Camera> spawn = manifest_camera(s.scene(), "scenes/oa_dm1.ply", "inside_spawn", 320, 240);
  ASSERT_TRUE(spawn) << "manifest.json has no inside_spawn camera for scenes/oa_dm1.ply";
  expect_no_wrong_pixels(s, "oa_dm1 inside_spawn", *spawn);
}

// From inside a level, a 24-bit (or float32) window depth buffer with a near plane of 0.4 cannot
// tell apart surfaces a few centimetres apart 300 units off: llvmpipe showed the farther of two
// overlapping brush faces at 8 pixels of oa_dm4 (0.025 apart at depth 304, the buffer resolving
// 0.07 there) and at 20 of the Irrlicht room. Either is its answer: depth ties, not errors.
TEST(LlvmpipeFrame, LevelsFromInsideHaveNoWrongPixelsWhereTheDepthBufferTiesTwoSurfaces) {
  SL_REQUIRE_SHARED_MESHES();
  for (const auto& [file, name] : {std::pair{"scenes/oa_dm4.ply", "inside_spawn"}, std::pair{"scenes/irrlicht_room.ply", "inside"}}) {
    GlScene s(testing::shared_meshes_dir() / file);
    const std::optional<Camera> camera = manifest_camera(s.scene(), file, name, 640, 480);
    ASSERT_TRUE(camera) << file << " has no camera " << name;
    expect_no_wrong_pixels(s, std::string(file) + " " + name, *camera);
  }
}

// Corrupted frames ---------------------------------------------------------------------------

// The top-left corner of a side x side block of covered pixels, from the frame's middle third on;
// (-1, -1) when there is none.
std::pair<int, int> covered_block(const ExternalFrame& f, int side) {
  for (int y = f.height / 3; y + side < f.height; ++y)
    for (int x = f.width / 3; x + side < f.width; ++x) {
      bool all = true;
      for (int dy = 0; dy < side && all; ++dy)
        for (int dx = 0; dx < side && all; ++dx) all = f.id[std::size_t(y + dy) * f.width + (x + dx)] != kNoHit;
      if (all) return {x, y};
    }
  return {-1, -1};
}

// Triangle `id`'s corners in pixels (the camera's Integer convention: pixel (x, y)'s centre is at
// (x, y)); nullopt when one is not in front of the near plane.
std::optional<std::array<glm::dvec2, 3>> projected_corners(const Scene& scene, const Camera& camera, std::uint32_t id) {
  const glm::dvec3 corners[3] = {scene.vertices[scene.triangles[id][0]], scene.vertices[scene.triangles[id][1]],
                                 scene.vertices[scene.triangles[id][2]]};
  const glm::dmat4 world_to_camera = intrinsics_of(camera).world_to_camera;
  for (const glm::dvec3& p : corners)
    if (!((world_to_camera * glm::dvec4(p, 1.0)).z > camera.near)) return std::nullopt;
  const std::vector<glm::dvec2> uv = project_points(camera, corners);
  return std::array<glm::dvec2, 3>{uv[0], uv[1], uv[2]};
}

// A triangle the frame shows whose whole projection lies more than `gap` pixels from the block.
std::uint32_t far_visible_triangle(const Scene& scene, const Camera& camera, const ExternalFrame& f, int bx, int by, int side,
                                   double gap) {
  for (const std::uint32_t id : f.id) {
    if (id == kNoHit) continue;
    const auto corners = projected_corners(scene, camera, id);
    if (!corners) continue;
    double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
    for (const glm::dvec2& c : *corners) {
      lo_x = std::min(lo_x, c.x), hi_x = std::max(hi_x, c.x);
      lo_y = std::min(lo_y, c.y), hi_y = std::max(hi_y, c.y);
    }
    if (lo_x > bx + side + gap || hi_x < bx - gap || lo_y > by + side + gap || hi_y < by - gap) return id;
  }
  return kNoHit;
}

// Distance in pixels from pixel (x, y)'s centre to the nearest edge of triangle `id`.
double edge_distance_px(const Scene& scene, const Camera& camera, int x, int y, std::uint32_t id) {
  const auto corners = projected_corners(scene, camera, id);
  if (!corners) return 1e300;
  const glm::dvec2 centre{x, y};
  double best = 1e300;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec2 a = (*corners)[k], ab = (*corners)[(k + 1) % 3] - a;
    const double t = std::clamp(glm::dot(centre - a, ab) / std::max(glm::dot(ab, ab), 1e-300), 0.0, 1.0);
    best = std::min(best, glm::length(centre - (a + t * ab)));
  }
  return best;
}

TEST(LlvmpipeFrame, IdsSwappedInABlockAreErrorsAwayFromEdgesAndNothingOutsideTheBlockIsWrong) {
  GlScene s(default_scene());
  const Camera camera = s.scene().camera("", 320, 240);
  const FrameConvention convention = testing::gl_frame_convention(camera, GlDepthBuffer::Fixed24);
  const ExternalFrame gl_frame = s.gl.render(camera, {});
  constexpr int kSide = 8;
  const auto [bx, by] = covered_block(gl_frame, kSide);
  ASSERT_GE(bx, 0);
  const std::uint32_t other = far_visible_triangle(s.scene(), camera, gl_frame, bx, by, kSide, 40.0);
  ASSERT_NE(other, kNoHit);
  const auto in_block = [&](int x, int y) { return x >= bx && x < bx + kSide && y >= by && y < by + kSide; };
  const auto swapped = [&](bool with_depth) {
    ExternalFrame e = gl_frame;
    if (!with_depth) e.depth.clear();
    for (int y = by; y < by + kSide; ++y)
      for (int x = bx; x < bx + kSide; ++x) e.id[std::size_t(y) * e.width + x] = other;
    return e;
  };

  // Ids alone: each block pixel is an error, or lies within the edge tolerance of the reference's
  // triangle there (the swapped-in triangle's edges are all far away).
  Frame reference;
  const FrameCheck ids = s.checker.check_frame(camera, swapped(false), convention, "swapped ids", 64, &reference);
  const double edge_tolerance = Checker::snap_tolerance_px(8) + 1e-3;  // + the float32 terms, well below 1e-3 px here
  std::uint64_t errors = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const std::size_t i = std::size_t(y) * camera.width + x;
      const PixelClass cls = ids.classes[i];
      if (!in_block(x, y)) {
        EXPECT_TRUE(cls == PixelClass::Agree || cls == PixelClass::Edge) << pixel_class_name(cls) << " at " << x << ", " << y;
        continue;
      }
      if (cls == PixelClass::Error) {
        ++errors;
        continue;
      }
      EXPECT_EQ(cls, PixelClass::Edge) << x << ", " << y;
      EXPECT_LE(edge_distance_px(s.scene(), camera, x, y, reference.id[i]), edge_tolerance) << x << ", " << y;
    }
  EXPECT_GE(errors, std::uint64_t(kSide * kSide * 3 / 4));
  EXPECT_EQ(ids.count(PixelClass::Error), errors);
  EXPECT_EQ(ids.wrong_pixels(), errors);
  ASSERT_FALSE(ids.listed.empty());
  EXPECT_EQ(ids.listed[0].frame_id, other);
  for (const FramePixel& p : ids.listed) {
    EXPECT_TRUE(in_block(p.x, p.y)) << p.x << ", " << p.y;
    EXPECT_GT(p.edge_distance_px, Checker::snap_tolerance_px(8)) << p.x << ", " << p.y;
  }

  // With the depth, which is not the swapped-in triangle's, every block pixel is wrong, and still
  // nothing else.
  const FrameCheck both = s.checker.check_frame(camera, swapped(true), convention, "swapped ids with depth");
  EXPECT_EQ(both.count(PixelClass::Error), errors);
  EXPECT_EQ(both.wrong_pixels(), std::uint64_t(kSide * kSide));
  std::printf("[llvmpipe] swapped block %dx%d at (%d, %d) to triangle %u: %llu errors, %llu edge pixels\n", kSide, kSide, bx, by,
              other, static_cast<unsigned long long>(errors), static_cast<unsigned long long>(kSide * kSide - errors));
}

// A stride bug: one row of the frame written 3 pixels to the right (its first 3 pixels empty). Only
// that row's pixels can be wrong, and each of them is accounted for: a pixel whose value did not
// change keeps its class; a changed one is wrong (another surface away from every edge of both
// triangles, or the reference's surface, or one tying with it, at a depth beyond its precision), or
// an edge within the tolerance, or the reference's surface at a depth within it.
TEST(LlvmpipeFrame, ARowShiftedSidewaysIsWrongInThatRowOnlyAndEveryChangedPixelIsAccountedFor) {
  GlScene s(default_scene());
  const Camera camera = s.scene().camera("", 320, 240);
  const FrameConvention convention = testing::gl_frame_convention(camera, GlDepthBuffer::Fixed24);
  const ExternalFrame gl_frame = s.gl.render(camera, {});
  Frame reference;
  const FrameCheck base = s.checker.check_frame(camera, gl_frame, convention, "as drawn", 0, &reference);
  ASSERT_EQ(base.wrong_pixels(), 0u);
  const int row = camera.height / 2, shift = 3, width = camera.width;
  ExternalFrame shifted = gl_frame;
  for (int x = 0; x < width; ++x) {
    const std::size_t to = std::size_t(row) * width + x;
    const bool empty = x < shift;
    shifted.id[to] = empty ? kNoHit : gl_frame.id[to - shift];
    shifted.depth[to] = empty ? 1.0 : gl_frame.depth[to - shift];
  }
  const FrameCheck c = s.checker.check_frame(camera, shifted, convention, "shifted row", 0);
  for (std::size_t i = 0; i < c.classes.size(); ++i)
    if (i / width != std::size_t(row)) ASSERT_EQ(c.classes[i], base.classes[i]) << "pixel " << i % width << ", " << i / width;

  const double snap = Checker::snap_tolerance_px(8);
  std::uint64_t changed = 0, wrong = 0, edge = 0, within = 0;
  for (int x = 0; x < width; ++x) {
    const std::size_t i = std::size_t(row) * width + x;
    const PixelClass cls = c.classes[i];
    if (shifted.id[i] == gl_frame.id[i] && shifted.depth[i] == gl_frame.depth[i]) {
      EXPECT_EQ(cls, base.classes[i]) << x;
      continue;
    }
    ++changed;
    const std::uint32_t id = shifted.id[i], r = reference.id[i];
    if (cls == PixelClass::Error || cls == PixelClass::Coverage) {
      ++wrong;
      EXPECT_NE(id, r) << x;
      for (const std::uint32_t t : {id, r})
        if (t != kNoHit) EXPECT_GT(edge_distance_px(s.scene(), camera, x, row, t), snap) << x << ": triangle " << t;
    } else if (cls == PixelClass::Depth) {
      ++wrong;  // the reference's surface (or one tying with it) at the depth of another pixel
      EXPECT_NE(shifted.depth[i], gl_frame.depth[i]) << x;
    } else if (cls == PixelClass::Edge) {
      ++edge;
      double nearest = 1e300;
      for (const std::uint32_t t : {id, r})
        if (t != kNoHit) nearest = std::min(nearest, edge_distance_px(s.scene(), camera, x, row, t));
      EXPECT_LE(nearest, snap + 1e-3) << x;
    } else {
      ++within;  // the same surface at a depth its precision cannot tell from the exact one, or a tie
      EXPECT_TRUE(cls == PixelClass::Agree || cls == PixelClass::DepthTie) << x;
      if (cls == PixelClass::Agree) EXPECT_EQ(id, r) << x;
    }
  }
  EXPECT_EQ(c.wrong_pixels(), wrong);
  EXPECT_GT(changed, std::uint64_t(width / 2)) << "the row crosses the scene";
  EXPECT_GE(wrong, changed * 3 / 4);
  std::printf("[llvmpipe] row %d shifted by %d: %llu pixels changed, %llu wrong (%llu error, %llu coverage, %llu depth), %llu edge, "
              "%llu within the precision\n",
              row, shift, (unsigned long long)changed, (unsigned long long)wrong, (unsigned long long)c.count(PixelClass::Error),
              (unsigned long long)c.count(PixelClass::Coverage), (unsigned long long)c.count(PixelClass::Depth),
              (unsigned long long)edge, (unsigned long long)within);
}

// Small, since nearly every pixel of such a frame is wrong and each costs the exact tests.
TEST(LlvmpipeFrame, AFrameReadBackWithoutTheRowFlipIsDiagnosedAsFlippedVertically) {
  GlScene s(default_scene());
  const Camera camera = s.scene().camera("", 80, 60);
  for (const GlReadBack& read : {GlReadBack{.depth_buffer = GlDepthBuffer::Fixed24, .flip_rows = false},
                                 GlReadBack{.depth_buffer = GlDepthBuffer::Fixed24, .depth = false, .flip_rows = false},
                                 GlReadBack{.depth_buffer = GlDepthBuffer::Float32, .ids = false, .flip_rows = false}}) {
    const FrameCheck c = s.checker.check_frame(camera, s.gl.render(camera, read), testing::gl_frame_convention(camera, read.depth_buffer));
    const std::string label = std::string(testing::gl_depth_buffer_name(read.depth_buffer)) + (read.depth ? " depth" : "") +
                              (read.ids ? " ids" : "");
    EXPECT_GT(c.wrong_pixels(), c.classes.size() / 20) << label;
    EXPECT_NE(c.diagnosis.find("flipped vertically"), std::string::npos) << label << ": " << c.diagnosis;
  }
}

// The classic mistake: glFrustum from a K whose pixel centres are integers (OpenCV's), so the
// image moves by half a pixel. The ids are wrong along every edge.
TEST(LlvmpipeFrame, AHalfPixelShiftOfTheProjectionIsCaught) {
  GlScene s(default_scene());
  const Camera camera = s.scene().camera("", 160, 120);
  Camera shifted = camera;
  Pinhole k = pinhole_of(camera, PixelCenters::Half);
  k.pixel_centers = PixelCenters::Integer;
  shifted.pinhole = k;
  const ExternalFrame frame = s.gl.render(shifted, {.depth = false});
  const FrameCheck c = s.checker.check_frame(camera, frame, testing::gl_frame_convention(camera, GlDepthBuffer::Fixed24));
  EXPECT_GT(c.wrong_pixels(), covered_pixels(frame) / 20);
  EXPECT_GT(c.count(PixelClass::Error), 0u);
  EXPECT_GT(c.count(PixelClass::Coverage), 0u);
}

TEST(LlvmpipeFrame, WindowDepthReadWithAFarPlaneOnePercentOffIsDepthAlmostEverywhere) {
  GlScene s(default_scene());
  const Camera camera = s.scene().camera("", 320, 240);
  for (const GlDepthBuffer buffer : kDepthBuffers) {
    const ExternalFrame frame = s.gl.render(camera, {.depth_buffer = buffer});
    FrameConvention convention = testing::gl_frame_convention(camera, buffer);
    *convention.far *= 1.01;
    const FrameCheck c = s.checker.check_frame(camera, frame, convention);
    EXPECT_GT(c.count(PixelClass::Depth), covered_pixels(frame) * 9 / 10) << testing::gl_depth_buffer_name(buffer);
  }
}

// Where a GL renderer's float32 arithmetic shows ----------------------------------------------

// A sliver of oa_dm1 (triangles 3715 and 3725 by vertex 2381: 0.03 px wide, 70 px long, depth
// gradient 4-8 units per pixel) seen edge-on. llvmpipe's depth at a pixel 0.001-0.014 px from its
// long edge is off from the exact plane by 1.07 (3715) and 1.10 (3725) times gradient x the 8-bit
// snapping bound, beyond the check's depth slack (frame precision + gradient x snap). Snapping alone
// does not explain it (the plane through the vertices rounded to 1/256 px is within 0.002 of the
// exact one); llvmpipe's float32 plane set-up of a sliver (twice its area, 2.2 px^2, is a difference
// of products near 2200) does: the check's slack has a term for it (2^-23 L^2 / 2A times the
// triangle's depth range).
TEST(LlvmpipeFrame, AnEdgeOnSliverOfTheOpenArenaLevelIsWithinTheDepthPrecision) {
  SL_REQUIRE_SHARED_MESHES();
  GlScene s(testing::shared_meshes_dir() / "scenes" / "oa_dm1.ply");
  // Pixel (332, 260), triangle 3715: depth 2683.6201 for the plane's 2683.60456 (off 0.0155, slack 0.0147).
  expect_no_wrong_pixels(s, "oa_dm1 sphere 3 of 4", check::sphere_views(s.scene().bounds, 4, 640, 480)[3]);
  // Pixel (251, 255), triangle 3725, glm float matrices: 2474.55098 for 2474.52445 (off 0.0265, slack 0.0243).
  const Camera camera = check::sphere_views(s.scene().bounds, 2, 640, 480)[1];
  expect_no_wrong_pixels(s, "oa_dm1 float sphere 1 of 2", camera, testing::glm_float_clip_from_world(camera));
}

// oa_sago2's overview sees a skybox sliver (triangle 41157) a quarter of a pixel wide and 274 long,
// its depth running from 7150 to 10222: llvmpipe's depth on it is off from the exact plane by 1.43
// near one end, 3.6 times 2^-23 L^2 / 2A times the depth range; its float32 plane set-up allows
// up to 3 2^-22 of that (external_frame_check.cpp: renderer_float_slack).
TEST(LlvmpipeFrame, ASkyboxSliverOfOaSago2IsWithinTheFloat32PlaneSetUp) {
  SL_REQUIRE_SHARED_MESHES();
  GlScene s(testing::shared_meshes_dir() / "scenes" / "oa_sago2.ply");
  const std::optional<Camera> camera = manifest_camera(s.scene(), "scenes/oa_sago2.ply", "overview", 640, 480);
  ASSERT_TRUE(camera);
  expect_no_wrong_pixels(s, "oa_sago2 overview", *camera);
}

// q3_20kdm2 from its spawn point (eye 1335 units from the origin, near 0.39, far 2723) with glm
// float matrices and the 24-bit buffer: 1290 pixels of the floor (triangles 5772-5774, rows
// 471-478) are off by 0.0045 at depth 69 (window 0.99447), beyond the 24-bit window precision of
// 0.0037 plus gradient x snap. The float32 transform of world coordinates near 1000 (the glm
// matrix's z-row translation, then the shader's products) errs by about 1000 x 2^-24 in clip z,
// which at w = 69 is some 4e-7 of window depth, more than the 2^-24 + 2^-22 the check allows (the
// matrix rounded once from double passes here). The check's slack has a term for a float32
// transform of world coordinates (2^-23 (|v| + |eye|) in clip z, grown by window depth's z (f - n) / (n f)).
TEST(LlvmpipeFrame, GlmFloatMatricesAtTheQuakeLevelsSpawnPointAreWithinThe24BitDepthPrecision) {
  SL_REQUIRE_SHARED_MESHES();
  GlScene s(testing::shared_meshes_dir() / "scenes" / "q3_20kdm2.ply");
  const std::optional<Camera> spawn = manifest_camera(s.scene(), "scenes/q3_20kdm2.ply", "inside_spawn", 640, 480);
  ASSERT_TRUE(spawn);
  expect_no_wrong_pixels(s, "q3_20kdm2 float inside_spawn", *spawn, testing::glm_float_clip_from_world(*spawn));
}

}  // namespace
}  // namespace sightline
