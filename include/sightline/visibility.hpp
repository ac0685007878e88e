// What a set of views sees, per triangle: the reductions behind per-face visibility and sampled
// potentially-visible sets. A triangle is seen by a view when it wins at least one pixel centre.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/export.hpp>
#include <sightline/frame.hpp>
#include <sightline/method.hpp>
#include <sightline/options.hpp>
#include <sightline/progress.hpp>

namespace sightline {

class Renderer;

// The ids a frame shows, sorted, each once (kNoHit left out).
SL_API std::vector<std::uint32_t> visible_triangles(const Frame& frame);

// Adds one to counts[id] for every id the frame shows (each id once per frame).
// Precondition: counts has an entry per scene triangle.
SL_API void count_visible_triangles(const Frame& frame, std::span<std::uint32_t> counts);

struct FaceVisibility {
  std::uint64_t views = 0;
  std::vector<std::uint32_t> views_seeing;                // per triangle: how many views see it
  std::vector<std::vector<std::uint32_t>> per_view;       // with per_view: each view's sorted visible ids
};

// Renders every camera with `method` (ids and depth only) and counts, per triangle, the views that
// see it; per_view also keeps each view's visible set, in camera order. Views are rendered several
// at once on options.threads workers (0: all cores); the result does not depend on it. Progress
// counts views finished: called on the calling thread after each view it renders and once at the
// end (Cancelled when it returns false). Throws what Renderer::render throws.
SL_API FaceVisibility visible_faces(const Renderer& renderer, std::span<const Camera> cameras, Method method = Method::ZBuffer,
                             const RenderOptions& options = {}, bool per_view = false, const Progress& progress = {});

}  // namespace sightline
