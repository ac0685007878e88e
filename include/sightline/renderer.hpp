// The Renderer: made once per scene, it keeps what many views reuse (the scene's vertex data, the
// Embree BVH, the BSP tree, working buffers) and renders any method from any camera.
//
//   sightline::Renderer renderer(sightline::load_scene("scene.json"));
//   sightline::RenderResult z = renderer.render(camera, sightline::Method::ZBuffer);
//   // z.frame.id, z.frame.depth, z.frame.color: see sightline/frame.hpp
//
// Threads: every const member function may be called from several threads at once on one
// Renderer (the results do not depend on it, nor on RenderOptions::threads). set_bsp, moving and
// destroying must not overlap any other call.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <sightline/bsp.hpp>
#include <sightline/camera.hpp>
#include <sightline/frame.hpp>
#include <sightline/method.hpp>
#include <sightline/options.hpp>
#include <sightline/progress.hpp>
#include <sightline/scene.hpp>
#include <sightline/stats.hpp>

namespace sightline {

struct RendererOptions {
  RayCastOptions ray_cast;  // the ray caster's BVH and rays (Method::RayCast, the check's reference)
  BspBuildOptions bsp;      // a tree built on demand, when none was set with set_bsp
};

struct RenderResult {
  Frame frame;
  RenderStats stats;
  bool composited = false;  // the colour blends translucent meshes back to front (bsp); else all are drawn opaque
  std::vector<std::vector<std::uint32_t>> layers;  // record_layers: per pixel, every primitive drawn, in order
};

struct AntialiasResult {
  LinearImage image;  // linear RGB, filtered
  AntiAliasStats stats;
};

// A ray in world space: origin + t * direction for t in [t_near, t_far].
struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};
  double t_near = 0.0;
  double t_far = std::numeric_limits<double>::infinity();
};

struct RayHit {
  std::uint32_t id = kNoHit;  // primitive id, kNoHit for a miss
  double t = std::numeric_limits<double>::infinity();
};

class Renderer {
 public:
  // Takes the scene (checked: indices in range, finite vertices, consistent mesh ranges; throws
  // Error(scene source, ...) otherwise). Nothing expensive happens here: the BVH and the BSP tree
  // are built on first use (or by prepare).
  explicit Renderer(Scene scene, const RendererOptions& options = {});
  explicit Renderer(std::shared_ptr<const Scene> scene, const RendererOptions& options = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  const Scene& scene() const;
  const std::shared_ptr<const Scene>& shared_scene() const;
  const RendererOptions& options() const;

  // The tree of Method::Bsp and exact anti-aliasing. Throws Error("BspTree", ...) when it was not
  // built from this scene (or is empty).
  void set_bsp(BspTree tree);
  bool has_bsp() const;
  // The tree: the one set, else built with options().bsp on first use (progress reports that
  // build; a concurrent caller waits for it).
  BspTree bsp(const Progress& progress = {}) const;

  // Builds what `method` needs before its first frame (BVH, BSP tree, the z-buffer's clusters),
  // so that frames can be timed alone.
  void prepare(Method method, const Progress& progress = {}) const;

  // One frame of `method` from `camera`. Throws Error("camera", ...) for an invalid camera,
  // Error("RenderOptions::<field>", ...) for options out of range, Error("image", ...) when the
  // frame would exceed the memory budget, and what the BSP build throws for Method::Bsp without a
  // tree.
  RenderResult render(const Camera& camera, Method method, const RenderOptions& options = {}) const;
  // The same frame into `result`, replacing all of it. The z-buffer reuses the frame's buffers, so
  // a loop of frames into one result neither allocates nor first-touches fresh pages (on these
  // virtual machines faulting in a fresh 1080p frame costs more than rendering it). Throws what
  // the other overload throws; `result` is then left valid but unspecified (render into it again).
  void render(const Camera& camera, Method method, const RenderOptions& options, RenderResult& result) const;

  // Anti-aliased colour of the view: exact area sampling (on the BSP tree) or supersampling (the
  // z-buffer for patterns shared by all pixels, the ray caster for per-pixel patterns).
  AntialiasResult antialias(const Camera& camera, const AntiAliasing& aa, const RenderOptions& options = {}) const;

  // The nearest hit of each ray (Embree, watertight; t in scene units along `direction`).
  RayHit intersect(const Ray& ray) const;
  std::vector<RayHit> intersect(std::span<const Ray> rays) const;

  struct Impl;
  // The engine's own layers reach the shared state through this (engine/renderer_p.hpp).
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sightline
