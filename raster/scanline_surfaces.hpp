// Scanline visible-surface method (Watkins, "A real time visible surface algorithm", 1970).
//
// An edge table buckets triangles by their first row; per row the active list holds those the
// row crosses, each contributing the exact run of pixel centres it covers (raster/row_span.hpp:
// the z-buffer's fill rule). The run ends are events; sweeping them left to right toggles each
// triangle's in/out flag, so between events the set of covering triangles is fixed. One triangle
// there: it is visible. Several: depths are compared only there, at the segment's two ends (1/w
// is affine along a row); a triangle ahead by a safe margin at both ends is ahead in between,
// else the segment is resolved pixel by pixel. Depth along a run steps the edge functions
// incrementally (coherence). The result equals the z-buffer's bit for bit.
#pragma once

#include <cstdint>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/frame.hpp>
#include "raster/primitive_setup.hpp"
#include "raster/surface_options.hpp"
#include <sightline/stats.hpp>

namespace sightline::raster {

Frame render_scanline(const Scene& scene, const Camera& camera, const SurfaceOptions& options,
                      ScanlineStats* stats = nullptr);

}  // namespace sightline::raster
