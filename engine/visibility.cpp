#include <sightline/visibility.hpp>

#include <algorithm>
#include <bit>

#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "core/invariant.hpp"

namespace sightline {

std::vector<std::uint32_t> visible_triangles(const Frame& frame) {
  // A bitmap of the ids seen, read back in order: linear in pixels plus ids / 64, where sorting the
  // runs of ids cost a quarter of a 640x480 survey view (1.8 ms against 6.3 ms for the frame).
  std::vector<std::uint64_t> seen;
  std::uint32_t last = kNoHit;
  for (const std::uint32_t id : frame.id) {
    if (id == last || id == kNoHit) continue;  // runs of one id are common: skip them here
    last = id;
    const std::size_t word = id >> 6;
    if (word >= seen.size()) seen.resize(std::max<std::size_t>(word + 1, 2 * seen.size()), 0);
    seen[word] |= std::uint64_t{1} << (id & 63);
  }
  std::vector<std::uint32_t> ids;
  for (std::size_t w = 0; w < seen.size(); ++w)
    for (std::uint64_t bits = seen[w]; bits != 0; bits &= bits - 1)
      ids.push_back(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits))));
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
  out.views_seeing.assign(renderer.scene().triangles.size(), 0);
  for (const Camera& camera : cameras) {
    const RenderResult r = renderer.render(camera, method, ids_only);
    std::vector<std::uint32_t> seen = visible_triangles(r.frame);
    for (const std::uint32_t id : seen) ++out.views_seeing[id];
    if (per_view) out.per_view.push_back(std::move(seen));
    ++out.views;
    if (progress && !progress(out.views, cameras.size())) throw Cancelled("visible_faces");
  }
  return out;
}

}  // namespace sightline
