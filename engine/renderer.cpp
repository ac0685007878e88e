// sightline::Renderer: the scene and what it keeps between views (engine/renderer_p.hpp).
#include <sightline/renderer.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <sightline/error.hpp>
#include <sightline/memory.hpp>

#include "core/memory_budget.hpp"
#include "engine/bsp_tree_p.hpp"
#include "engine/progress_runner_p.hpp"
#include "engine/renderer_p.hpp"

namespace sightline {

using engine::RendererState;


// ---- What the renderer keeps ----

const raycast::RayCaster& RendererState::ray_caster(MemoryLedger* ledger, raycast::BuildMonitor* monitor) const {
  const std::lock_guard lock(caster_mutex);
  if (!caster) caster = std::make_unique<raycast::RayCaster>(*scene, options.ray_cast, ledger, monitor);
  return *caster;
}

const raycast::AllHitsCaster& RendererState::all_hits_caster(MemoryLedger* ledger) const {
  const std::lock_guard lock(all_hits_mutex);
  if (!all_hits) all_hits = std::make_unique<raycast::AllHitsCaster>(*scene, ledger);
  return *all_hits;
}

std::shared_ptr<const bsp::Tree> RendererState::bsp_tree(const Progress& progress, MemoryLedger* ledger) const {
  const std::lock_guard lock(bsp_mutex);
  if (!bsp) {
    MemoryLedger own(options.bsp.memory_budget_bytes);
    bsp = engine::build_bsp_tree(*scene, options.bsp, progress, ledger ? *ledger : own);
  }
  return bsp;
}

const raster::ClusterSet& RendererState::clusters() const {
  const std::lock_guard lock(clusters_mutex);
  if (!cluster_set) cluster_set = std::make_unique<raster::ClusterSet>(raster::build_clusters(*scene));
  return *cluster_set;
}

std::shared_ptr<const raster::DistortedSamples> RendererState::distorted_samples(const Camera& camera, int subpixel_bits) const {
  return lens_samples.find_or_make([&](const raster::DistortedSamples& s) { return s.fit(camera, subpixel_bits); },
                                   [&] { return raster::make_distorted_samples(camera, subpixel_bits); });
}

std::shared_ptr<const check::PlaneSamples> RendererState::plane_samples(const ViewTransform& view) const {
  return check_samples.find_or_make([&](const check::PlaneSamples& s) { return s.fit(view); },
                                    [&] { return check::bin_plane_samples(view); });
}

std::shared_ptr<const raster::PlaneGroups> RendererState::plane_groups() const {
  const std::lock_guard lock(planes_mutex);
  return planes;
}

void RendererState::note_depth_ties(std::uint64_t ties) const {
  // A frame of exact ties costs a few nanoseconds each with the groups and up to ~100 without
  // (a coplanarity test per new pair): past this many, building the groups (a sort of the
  // triangles' rounded planes) pays for itself within a frame or two.
  constexpr std::uint64_t kTiesWorthGroups = 16384;
  // The build holds 16 bytes a triangle while it sorts: past 4M triangles (64 MB, not counted in
  // any memory budget) the ties keep the per-pair path, correct and slower.
  constexpr std::size_t kMostGroupedTriangles = std::size_t{1} << 22;
  if (ties < kTiesWorthGroups || scene->triangles.size() > kMostGroupedTriangles) return;
  const std::lock_guard lock(planes_mutex);
  if (!planes) planes = std::make_shared<const raster::PlaneGroups>(raster::build_plane_groups(*scene));
}

std::unique_ptr<raster::ZBufferRenderer> RendererState::take_zbuffer() const {
  const std::lock_guard lock(pool_mutex);
  if (pool.empty()) return std::make_unique<raster::ZBufferRenderer>();
  std::unique_ptr<raster::ZBufferRenderer> r = std::move(pool.back());
  pool.pop_back();
  return r;
}

void RendererState::give_back(std::unique_ptr<raster::ZBufferRenderer> renderer) const {
  const std::lock_guard lock(pool_mutex);
  pool.push_back(std::move(renderer));
}

std::optional<RenderResult> RendererState::take_spare_result() const {
  const std::lock_guard lock(spare_mutex);
  std::optional<RenderResult> taken = std::move(spare_result);
  spare_result.reset();
  return taken;
}

void RendererState::keep_spare_result(RenderResult result) const {
  const std::lock_guard lock(spare_mutex);
  spare_result = std::move(result);
}

// ---- Renderer ----

Renderer::Renderer(Scene scene, const RendererOptions& options)
    : Renderer(std::make_shared<const Scene>(std::move(scene)), options) {}

Renderer::Renderer(std::shared_ptr<const Scene> scene, const RendererOptions& options) : state_(std::make_unique<RendererState>()) {
  if (!scene) throw Error(ErrorKind::InvalidArgument, "scene", "no scene (a null pointer)");
  validate_scene(*scene);
  state_->scene = std::move(scene);
  state_->options = options;
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;

const RendererState& engine::state_of(const Renderer& renderer) { return *renderer.state_; }
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

const Scene& Renderer::scene() const { return *state_->scene; }
const std::shared_ptr<const Scene>& Renderer::shared_scene() const { return state_->scene; }
const RendererOptions& Renderer::options() const { return state_->options; }

void Renderer::set_bsp(BspTree tree) {
  if (tree.empty()) throw Error(ErrorKind::InvalidArgument, "BspTree", "the tree is empty");
  if (!tree.matches(*state_->scene))
    throw Error(ErrorKind::InvalidArgument, "BspTree",
                "the tree was built from another scene (its scene hash or counts differ)");
  const std::lock_guard lock(state_->bsp_mutex);
  state_->bsp = std::move(tree.tree_);
}

bool Renderer::has_bsp() const {
  const std::lock_guard lock(state_->bsp_mutex);
  return state_->bsp != nullptr;
}

BspTree Renderer::bsp(const Progress& progress) const {
  BspTree tree;
  tree.tree_ = state_->bsp_tree(progress);
  tree.scene_triangles_ = state_->scene->triangles.size();
  tree.scene_vertices_ = state_->scene->vertices.size();
  return tree;
}

void Renderer::prepare(Method method, const Progress& progress) const {
  if (method == Method::RayCast) {
    // Embree reports the share of the build done: progress sees it in thousandths.
    std::atomic<bool> cancel{false};
    raycast::BuildMonitor monitor;
    monitor.cancel = &cancel;
    engine::run_with_progress(
        progress, cancel, "BVH build", [&] { return &state_->ray_caster(nullptr, &monitor); },
        [&] {
          const double share = std::clamp(monitor.fraction.load(std::memory_order_relaxed), 0.0, 1.0);
          return std::pair<std::uint64_t, std::uint64_t>{static_cast<std::uint64_t>(1000.0 * share), 1000};
        });
  }
  if (method == Method::Bsp) (void)state_->bsp_tree(progress);
  if (method == Method::ZBuffer) (void)state_->clusters();
}

void Renderer::prepare(Method method, const Camera& typical_view, const RenderOptions& options,
                       const Progress& progress) const {
  prepare(method, progress);
  RenderResult result;
  render(typical_view, method, options, result);
  state_->keep_spare_result(std::move(result));
}

RenderResult Renderer::render(const Camera& camera, Method method, const RenderOptions& options) const {
  // render() below replaces all of the result, so prepare's spare frame only lends its buffers.
  RenderResult result = state_->take_spare_result().value_or(RenderResult{});
  render(camera, method, options, result);
  return result;
}

void Renderer::render(const Camera& camera, Method method, const RenderOptions& options, RenderResult& result) const {
  validate_camera(camera, "camera");
  engine::validate_render_options(options);
  engine::run_on_threads(options.threads, [&] { engine::render_method(*state_, camera, method, options, result); });
}

std::vector<RenderResult> Renderer::render(std::span<const Camera> cameras, Method method, const RenderOptions& options,
                                           const Progress& progress) const {
  std::vector<RenderResult> results;
  render(cameras, method, options, results, progress);
  return results;
}

void Renderer::render(std::span<const Camera> cameras, Method method, const RenderOptions& options,
                      std::vector<RenderResult>& results, const Progress& progress) const {
  // Check everything before the first frame: a batch fails whole or not at all on its input.
  for (std::size_t i = 0; i < cameras.size(); ++i) validate_camera(cameras[i], fmt::format("cameras[{}]", i));
  engine::validate_render_options(options);
  std::uint64_t batch_bytes = 0;
  for (const Camera& c : cameras) batch_bytes += frame_bytes(c.width, c.height, options.color);
  require_memory(batch_bytes, fmt::format("the frames of a batch of {} views", cameras.size()), options.memory_budget_bytes,
                 "cameras");
  results.resize(cameras.size());

  // Views in parallel, each frame on the same threads (nested loops share them): one view's
  // serial stages overlap another's parallel ones.
  std::atomic<bool> cancel{false};
  std::atomic<std::uint64_t> done{0};
  engine::run_with_progress(
      progress, cancel, "render batch",
      [&] {
        engine::run_on_threads(options.threads, [&] {
          tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cameras.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t i = r.begin(); i < r.end(); ++i) {
              if (cancel.load(std::memory_order_relaxed)) throw Cancelled("render batch");
              engine::render_method(*state_, cameras[i], method, options, results[i]);
              done.fetch_add(1, std::memory_order_relaxed);
            }
          });
        });
        return 0;
      },
      [&] { return std::pair<std::uint64_t, std::uint64_t>{done.load(), cameras.size()}; });
}

AntialiasResult Renderer::antialias(const Camera& camera, const AntiAliasing& aa, const RenderOptions& options) const {
  validate_camera(camera, "camera");
  engine::validate_render_options(options);
  return engine::run_on_threads(options.threads, [&] { return engine::render_antialiased(*state_, camera, aa, options); });
}

namespace {

bool ray_is_valid(const Ray& ray) {
  const glm::dvec3& o = ray.origin;
  const glm::dvec3& d = ray.direction;
  return std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.z) && std::isfinite(d.x) && std::isfinite(d.y) &&
         std::isfinite(d.z) && d != glm::dvec3(0.0) && ray.t_near >= 0.0 && ray.t_far >= ray.t_near;
}

// Throws Error(InvalidArgument, subject, what is wrong) unless ray_is_valid(ray).
void validate_ray(const Ray& ray, const std::string& subject) {
  const glm::dvec3& o = ray.origin;
  const glm::dvec3& d = ray.direction;
  if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.z) || !std::isfinite(d.x) || !std::isfinite(d.y) ||
      !std::isfinite(d.z))
    throw Error(ErrorKind::InvalidArgument, subject, "origin and direction must be finite");
  if (d == glm::dvec3(0.0)) throw Error(ErrorKind::InvalidArgument, subject, "the direction is zero");
  if (!(ray.t_near >= 0.0) || !(ray.t_far >= ray.t_near))
    throw Error(ErrorKind::InvalidArgument, subject, "needs 0 <= t_near <= t_far");
}

RayHit cast_checked(const raycast::RayCaster& caster, const Ray& ray) {
  const std::optional<raycast::RayHit> hit = caster.intersect(ray.origin, ray.direction, ray.t_near, ray.t_far);
  return hit ? RayHit{hit->id, hit->t} : RayHit{};
}

}  // namespace

RayHit Renderer::cast_ray(const Ray& ray) const {
  validate_ray(ray, "Ray");
  return cast_checked(state_->ray_caster(), ray);
}

std::vector<RayHit> Renderer::cast_rays(std::span<const Ray> rays, const Progress& progress) const {
  for (std::size_t i = 0; i < rays.size(); ++i)
    if (!ray_is_valid(rays[i])) validate_ray(rays[i], fmt::format("rays[{}]", i));  // names what is wrong
  const raycast::RayCaster& caster = state_->ray_caster();  // built here, once, not inside the parallel loop
  std::vector<RayHit> hits(rays.size());
  std::atomic<bool> cancel{false};
  std::atomic<std::uint64_t> done{0};
  engine::run_with_progress(
      progress, cancel, "cast_rays",
      [&] {
        // Each ray on its own: the result does not depend on how the range is split.
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), 1024), [&](const tbb::blocked_range<std::size_t>& r) {
          if (cancel.load(std::memory_order_relaxed)) throw Cancelled("cast_rays");
          for (std::size_t i = r.begin(); i < r.end(); ++i) hits[i] = cast_checked(caster, rays[i]);
          done.fetch_add(r.size(), std::memory_order_relaxed);
        });
        return 0;
      },
      [&] { return std::pair<std::uint64_t, std::uint64_t>{done.load(), rays.size()}; });
  return hits;
}

}  // namespace sightline
