// The BSP fragments of one view on the screen, front to back, and the bands of rows that split the
// work of the exact area methods (bsp/exact_coverage.hpp, bsp/visible_area.hpp) over threads.
//
// Every fragment the traversal visits (bsp/traversal.hpp) that back-face culling keeps is clipped
// to near <= w <= far in homogeneous space and projected with the z-buffer's mapping (pixel
// centres at i + 0.5), giving a convex polygon with positive signed area in pixel coordinates.
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "bsp/bsp_tree.hpp"
#include "raster/backface.hpp"
#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/stats.hpp>

namespace sightline::bsp {

// Rows per band: each band replays the whole fragment order over its rows only.
inline constexpr int kBandRows = 16;

// A fragment on the screen: a convex polygon with positive signed area, its pixel bounds, its
// source triangle and its shade.
struct ScreenPolygon {
  std::uint32_t first = 0, count = 0;
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // inclusive pixel bounds, clamped to the image
  std::uint32_t triangle = 0;          // original primitive id
  glm::dvec3 shade{0.0};
  // How far (in pixels) any edge of the polygon may lie from the exact fragment's edge: the
  // rounded corners and the double clipping and projection (see bsp/visible_area.hpp).
  double edge_error_px = 0.0;
  double image_perimeter_px = 0.0;  // bounds the length of its edges within edge_error_px of the image
};

struct ScreenFragments {
  std::vector<glm::dvec2> points;
  std::vector<ScreenPolygon> polygons;  // front to back
  // The error bound's share (pixels^2) of the fragments left out as flat or outside the image,
  // whose exact polygons may still show within edge_error_px of the image.
  double unlisted_error_px2 = 0.0;
};

// Projects the visible-side fragments of the tree, front to back. Counts fragments, culled and
// clipped ones and the traversal in `stats` (the other fields are left alone).
// Preconditions: validate_camera(camera) passed; attach_scene_planes was called on the tree.
ScreenFragments project_fragments(const Scene& scene, const Tree& tree, const Camera& camera, CullMode cull,
                                  ExactCoverageStats& stats);

// For each band of kBandRows rows, the polygons (indices, front to back) whose rows reach it.
std::vector<std::vector<std::uint32_t>> band_polygon_lists(const ScreenFragments& fragments, int height);

}  // namespace sightline::bsp
