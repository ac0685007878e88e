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

namespace sightline::raster {

struct ScanlineStats {
  PrimitiveStats primitives;
  std::uint64_t runs = 0;               // (triangle, row) pairs with covered pixels
  std::uint64_t segments = 0;           // spans between events with at least one triangle
  std::uint64_t overlap_segments = 0;   // ... with more than one
  std::uint64_t coherent_segments = 0;  // overlaps decided by their two ends
  std::uint64_t pixel_compares = 0;     // pixels resolved one by one
  double setup_ms = 0.0, scan_ms = 0.0, resolve_ms = 0.0;
};

Frame render_scanline(const Scene& scene, const Camera& camera, const SurfaceOptions& options,
                      ScanlineStats* stats = nullptr);

}  // namespace sightline::raster
