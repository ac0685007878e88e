// visible_faces with FaceVisibilityOptions: the sampled mode as before, and the exact mode, which
// sums each view's exact visible areas (bsp/visible_area.hpp) per triangle.
#include <sightline/visibility.hpp>

#include <algorithm>
#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <thread>

#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "bsp/visible_area.hpp"
#include "core/memory_budget.hpp"
#include "engine/renderer_p.hpp"

namespace sightline {
namespace {

// Views computed at once: enough to keep every worker busy while one view's bands finish, few
// enough that the block's sparse results stay small. Results are folded in view order.
std::size_t block_size(int threads) {
  const int workers = threads > 0 ? threads : tbb::this_task_arena::max_concurrency();
  return static_cast<std::size_t>(std::max(2, 2 * workers));
}

FaceVisibility exact_visible_faces(const Renderer& renderer, std::span<const Camera> cameras, const FaceVisibilityOptions& options,
                                   const Progress& progress) {
  engine::validate_render_options(options.render);
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    validate_camera(cameras[i], fmt::format("cameras[{}]", i));
    engine::refuse_distortion(cameras[i], "exact face visibility");
    if (options.solid_angle && cameras[i].orthographic)
      throw Error(ErrorKind::InvalidArgument, fmt::format("cameras[{}]", i),
                  "an orthographic camera's parallel rays span no solid angle: ask for areas only (solid_angle off)");
  }
  const Scene& scene = renderer.scene();
  const std::size_t triangles = scene.triangles.size();
  MemoryLedger kept(options.render.memory_budget_bytes);
  kept.reserve(triangles * (sizeof(std::uint32_t) * 2 + sizeof(double) * 2), "the per-triangle view counts and areas");
  const std::shared_ptr<const bsp::Tree> tree = engine::state_of(renderer).bsp_tree({}, &kept);

  FaceVisibility out;
  out.views = cameras.size();
  out.views_seeing.assign(triangles, 0);
  out.area_sum.assign(triangles, 0.0);
  out.area_max.assign(triangles, 0.0);
  out.area_max_view.assign(triangles, kNoView);
  out.error_bound_px2.assign(cameras.size(), 0.0);
  if (options.per_view) {
    out.per_view.resize(cameras.size());
    out.per_view_area.resize(cameras.size());
    if (options.solid_angle) out.per_view_solid_angle.resize(cameras.size());
  }
  const bsp::VisibleAreaOptions area_options{options.render.cull, options.solid_angle};
  const std::size_t block = block_size(options.render.threads);
  std::vector<bsp::VisibleAreas> results(block);
  const std::thread::id caller = std::this_thread::get_id();
  engine::run_on_threads(options.render.threads, [&] {
    for (std::size_t first = 0; first < cameras.size(); first += block) {
      const std::size_t count = std::min(block, cameras.size() - first);
      tbb::parallel_for(std::size_t{0}, count, [&](std::size_t j) {
        results[j] = bsp::compute_visible_areas(scene, *tree, cameras[first + j], area_options);
      });
      for (std::size_t j = 0; j < count; ++j) {
        const std::size_t v = first + j;
        const bsp::VisibleAreas& r = results[j];
        out.error_bound_px2[v] = r.error_bound_px2;
        for (const bsp::VisibleTriangle& t : r.triangles) {
          ++out.views_seeing[t.triangle];
          out.area_sum[t.triangle] += t.area_px2;
          if (t.area_px2 > out.area_max[t.triangle]) {
            out.area_max[t.triangle] = t.area_px2;
            out.area_max_view[t.triangle] = static_cast<std::uint32_t>(v);
          }
        }
        if (options.per_view) {
          kept.reserve(r.triangles.size() * (sizeof(std::uint32_t) + sizeof(double) * (options.solid_angle ? 2 : 1)),
                       fmt::format("the visible set of view {} of {} (kept until the end)", v + 1, cameras.size()));
          for (const bsp::VisibleTriangle& t : r.triangles) {
            out.per_view[v].push_back(t.triangle);
            out.per_view_area[v].push_back(t.area_px2);
            if (options.solid_angle) out.per_view_solid_angle[v].push_back(t.solid_angle_sr);
          }
        }
      }
      const std::uint64_t done = first + count;
      if (progress && std::this_thread::get_id() == caller && !progress(done, cameras.size())) throw Cancelled("visible_faces");
    }
    return 0;
  });
  return out;
}

}  // namespace

FaceVisibility visible_faces(const Renderer& renderer, std::span<const Camera> cameras, const FaceVisibilityOptions& options,
                             const Progress& progress) {
  if (options.mode == FaceMode::Sampled)
    return visible_faces(renderer, cameras, options.method, options.render, options.per_view, progress);
  return exact_visible_faces(renderer, cameras, options, progress);
}

}  // namespace sightline
