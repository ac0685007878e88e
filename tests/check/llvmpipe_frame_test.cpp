#include <gtest/gtest.h>
#include <chrono>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>
#include "check/check_views.hpp"
#include "check/pixel_classifier.hpp"
#include "core/view_transform.hpp"
#include "check/stored_depth.hpp"
#include "mesh/camera_fit.hpp"
#include "tests/support/osmesa_frame.hpp"
#include "tests/support/shared_meshes.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {
using testing::GlDepthBuffer;

void report(const FrameCheck& c, const std::string& name) {
  std::printf("%s: agree %llu edge %llu tie %llu err %llu depth %llu cov %llu %s\n", name.c_str(),
              (unsigned long long)c.count(PixelClass::Agree), (unsigned long long)c.count(PixelClass::Edge),
              (unsigned long long)c.count(PixelClass::DepthTie), (unsigned long long)c.count(PixelClass::Error),
              (unsigned long long)c.count(PixelClass::Depth), (unsigned long long)c.count(PixelClass::Coverage), c.diagnosis.c_str());
  int k = 0;
  for (const FramePixel& p : c.listed) {
    if (k++ > 5) break;
    std::printf("   (%d,%d) %s frame %u ref %u fd %.9g rd %.9g tol %.3g edge %.3g: %s\n", p.x, p.y, pixel_class_name(p.cls), p.frame_id,
                p.reference_id, p.frame_depth, p.reference_depth, p.depth_tolerance, p.edge_distance_px, p.reason.c_str());
  }
}

glm::mat4 float_matrix(const Camera& c) {
  const glm::mat4 view = glm::lookAt(glm::vec3(c.eye), glm::vec3(c.target), glm::vec3(c.up));
  const glm::mat4 proj = glm::perspective(glm::radians(float(c.fov_y_deg)), float(c.width) / float(c.height), float(c.near), float(c.far));
  return proj * view;
}

void run(const Checker& checker, testing::OsmesaFrameRenderer& gl, const Camera& camera, const std::string& name) {
  std::size_t covered = 0;
  {
    const ExternalFrame f = gl.render(camera, {});
    for (auto id : f.id) covered += id != kNoHit;
    const ExternalFrame g = gl.render(camera, {.depth_buffer = GlDepthBuffer::Float32});
    double maxdiff = 0;
    for (std::size_t i = 0; i < f.depth.size(); ++i) maxdiff = std::max(maxdiff, std::abs(f.depth[i] - g.depth[i]));
    std::printf("%s: covered %zu of %zu; max |d24 - d32f| %.3g\n", name.c_str(), covered, f.id.size(), maxdiff);
  }
  for (GlDepthBuffer depth : {GlDepthBuffer::Fixed24, GlDepthBuffer::Float32}) {
    const FrameConvention conv = testing::gl_frame_convention(camera, depth);
    for (auto [d, i] : {std::pair{true, true}, std::pair{false, true}, std::pair{true, false}}) {
      const ExternalFrame f = gl.render(camera, {.depth_buffer = depth, .depth = d, .ids = i});
      report(checker.check_frame(camera, f, conv), name + " " + testing::gl_depth_buffer_name(depth) + (d ? " d" : "") + (i ? " i" : ""));
    }
    const ExternalFrame ff = gl.render(float_matrix(camera), camera.width, camera.height, {.depth_buffer = depth});
    report(checker.check_frame(camera, ff, conv), name + " FLOATMVP " + testing::gl_depth_buffer_name(depth));
    FrameConvention wrong = conv;
    *wrong.far *= 1.01;
    report(checker.check_frame(camera, gl.render(camera, {.depth_buffer = depth, .ids = false}), wrong), name + " FAR+1% " + testing::gl_depth_buffer_name(depth));
  }
  Camera shifted = camera;
  Pinhole k = pinhole_of(camera, PixelCenters::Half);
  k.pixel_centers = PixelCenters::Integer;  // the classic half-pixel mistake
  shifted.pinhole = k;
  report(checker.check_frame(camera, gl.render(shifted, {.depth = false}), testing::gl_frame_convention(camera, GlDepthBuffer::Fixed24)), name + " HALFPIXEL ids");
  report(checker.check_frame(camera, gl.render(shifted, {.ids = false}), testing::gl_frame_convention(camera, GlDepthBuffer::Fixed24)), name + " HALFPIXEL depth");
}

TEST(Explore, Default) {
  Renderer renderer{load_scene(testing::data_dir() / "default" / "scene.json")};
  const Scene& scene = renderer.scene();
  Checker checker{renderer};
  testing::OsmesaFrameRenderer gl(scene);
  std::printf("%s\n", gl.renderer_name().c_str());
  run(checker, gl, scene.camera("", 320, 240), "default");
  for (const char* n : {"top", "grazing", "near_cut", "inside_sphere"}) run(checker, gl, scene.camera(n, 320, 240), n);
  int k = 0;
  for (const Camera& c : check::sphere_views(scene.bounds, 4, 320, 240)) run(checker, gl, c, "sphere" + std::to_string(k++));
}

TEST(Explore, Shared) {
  SL_REQUIRE_SHARED_MESHES();
  const auto views = testing::shared_mesh_views(testing::shared_meshes_dir());
  for (const char* file : {"objects/stanford_bunny.ply", "scenes/oa_dm1.ply"}) {
    Renderer renderer{load_scene(testing::shared_meshes_dir() / file)};
    const Scene& scene = renderer.scene();
    Checker checker{renderer};
    testing::OsmesaFrameRenderer gl(scene);
    run(checker, gl, frame_scene(scene, 640, 480), file);
    for (const auto& v : views)
      if (v.file == file) run(checker, gl, resolve_camera(v.spec, scene.bounds, "x", 640, 480), std::string(file) + " " + v.camera_name);
    int k = 0;
    for (const Camera& c : check::sphere_views(scene.bounds, 2, 640, 480)) run(checker, gl, c, std::string(file) + std::to_string(k++));
  }
}
TEST(Explore, Diag) {
  SL_REQUIRE_SHARED_MESHES();
  Renderer renderer{load_scene(testing::shared_meshes_dir() / "scenes/oa_dm1.ply")};
  const Scene& scene = renderer.scene();
  Checker checker{renderer};
  testing::OsmesaFrameRenderer gl(scene);
  const Camera camera = check::sphere_views(scene.bounds, 2, 640, 480)[1];
  std::printf("camera eye %.9g %.9g %.9g target %.9g %.9g %.9g near %.9g far %.9g fov %.9g\n", camera.eye.x, camera.eye.y, camera.eye.z,
              camera.target.x, camera.target.y, camera.target.z, camera.near, camera.far, camera.fov_y_deg);
  const int px = 251, py = 255;
  const std::uint32_t id = 3725;
  const ViewTransform view = make_view_transform(camera);
  for (auto v : scene.triangles[id]) {
    const glm::dvec3 p = scene.vertices[v];
    const ClipPoint c = view.to_clip(p);
    std::printf("  v%u (%.9g, %.9g, %.9g) screen (%.6f, %.6f) depth %.9g\n", v, p.x, p.y, p.z, (c.x / c.w + 1) * 0.5 * view.width,
                (1 - c.y / c.w) * 0.5 * view.height, c.w);
  }
  check::PixelClassifier cl(scene, view, 8, scene.bounds.center());
  cl.use_external_renderer(Checker::snap_tolerance_px(8));
  double g = 0;
  const double d = cl.plane_depth(px, py, id, &g);
  std::printf("plane depth %.9g gradient %.6g /px, snap %.6g px, triangle tolerance %.6g px\n", d, g, cl.snap_tolerance_px(), cl.triangle_tolerance_px(id));
  for (int m = 0; m < 2; ++m) {
    const glm::mat4 mvp = m == 0 ? glm::mat4(testing::gl_clip_from_world(camera)) : float_matrix(camera);
    for (GlDepthBuffer db : {GlDepthBuffer::Fixed24, GlDepthBuffer::Float32}) {
      const FrameConvention conv = testing::gl_frame_convention(camera, db);
      const ExternalFrame f = gl.render(mvp, camera.width, camera.height, {.depth_buffer = db});
      const std::size_t i = std::size_t(py) * camera.width + px;
      const double w = f.depth[i];
      const double n = camera.near, fa = camera.far;
      std::printf("%s %s: id %u window %.10g -> depth %.9g\n", m ? "float" : "double", testing::gl_depth_buffer_name(db), f.id[i], w,
                  n * fa / (fa - w * (fa - n)));
      report(checker.check_frame(camera, f, conv), "  ids+depth");
      ExternalFrame dep = f; dep.id.clear();
      report(checker.check_frame(camera, dep, conv), "  depth only");
    }
  }
  // matrix differences
  const glm::dmat4 a = testing::gl_clip_from_world(camera);
  const glm::mat4 b = float_matrix(camera);
  for (int c = 0; c < 4; ++c) std::printf("  col %d: %.9g %.9g %.9g %.9g | %.9g %.9g %.9g %.9g\n", c, a[c][0], a[c][1], a[c][2], a[c][3], b[c][0], b[c][1], b[c][2], b[c][3]);
}
// Largest (|frame - plane| - precision) / (gradient * snap) over pixels whose id is the reference's
double depth_margin(const Scene& scene, const Camera& camera, const ExternalFrame& f, const FrameConvention& conv, int* wx, int* wy, double* wg) {
  const ViewTransform view = make_view_transform(camera);
  check::PixelClassifier cl(scene, view, 8, scene.bounds.center());
  cl.use_external_renderer(Checker::snap_tolerance_px(8));
  check::StoredDepth sd(conv, view, "x");
  double worst = -1e9;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      const std::size_t i = std::size_t(y) * f.width + x;
      if (f.id[i] == kNoHit) continue;
      const auto r = sd.read(f.depth[i], x, y);
      double g = 0;
      const double plane = cl.plane_depth(x, y, f.id[i], &g);
      if (!std::isfinite(plane) || !(g > 0)) continue;
      const double m = (std::abs(r.depth - plane) - r.tolerance) / (g * cl.snap_tolerance_px());
      if (m > worst) { worst = m; *wx = x; *wy = y; *wg = g; }
    }
  return worst;
}
void margins(const Scene& scene, testing::OsmesaFrameRenderer& gl, const Camera& camera, const std::string& name) {
  for (int m = 0; m < 2; ++m)
    for (GlDepthBuffer db : {GlDepthBuffer::Fixed24, GlDepthBuffer::Float32}) {
      const glm::mat4 mvp = m == 0 ? glm::mat4(testing::gl_clip_from_world(camera)) : float_matrix(camera);
      const ExternalFrame f = gl.render(mvp, camera.width, camera.height, {.depth_buffer = db});
      int x = -1, y = -1; double g = 0;
      const double w = depth_margin(scene, camera, f, testing::gl_frame_convention(camera, db), &x, &y, &g);
      std::printf("MARGIN %s %s %s: %.3f at (%d, %d) id %u gradient %.3g\n", name.c_str(), m ? "float" : "double", testing::gl_depth_buffer_name(db), w, x, y,
                  f.id[std::size_t(y) * f.width + x], g);
    }
}
TEST(Explore, Margins) {
  {
    Renderer renderer{load_scene(testing::data_dir() / "default" / "scene.json")};
    const Scene& scene = renderer.scene();
    testing::OsmesaFrameRenderer gl(scene);
    margins(scene, gl, scene.camera("", 320, 240), "default");
    for (const char* n : {"top", "grazing", "near_cut", "inside_sphere"}) margins(scene, gl, scene.camera(n, 320, 240), n);
    int k = 0;
    for (const Camera& c : check::sphere_views(scene.bounds, 4, 320, 240)) margins(scene, gl, c, "sphere" + std::to_string(k++));
  }
  const auto views = testing::shared_mesh_views(testing::shared_meshes_dir());
  for (const char* file : {"objects/stanford_bunny.ply", "scenes/oa_dm1.ply", "scenes/oa_dm4.ply", "scenes/q3_20kdm2.ply", "cad/occt_video_part.ply"}) {
    Renderer renderer{load_scene(testing::shared_meshes_dir() / file)};
    const Scene& scene = renderer.scene();
    testing::OsmesaFrameRenderer gl(scene);
    margins(scene, gl, frame_scene(scene, 640, 480), file);
    for (const auto& v : views)
      if (v.file == file) margins(scene, gl, resolve_camera(v.spec, scene.bounds, "x", 640, 480), std::string(file) + " " + v.camera_name);
    int k = 0;
    for (const Camera& c : check::sphere_views(scene.bounds, 4, 640, 480)) margins(scene, gl, c, std::string(file) + std::to_string(k++));
  }
}
void diag_pixel(const Scene& scene, Checker& checker, testing::OsmesaFrameRenderer& gl, const Camera& camera, bool float_mvp, GlDepthBuffer db) {
  const glm::mat4 mvp = float_mvp ? float_matrix(camera) : glm::mat4(testing::gl_clip_from_world(camera));
  const ExternalFrame f = gl.render(mvp, camera.width, camera.height, {.depth_buffer = db});
  const FrameConvention conv = testing::gl_frame_convention(camera, db);
  std::printf("camera eye (%.9g, %.9g, %.9g) target (%.9g, %.9g, %.9g) up (%g %g %g) fov %.9g near %.9g far %.9g %dx%d\n", camera.eye.x, camera.eye.y, camera.eye.z,
              camera.target.x, camera.target.y, camera.target.z, camera.up.x, camera.up.y, camera.up.z, camera.fov_y_deg, camera.near, camera.far, camera.width, camera.height);
  const FrameCheck c = checker.check_frame(camera, f, conv);
  report(c, std::string(float_mvp ? "float " : "double ") + testing::gl_depth_buffer_name(db));
  ExternalFrame d = f; d.id.clear();
  report(checker.check_frame(camera, d, conv), "  depth only");
  const ViewTransform view = make_view_transform(camera);
  check::PixelClassifier cl(scene, view, 8, scene.bounds.center());
  cl.use_external_renderer(Checker::snap_tolerance_px(8));
  check::StoredDepth sd(conv, view, "x");
  for (const FramePixel& p : c.listed) {
    if (p.cls != PixelClass::Depth) continue;
    const std::size_t i = std::size_t(p.y) * f.width + p.x;
    const std::uint32_t id = f.id[i];
    glm::dvec2 s[3];
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 v = scene.vertices[scene.triangles[id][k]];
      const ClipPoint cp = view.to_clip(v);
      s[k] = {(cp.x / cp.w + 1) * 0.5 * view.width, (1 - cp.y / cp.w) * 0.5 * view.height};
      std::printf("   v%u (%.9g, %.9g, %.9g) -> screen (%.5f, %.5f) depth %.9g\n", scene.triangles[id][k], v.x, v.y, v.z, s[k].x, s[k].y, cp.w);
    }
    const double area2 = std::abs((s[1].x - s[0].x) * (s[2].y - s[0].y) - (s[2].x - s[0].x) * (s[1].y - s[0].y));
    double longest = 0;
    for (int k = 0; k < 3; ++k) longest = std::max(longest, glm::length(s[(k + 1) % 3] - s[k]));
    double g = 0;
    const double plane = cl.plane_depth(p.x, p.y, id, &g);
    const auto r = sd.read(f.depth[i], p.x, p.y);
    std::printf("   pixel (%d, %d): stored %.10g -> %.9g (precision %.3g); plane %.9g, gradient %.4g/px; screen area %.4g px^2, width %.4g px; "
                "off by %.4g = precision + %.3f x gradient x snap (%.5f px); triangle tolerance %.5f px\n",
                p.x, p.y, f.depth[i], r.depth, r.tolerance, plane, g, 0.5 * area2, area2 / longest, std::abs(r.depth - plane),
                (std::abs(r.depth - plane) - r.tolerance) / (g * cl.snap_tolerance_px()), cl.snap_tolerance_px(), cl.triangle_tolerance_px(id));
  }
}
TEST(Explore, Diag2) {
  SL_REQUIRE_SHARED_MESHES();
  const auto views = testing::shared_mesh_views(testing::shared_meshes_dir());
  {
    Renderer renderer{load_scene(testing::shared_meshes_dir() / "scenes/oa_dm1.ply")};
    Checker checker{renderer};
    testing::OsmesaFrameRenderer gl(renderer.scene());
    const Camera camera = check::sphere_views(renderer.scene().bounds, 4, 640, 480)[3];
    for (bool fm : {false, true}) diag_pixel(renderer.scene(), checker, gl, camera, fm, GlDepthBuffer::Fixed24);
  }
  {
    Renderer renderer{load_scene(testing::shared_meshes_dir() / "scenes/q3_20kdm2.ply")};
    Checker checker{renderer};
    testing::OsmesaFrameRenderer gl(renderer.scene());
    for (const auto& v : views)
      if (v.file == "scenes/q3_20kdm2.ply" && v.camera_name == "inside_spawn") {
        const Camera camera = resolve_camera(v.spec, renderer.scene().bounds, "x", 640, 480);
        for (bool fm : {false, true}) for (GlDepthBuffer db : {GlDepthBuffer::Fixed24, GlDepthBuffer::Float32}) diag_pixel(renderer.scene(), checker, gl, camera, fm, db);
      }
  }
}
}  // namespace
}  // namespace sightline
