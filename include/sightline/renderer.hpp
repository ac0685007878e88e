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
#include <sightline/export.hpp>
#include <sightline/frame.hpp>
#include <sightline/method.hpp>
#include <sightline/options.hpp>
#include <sightline/progress.hpp>
#include <sightline/scene.hpp>
#include <sightline/stats.hpp>

namespace sightline {

class Renderer;

namespace engine {
struct RendererState;  // what a Renderer keeps between calls (private to the library)
const RendererState& state_of(const Renderer& renderer);  // for the library's own layers
}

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

class SL_API Renderer {
 public:
  // Takes the scene (checked: indices in range, finite vertices, consistent mesh ranges; throws
  // Error(InvalidArgument, scene source, ...) otherwise). Nothing expensive happens here: the BVH and the BSP tree
  // are built on first use (or by prepare).
  explicit Renderer(Scene scene, const RendererOptions& options = {});
  explicit Renderer(std::shared_ptr<const Scene> scene, const RendererOptions& options = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  const Scene& scene() const;
  const std::shared_ptr<const Scene>& shared_scene() const;
  const RendererOptions& options() const;

  // The tree of Method::Bsp and exact anti-aliasing. Throws Error(InvalidArgument, "BspTree", ...) when it was not
  // built from this scene (or is empty).
  void set_bsp(BspTree tree);
  bool has_bsp() const;
  // The tree: the one set, else built with options().bsp on first use (progress reports that
  // build; a concurrent caller waits for it).
  BspTree bsp(const Progress& progress = {}) const;

  // Builds what `method` needs before its first frame (BVH, BSP tree, the z-buffer's clusters),
  // so that frames can be timed alone. `progress` reports the BVH build (in thousandths) and the
  // BSP build (fragments placed); returning false stops either (throws Cancelled).
  void prepare(Method method, const Progress& progress = {}) const;
  // The same, then one frame of `method` from `typical_view` with `options`, not returned: the
  // frame's internal buffers are sized and faulted in, the threads started, and the frame's own
  // buffers kept for the next render() that returns a new result. So a program's first frame
  // costs what its later ones do (on these virtual machines a first 1080p frame otherwise costs
  // several steady ones). Throws what prepare and render throw.
  void prepare(Method method, const Camera& typical_view, const RenderOptions& options = {},
               const Progress& progress = {}) const;

  // One frame of `method` from `camera`. Throws Error(InvalidArgument, "camera", ...) for an invalid
  // camera, Error(InvalidArgument, "RenderOptions::<field>", ...) for options out of range,
  // Error(BudgetExceeded, "image", ...) when the
  // frame would exceed the memory budget, and what the BSP build throws for Method::Bsp without a
  // tree.
  RenderResult render(const Camera& camera, Method method, const RenderOptions& options = {}) const;
  // The same frame into `result`, replacing all of it. The z-buffer reuses the frame's buffers, so
  // a loop of frames into one result neither allocates nor first-touches fresh pages (on these
  // virtual machines faulting in a fresh 1080p frame costs more than rendering it). Throws what
  // the other overload throws; `result` is then left valid but unspecified (render into it again).
  void render(const Camera& camera, Method method, const RenderOptions& options, RenderResult& result) const;

  // Frames of `method` from every camera, the views rendered in parallel: each frame is the one
  // render(cameras[i], method, options) gives, bit for bit, at any thread count (options.threads
  // bounds the whole batch). `progress` is called on this thread with the views done of
  // cameras.size(); returning false stops the batch soon after (throws Cancelled). Throws
  // Error(InvalidArgument, "cameras[i]", ...) for the first invalid camera before any frame is
  // rendered, Error(BudgetExceeded, "cameras", ...) when the batch's frames together would exceed
  // the memory budget, and what render throws.
  std::vector<RenderResult> render(std::span<const Camera> cameras, Method method, const RenderOptions& options = {},
                                   const Progress& progress = {}) const;
  // The same into `results`, resized to cameras.size(); the frames' buffers already there are
  // reused (a loop of batches into one vector allocates once).
  void render(std::span<const Camera> cameras, Method method, const RenderOptions& options,
              std::vector<RenderResult>& results, const Progress& progress = {}) const;

  // Anti-aliased colour of the view: exact area sampling (on the BSP tree) or supersampling (the
  // z-buffer for patterns shared by all pixels, the ray caster for per-pixel patterns).
  AntialiasResult antialias(const Camera& camera, const AntiAliasing& aa, const RenderOptions& options = {}) const;

  // The nearest hit of each ray (Embree, watertight; t in scene units along `direction`).
  // Throws Error(InvalidArgument, "Ray", ...) for a non-finite or zero direction, a non-finite
  // origin or t_near > t_far (cast_rays: "rays[i]", the first such ray, before any is cast).
  RayHit cast_ray(const Ray& ray) const;
  // The rays in parallel; `progress` (on this thread) counts rays cast, and returning false stops
  // soon after (throws Cancelled).
  std::vector<RayHit> cast_rays(std::span<const Ray> rays, const Progress& progress = {}) const;
  [[deprecated("use cast_ray")]] RayHit intersect(const Ray& ray) const { return cast_ray(ray); }
  [[deprecated("use cast_rays")]] std::vector<RayHit> intersect(std::span<const Ray> rays) const { return cast_rays(rays); }

 private:
  friend class Checker;  // the check's reference is this renderer's ray caster
  friend const engine::RendererState& engine::state_of(const Renderer& renderer);
  std::unique_ptr<engine::RendererState> state_;
};

}  // namespace sightline
