#include <sightline/visibility.hpp>

#include <algorithm>

#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "core/invariant.hpp"
#include "core/memory_budget.hpp"

#include <fmt/format.h>

namespace sightline {

std::vector<std::uint32_t> visible_triangles(const Frame& frame) {
  std::vector<std::uint32_t> ids;
  std::uint32_t last = kNoHit;
  for (const std::uint32_t id : frame.id)
    if (id != kNoHit && id != last) ids.push_back(last = id);  // runs of one id are common: skip them here
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

void count_visible_triangles(const Frame& frame, std::span<std::uint32_t> counts) {
  for (const std::uint32_t id : visible_triangles(frame)) {
    SL_CHECK(id < counts.size());
    ++counts[id];
  }
}

FaceVisibility visible_faces(const Renderer& renderer, std::span<const Camera> cameras, Method method,
                             const RenderOptions& options, bool per_view, const Progress& progress) {
  RenderOptions ids_only = options;
  ids_only.color = false;
  FaceVisibility out;
  MemoryLedger kept(options.memory_budget_bytes);
  kept.reserve(renderer.scene().triangles.size() * sizeof(std::uint32_t), "the per-triangle view counts");
  out.views_seeing.assign(renderer.scene().triangles.size(), 0);
  for (const Camera& camera : cameras) {
    const RenderResult r = renderer.render(camera, method, ids_only);
    std::vector<std::uint32_t> seen = visible_triangles(r.frame);
    if (per_view)
      kept.reserve(seen.size() * sizeof(std::uint32_t) + sizeof(seen),
                   fmt::format("the visible set of view {} of {} (kept until the end)", out.views + 1, cameras.size()));
    for (const std::uint32_t id : seen) ++out.views_seeing[id];
    if (per_view) out.per_view.push_back(std::move(seen));
    ++out.views;
    if (progress && !progress(out.views, cameras.size())) throw Cancelled("visible_faces");
  }
  return out;
}

}  // namespace sightline
