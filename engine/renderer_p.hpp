// What a Renderer keeps between calls (sightline/renderer.hpp), shared with the Checker: the
// scene, the ray casters and the BSP tree built on first use, and a pool of fast z-buffers whose
// buffers are reused from frame to frame.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <sightline/renderer.hpp>

#include "check/plane_samples.hpp"
#include "core/recent_values.hpp"
#include "raster/clusters.hpp"
#include "raster/irregular_zbuffer.hpp"
#include "raster/plane_groups.hpp"
#include "raster/zbuffer_renderer.hpp"
#include "raycast/all_hits.hpp"
#include "raycast/ray_caster.hpp"

namespace sightline::bsp {
struct Tree;
}

namespace sightline::engine {

struct RendererState {
  std::shared_ptr<const Scene> scene;
  RendererOptions options;

  // The Embree BVH for primary rays, built on first use (counted in `ledger` then, when given;
  // reporting to `monitor` and stopped by its cancel flag, when given).
  const raycast::RayCaster& ray_caster(MemoryLedger* ledger = nullptr, raycast::BuildMonitor* monitor = nullptr) const;
  // The all-hits caster (the transparency reference of the check), built on first use.
  const raycast::AllHitsCaster& all_hits_caster(MemoryLedger* ledger = nullptr) const;
  // The BSP tree set, or built with options.bsp on first use (counted in `ledger` then).
  std::shared_ptr<const bsp::Tree> bsp_tree(const Progress& progress, MemoryLedger* ledger = nullptr) const;

  // The scene's clusters for the fast z-buffer, built on first use.
  const raster::ClusterSet& clusters() const;

  // The scene's plane groups for the z-buffer's depth ties (raster/plane_groups.hpp): null until
  // a frame has met many ties, then built once (note_depth_ties), so that scenes without
  // coplanar overlaps never pay for them.
  std::shared_ptr<const raster::PlaneGroups> plane_groups() const;
  void note_depth_ties(std::uint64_t ties) const;

  // The z-buffer's samples of a distorted lens (raster/irregular_zbuffer.hpp), kept for the last
  // four lenses rendered: the views of one calibrated camera (or of a rig's) compute them once.
  std::shared_ptr<const raster::DistortedSamples> distorted_samples(const Camera& camera, int subpixel_bits) const;

  // The check's samples of a distorted lens on the pinhole plane (check/plane_samples.hpp), kept
  // like the z-buffer's; `view` has its lens attached.
  std::shared_ptr<const check::PlaneSamples> plane_samples(const ViewTransform& view) const;

  // A fast z-buffer for one frame, taken from the pool (or made) and given back afterwards.
  std::unique_ptr<raster::ZBufferRenderer> take_zbuffer() const;
  void give_back(std::unique_ptr<raster::ZBufferRenderer> renderer) const;

  mutable std::mutex caster_mutex, all_hits_mutex, bsp_mutex, pool_mutex, clusters_mutex, planes_mutex;
  mutable std::unique_ptr<raycast::RayCaster> caster;
  mutable std::unique_ptr<raycast::AllHitsCaster> all_hits;
  mutable std::shared_ptr<const bsp::Tree> bsp;
  mutable std::unique_ptr<raster::ClusterSet> cluster_set;
  mutable std::shared_ptr<const raster::PlaneGroups> planes;
  mutable std::vector<std::unique_ptr<raster::ZBufferRenderer>> pool;
  RecentValues<raster::DistortedSamples> lens_samples{4};  // a stereo pair, a rig
  RecentValues<check::PlaneSamples> check_samples{4};

  // The frame of prepare's typical view, handed to the next render() that returns a new result
  // (its buffers are already faulted in). Empty otherwise.
  std::optional<RenderResult> take_spare_result() const;
  void keep_spare_result(RenderResult result) const;
  mutable std::mutex spare_mutex;
  mutable std::optional<RenderResult> spare_result;
};

// Throws Error(InvalidArgument, "camera", ...) naming `what` (a method, anti-aliasing, the check)
// when the camera has a lens distortion, which only the ray caster renders.
void refuse_distortion(const Camera& camera, const std::string& what);

// The renderers behind Renderer::render and Renderer::antialias (engine/render_methods.cpp).
// Renders into `result`, whose frame buffers are reused where the method allows (the z-buffer).
void render_method(const RendererState& impl, const Camera& camera, Method method, const RenderOptions& options,
                   RenderResult& result);
AntialiasResult render_antialiased(const RendererState& impl, const Camera& camera, const AntiAliasing& aa,
                                   const RenderOptions& options);

// Throws Error(InvalidArgument, "RenderOptions::<field>", ...) for a field out of range.
void validate_render_options(const RenderOptions& options);

// Runs f on `threads` worker threads (0: all), so the library's thread count is an option and not
// process state.
template <class F>
auto run_on_threads(int threads, F&& f);

}  // namespace sightline::engine

#include <fmt/format.h>
#include <tbb/task_arena.h>

#include <sightline/error.hpp>

template <class F>
auto sightline::engine::run_on_threads(int threads, F&& f) {
  if (threads > kMaxThreads)  // every entry point validates first; this keeps an arena of millions from being made
    throw Error(ErrorKind::InvalidArgument, "RenderOptions::threads",
                fmt::format("must be 0..{} (0: all cores), got {}", kMaxThreads, threads));
  if (threads <= 0) return f();
  tbb::task_arena arena(threads);
  return arena.execute(std::forward<F>(f));
}
