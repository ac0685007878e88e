// Warnock's area subdivision ("A hidden surface algorithm for computer generated halftone
// pictures", 1969), on the z-buffer's snapped triangles and pixel-centre samples.
//
// Each triangle is classified against a rectangle of pixels by its edge functions at the four
// corner samples (exact integers): surrounding (covers every sample), disjoint (one edge rejects
// all four corners), or intersecting/contained. An area is decided when it is empty, when it
// holds one triangle, or when a surrounding triangle is in front of every other triangle's plane
// over the whole area (compared at the corners, where affine depths take their extremes, with a
// safe margin); otherwise it is split in four, down to single pixels, where the pixel centre
// decides. The result equals the z-buffer's bit for bit.
#pragma once

#include <cstdint>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/frame.hpp>
#include "raster/primitive_setup.hpp"
#include "raster/surface_options.hpp"

namespace sightline::raster {

struct WarnockStats {
  PrimitiveStats primitives;
  std::uint64_t areas = 0;            // areas examined
  std::uint64_t empty = 0;            // decided: nothing there
  std::uint64_t single = 0;           // decided: one triangle, rasterized in the area
  std::uint64_t surrounder = 0;       // decided: a surrounding triangle in front of all others
  std::uint64_t pixels = 0;           // subdivided down to one pixel
  std::uint64_t classified = 0;       // triangle-area classifications
  int max_level = 0;
  double setup_ms = 0.0, subdivide_ms = 0.0, resolve_ms = 0.0;
};

Frame render_warnock(const Scene& scene, const Camera& camera, const SurfaceOptions& options,
                     WarnockStats* stats = nullptr);

}  // namespace sightline::raster
