// sightline::Renderer: the scene and what it keeps between views (engine/renderer_p.hpp).
#include <sightline/renderer.hpp>

#include <cmath>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <sightline/error.hpp>

#include "engine/bsp_tree_p.hpp"
#include "engine/renderer_p.hpp"

namespace sightline {


// ---- What the renderer keeps ----

const raycast::RayCaster& Renderer::Impl::ray_caster(MemoryLedger* ledger) const {
  const std::lock_guard lock(caster_mutex);
  if (!caster) caster = std::make_unique<raycast::RayCaster>(*scene, options.ray_cast, ledger);
  return *caster;
}

const raycast::AllHitsCaster& Renderer::Impl::all_hits_caster(MemoryLedger* ledger) const {
  const std::lock_guard lock(all_hits_mutex);
  if (!all_hits) all_hits = std::make_unique<raycast::AllHitsCaster>(*scene, ledger);
  return *all_hits;
}

BspTree Renderer::Impl::bsp_tree(const Progress& progress, MemoryLedger* ledger) const {
  const std::lock_guard lock(bsp_mutex);
  if (bsp.empty()) {
    MemoryLedger own(options.bsp.memory_budget_bytes);
    bsp = BspTreeAccess::build(*scene, options.bsp, progress, ledger ? *ledger : own);
  }
  return bsp;
}

const raster::ClusterSet& Renderer::Impl::clusters() const {
  const std::lock_guard lock(clusters_mutex);
  if (!cluster_set) cluster_set = std::make_unique<raster::ClusterSet>(raster::build_clusters(*scene));
  return *cluster_set;
}

std::unique_ptr<raster::ZBufferRenderer> Renderer::Impl::take_zbuffer() const {
  const std::lock_guard lock(pool_mutex);
  if (pool.empty()) return std::make_unique<raster::ZBufferRenderer>();
  std::unique_ptr<raster::ZBufferRenderer> r = std::move(pool.back());
  pool.pop_back();
  return r;
}

void Renderer::Impl::give_back(std::unique_ptr<raster::ZBufferRenderer> renderer) const {
  const std::lock_guard lock(pool_mutex);
  pool.push_back(std::move(renderer));
}

// ---- Renderer ----

Renderer::Renderer(Scene scene, const RendererOptions& options)
    : Renderer(std::make_shared<const Scene>(std::move(scene)), options) {}

Renderer::Renderer(std::shared_ptr<const Scene> scene, const RendererOptions& options) : impl_(std::make_unique<Impl>()) {
  if (!scene) throw Error("scene", "no scene (a null pointer)");
  validate_scene(*scene);
  impl_->scene = std::move(scene);
  impl_->options = options;
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

const Scene& Renderer::scene() const { return *impl_->scene; }
const std::shared_ptr<const Scene>& Renderer::shared_scene() const { return impl_->scene; }
const RendererOptions& Renderer::options() const { return impl_->options; }

void Renderer::set_bsp(BspTree tree) {
  if (tree.empty()) throw Error("BspTree", "the tree is empty");
  if (!tree.matches(*impl_->scene))
    throw Error("BspTree", "the tree was built from another scene (its scene hash or counts differ)");
  const std::lock_guard lock(impl_->bsp_mutex);
  impl_->bsp = std::move(tree);
}

bool Renderer::has_bsp() const {
  const std::lock_guard lock(impl_->bsp_mutex);
  return !impl_->bsp.empty();
}

BspTree Renderer::bsp(const Progress& progress) const { return impl_->bsp_tree(progress); }

void Renderer::prepare(Method method, const Progress& progress) const {
  if (method == Method::RayCast) (void)impl_->ray_caster();
  if (method == Method::Bsp) (void)impl_->bsp_tree(progress);
  if (method == Method::ZBuffer) (void)impl_->clusters();
}

RenderResult Renderer::render(const Camera& camera, Method method, const RenderOptions& options) const {
  RenderResult result;
  render(camera, method, options, result);
  return result;
}

void Renderer::render(const Camera& camera, Method method, const RenderOptions& options, RenderResult& result) const {
  validate_camera(camera, "camera");
  validate_render_options(options);
  run_on_threads(options.threads, [&] { render_method(*impl_, camera, method, options, result); });
}

AntialiasResult Renderer::antialias(const Camera& camera, const AntiAliasing& aa, const RenderOptions& options) const {
  validate_camera(camera, "camera");
  validate_render_options(options);
  return run_on_threads(options.threads, [&] { return render_antialiased(*impl_, camera, aa, options); });
}

RayHit Renderer::intersect(const Ray& ray) const {
  const glm::dvec3& o = ray.origin;
  const glm::dvec3& d = ray.direction;
  if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.z) || !std::isfinite(d.x) || !std::isfinite(d.y) ||
      !std::isfinite(d.z))
    throw Error("Ray", "origin and direction must be finite");
  if (d == glm::dvec3(0.0)) throw Error("Ray", "the direction is zero");
  if (!(ray.t_near >= 0.0) || !(ray.t_far >= ray.t_near)) throw Error("Ray", "needs 0 <= t_near <= t_far");
  const std::optional<raycast::RayHit> hit = impl_->ray_caster().intersect(o, d, ray.t_near, ray.t_far);
  return hit ? RayHit{hit->id, hit->t} : RayHit{};
}

std::vector<RayHit> Renderer::intersect(std::span<const Ray> rays) const {
  std::vector<RayHit> hits(rays.size());
  (void)impl_->ray_caster();  // built here, once, not inside the parallel loop
  // Each ray on its own: the result does not depend on how the range is split.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), 1024), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) hits[i] = intersect(rays[i]);
  });
  return hits;
}

}  // namespace sightline
