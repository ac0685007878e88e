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
#include <sightline/stats.hpp>

namespace sightline::raster {

Frame render_warnock(const Scene& scene, const Camera& camera, const SurfaceOptions& options,
                     WarnockStats* stats = nullptr);

}  // namespace sightline::raster
