// The wireframe overlay of `sightline render --wireframe`: the visible edges of the triangles in a
// rendered frame, drawn over its colour.
//
// For every triangle that won at least one pixel, each edge is clipped against the near plane in
// homogeneous clip space (raster/clip_homogeneous.hpp), projected to pixel coordinates, clipped to
// the viewport with Cohen-Sutherland (raster/clip_line.hpp), and walked with the midpoint line
// (raster/line_midpoint.hpp). A line pixel is coloured only where the frame's id is that triangle,
// so hidden parts of edges never show and every edge is seen exactly where its triangle is.
#pragma once

#include <cstdint>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/frame.hpp>

namespace sightline::raster {

// The overlay colour, linear RGB (sRGB about (12, 12, 16)).
inline const glm::vec3 kWireframeColor{0.003676507324047436f, 0.003676507324047436f, 0.005181516702338386f};

struct WireframeStats {
  std::uint64_t triangles = 0;      // triangles that won at least one pixel
  std::uint64_t edges = 0;          // their edges, three each
  std::uint64_t near_clipped = 0;   // edges cut by the near plane
  std::uint64_t behind_near = 0;    // edges wholly in front of the near plane
  std::uint64_t off_screen = 0;     // edges the viewport clip rejected
  std::uint64_t line_pixels = 0;    // pixels the lines walked
  std::uint64_t pixels = 0;         // line pixels recoloured (the visible part; twice where edges meet)
};

// Draws the overlay into frame.color. Precondition: frame was rendered from scene and camera
// (same size; ids are scene primitive ids or kNoHit).
WireframeStats draw_wireframe(const Scene& scene, const Camera& camera, Frame& frame, glm::vec3 color = kWireframeColor);

}  // namespace sightline::raster
