// Every shared mesh drawn by Mesa's llvmpipe (OSMesa, as an OpenGL program draws it:
// tests/support/osmesa_frame.hpp) and its frames checked against the certified reference: the
// manifest's cameras, the framing camera and two views from around the mesh, with the 24-bit and
// the float32 depth buffer, ids and depth both. A plain program (the test suite checks a few of
// these frames; this one takes a couple of minutes):
//   build/bench/llvmpipe_check [--width 640 --height 480] [--only SUBSTRING]
// Prints a Markdown table, one row per mesh and view (both buffers' counts summed), and a summary:
// wrong pixels (error, coverage, depth) must be 0; every edge pixel's centre must lie within GL's
// 8-bit snapping tolerance (plus the float32 terms) of an edge of the frame's or the reference's
// triangle, or of where the near plane cuts one. Exit status 1 when a frame has a wrong pixel or an
// edge pixel beyond that tolerance.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>
#include <sightline/scene.hpp>

#include "check/check_views.hpp"
#include "check/pixel_classifier.hpp"
#include "core/view_transform.hpp"
#include "mesh/camera_fit.hpp"
#include "tests/support/osmesa_frame.hpp"
#include "tests/support/shared_meshes.hpp"

namespace {

using namespace sightline;

struct Totals {
  std::uint64_t covered = 0, agree = 0, edge = 0, depth_tie = 0, wrong = 0;
  std::uint64_t beyond_snap = 0;       // edge pixels farther than the snapping tolerance from both triangles' edges
  std::uint64_t beyond_tolerance = 0;  // ... farther than the check's whole tolerance (snapping and float32 terms)
  double widest_edge_px = 0.0;  // the largest distance of an edge pixel's centre from the nearer triangle's edges
};

// From pixel (x, y)'s centre to the nearest edge of triangle `id` clipped to the view's near plane
// (the cut is an edge of what is drawn); +inf for no triangle or one wholly behind the plane.
double clipped_edge_distance_px(const Scene& scene, const ViewTransform& view, int x, int y, std::uint32_t id) {
  if (id == kNoHit) return 1e300;
  std::vector<ClipPoint> polygon;
  for (int k = 0; k < 3; ++k) {
    const ClipPoint a = view.to_clip(scene.vertices[scene.triangles[id][k]]);
    const ClipPoint b = view.to_clip(scene.vertices[scene.triangles[id][(k + 1) % 3]]);
    const double da = a.depth - view.near, db = b.depth - view.near;
    if (da >= 0.0) polygon.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) {
      const double t = da / (da - db);
      polygon.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.w + t * (b.w - a.w), a.depth + t * (b.depth - a.depth)});
    }
  }
  const glm::dvec2 c{x + 0.5, y + 0.5};
  double best = 1e300;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const auto screen = [&](const ClipPoint& p) {
      return glm::dvec2{(p.x / p.w + 1.0) * 0.5 * view.width, (1.0 - p.y / p.w) * 0.5 * view.height};
    };
    const glm::dvec2 a = screen(polygon[k]), ab = screen(polygon[(k + 1) % polygon.size()]) - a;
    const double t = std::clamp(glm::dot(c - a, ab) / std::max(glm::dot(ab, ab), 1e-300), 0.0, 1.0);
    best = std::min(best, glm::length(c - (a + t * ab)));
  }
  return best;
}

// The edge pixels' distances from the frame's and the reference's triangles' edges.
void measure_edges(const Scene& scene, const Camera& camera, const ExternalFrame& frame, const Frame& reference,
                   const FrameCheck& c, double snap_px, Totals& t) {
  const ViewTransform view = make_view_transform(camera);
  // The check's own per-triangle tolerance: snapping plus the float32 terms of the ray caster
  // (about the scene's centre) and of a renderer transforming world coordinates.
  check::PixelClassifier classifier(scene, view, 8, scene.bounds.center());
  classifier.use_external_renderer(snap_px);
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * camera.width + x;
      if (c.classes[i] != PixelClass::Edge) continue;
      const double d = std::min(clipped_edge_distance_px(scene, view, x, y, frame.id[i]),
                                clipped_edge_distance_px(scene, view, x, y, reference.id[i]));
      t.widest_edge_px = std::max(t.widest_edge_px, d);
      const auto tolerance = [&](std::uint32_t id) { return id == kNoHit ? 0.0 : classifier.triangle_tolerance_px(id); };
      if (d > std::max(tolerance(frame.id[i]), tolerance(reference.id[i]))) ++t.beyond_tolerance;
      if (d > snap_px && ++t.beyond_snap <= 3 && std::getenv("LLVMPIPE_CHECK_VERBOSE"))
        std::fprintf(stderr, "edge pixel (%d, %d): frame %u (%.4f px), reference %u (%.4f px)\n", x, y, frame.id[i],
                     clipped_edge_distance_px(scene, view, x, y, frame.id[i]), reference.id[i],
                     clipped_edge_distance_px(scene, view, x, y, reference.id[i]));
    }
}

}  // namespace

int main(int argc, char** argv) {
  int width = 640, height = 480;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--width" && i + 1 < argc) width = std::stoi(argv[++i]);
    else if (a == "--height" && i + 1 < argc) height = std::stoi(argv[++i]);
    else if (a == "--only" && i + 1 < argc) only = argv[++i];
    else {
      std::fprintf(stderr, "usage: llvmpipe_check [--width W] [--height H] [--only SUBSTRING]\n");
      return 2;
    }
  }
  const std::filesystem::path meshes = std::filesystem::path(SIGHTLINE_SOURCE_DIR) / ".." / "shared" / "meshes";
  if (!std::filesystem::exists(meshes / "manifest.json")) {
    std::fprintf(stderr, "llvmpipe_check: %s not found\n", (meshes / "manifest.json").string().c_str());
    return 2;
  }
  const std::vector<testing::SharedMeshView> views = testing::shared_mesh_views(meshes);
  std::vector<std::string> files;
  for (const testing::SharedMeshView& v : views)
    if (std::find(files.begin(), files.end(), v.file) == files.end() && v.file.find(only) != std::string::npos) files.push_back(v.file);

  const double snap_px = Checker::snap_tolerance_px(8);
  std::printf("| mesh | triangles | view | covered px | agree | edge | depth_tie | wrong | widest edge px |\n");
  std::printf("|---|---:|---|---:|---:|---:|---:|---:|---:|\n");
  Totals all;
  std::size_t frames = 0;
  std::string gl_name;
  for (const std::string& file : files) {
    try {
      const Renderer renderer(load_scene(meshes / file));
      const Scene& scene = renderer.scene();
      const Checker checker(renderer);
      testing::OsmesaFrameRenderer gl(scene);
      gl_name = gl.renderer_name();
      std::vector<std::pair<std::string, Camera>> cameras;
      for (const testing::SharedMeshView& v : views)
        if (v.file == file) cameras.emplace_back(v.camera_name, resolve_camera(v.spec, scene.bounds, file, width, height));
      cameras.emplace_back("framed", frame_scene(scene, width, height));
      const std::vector<Camera> around = check::sphere_views(scene.bounds, 2, width, height);
      for (std::size_t k = 0; k < around.size(); ++k) cameras.emplace_back("around " + std::to_string(k), around[k]);
      for (const auto& [name, camera] : cameras) {
        Totals t;
        for (const testing::GlDepthBuffer buffer : {testing::GlDepthBuffer::Fixed24, testing::GlDepthBuffer::Float32}) {
          const ExternalFrame frame = gl.render(camera, {.depth_buffer = buffer});
          Frame reference;
          const FrameCheck c = checker.check_frame(camera, frame, testing::gl_frame_convention(camera, buffer), file, 4, &reference);
          t.covered += static_cast<std::uint64_t>(std::count_if(frame.id.begin(), frame.id.end(), [](std::uint32_t id) { return id != kNoHit; }));
          t.agree += c.count(PixelClass::Agree);
          t.edge += c.count(PixelClass::Edge);
          t.depth_tie += c.count(PixelClass::DepthTie);
          t.wrong += c.wrong_pixels();
          measure_edges(scene, camera, frame, reference, c, snap_px, t);
          for (const FramePixel& p : c.listed)
            std::fprintf(stderr, "%s %s %s: (%d, %d) %s: %s\n", file.c_str(), name.c_str(), testing::gl_depth_buffer_name(buffer), p.x, p.y,
                         pixel_class_name(p.cls), p.reason.c_str());
          ++frames;
        }
        std::printf("| %s | %zu | %s | %llu | %llu | %llu | %llu | %llu | %.4f |\n", file.c_str(), scene.triangles.size(), name.c_str(),
                    (unsigned long long)t.covered, (unsigned long long)t.agree, (unsigned long long)t.edge,
                    (unsigned long long)t.depth_tie, (unsigned long long)t.wrong, t.widest_edge_px);
        std::fflush(stdout);
        all.covered += t.covered, all.agree += t.agree, all.edge += t.edge, all.depth_tie += t.depth_tie, all.wrong += t.wrong;
        all.beyond_snap += t.beyond_snap;
        all.beyond_tolerance += t.beyond_tolerance;
        all.widest_edge_px = std::max(all.widest_edge_px, t.widest_edge_px);
      }
    } catch (const std::exception& e) {
      std::printf("| %s | | refused: %s | | | | | | |\n", file.c_str(), e.what());
    }
  }
  std::printf("\n%s, %dx%d: %zu frames of %zu meshes, %llu covered pixels: %llu agree, %llu edge, %llu depth_tie, %llu wrong; "
              "widest edge pixel %.4f px from an edge (8-bit snapping tolerance %.4f px), %llu beyond snapping alone, %llu beyond "
              "snapping and the float32 terms\n",
              gl_name.c_str(), width, height, frames, files.size(), (unsigned long long)all.covered, (unsigned long long)all.agree,
              (unsigned long long)all.edge, (unsigned long long)all.depth_tie, (unsigned long long)all.wrong, all.widest_edge_px, snap_px,
              (unsigned long long)all.beyond_snap, (unsigned long long)all.beyond_tolerance);
  return all.wrong == 0 && all.beyond_tolerance == 0 ? 0 : 1;
}
