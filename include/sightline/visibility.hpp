// What a set of views sees, per triangle: the reductions behind per-face visibility and
// potentially-visible sets. Sampled: a triangle is seen by a view when it wins at least one pixel
// centre. Exact: when any part of it is visible through the image rectangle, however small (the
// BSP tree's fragments clipped front to back against what is still uncovered, the same order and
// clipping as exact area sampling), with the area of that part.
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

inline constexpr std::uint32_t kNoView = 0xFFFFFFFFu;

struct FaceVisibility {
  std::uint64_t views = 0;
  std::vector<std::uint32_t> views_seeing;                // per triangle: how many views see it
  std::vector<std::vector<std::uint32_t>> per_view;       // with per_view: each view's sorted visible ids

  // Exact mode only (empty when sampled). Areas are on the image plane in pixels^2, solid angles
  // in steradians from the eye (with FaceVisibilityOptions::solid_angle; else zero).
  std::vector<std::vector<double>> per_view_area;         // with per_view: the area of each id of per_view[v]
  std::vector<std::vector<double>> per_view_solid_angle;  // with per_view and solid_angle: likewise
  std::vector<double> area_sum;                           // per triangle: its visible area summed over the views
  std::vector<double> area_max;                           // per triangle: its largest visible area in one view
  std::vector<std::uint32_t> area_max_view;               // ... and that view (the first of equals; kNoView: none)
  // Per view: the bound B on the error of that view's areas (bsp exact visible area: the double
  // clipping, the rounded fragment corners, the dropped slivers). A triangle whose true visible
  // area exceeds it is always in the view's set; one listed with area at most B may be rounding.
  std::vector<double> error_bound_px2;
};

enum class FaceMode : std::uint8_t {
  Sampled,  // wins a pixel centre of `method`'s frame
  Exact,    // has visible area (the BSP tree; `method` is not used)
};

struct FaceVisibilityOptions {
  FaceMode mode = FaceMode::Sampled;
  Method method = Method::ZBuffer;  // the sampled mode's renderer
  RenderOptions render;             // threads, culling and the memory budget
  bool per_view = false;            // keep each view's set (and, exact, its areas)
  bool solid_angle = false;         // exact: each part's solid angle too (about two atan2 per pixel part); not with an orthographic camera
};

// Renders every camera with `method` (ids and depth only) and counts, per triangle, the views that
// see it; per_view also keeps each view's visible set, in camera order. Views are rendered several
// at once on options.threads workers (0: all cores); the result does not depend on it. Progress
// counts views finished: called on the calling thread after each view it renders and once at the
// end (Cancelled when it returns false). Throws what Renderer::render throws.
SL_API FaceVisibility visible_faces(const Renderer& renderer, std::span<const Camera> cameras, Method method = Method::ZBuffer,
                             const RenderOptions& options = {}, bool per_view = false, const Progress& progress = {});

// Either mode. Exact uses the renderer's BSP tree (the one set, or built on first use) and views a
// few at a time on options.render.threads workers; sums are folded in view order, so every result
// is the same at any thread count. Throws what the sampled mode throws, Error(InvalidArgument,
// "camera", ...) for a camera with lens distortion in exact mode, and what the BSP build throws.
SL_API FaceVisibility visible_faces(const Renderer& renderer, std::span<const Camera> cameras,
                                    const FaceVisibilityOptions& options, const Progress& progress = {});

}  // namespace sightline
