// The input of the object-space visible-surface methods (depth sort, and anything else that
// orders polygons in world space): every primitive that can be seen, as a convex world-space
// polygon clipped to the near plane, with its supporting plane given by the original triangle.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include <sightline/scene.hpp>
#include "raster/primitive_setup.hpp"
#include <sightline/stats.hpp>

namespace sightline::raster {

// A plane a polygon was cut by (given by the three vertices of the triangle that owns it), and
// the side (+1: where its normal points, -1: the other) the polygon lies on.
struct Cut {
  std::uint32_t plane_owner = kNoHit;
  std::array<glm::dvec3, 3> plane;
  int side = 0;
};

struct ViewPolygon {
  std::uint32_t id = kNoHit;
  std::array<glm::dvec3, 3> plane;  // the original triangle: its exact supporting plane
  std::vector<glm::dvec3> vertices;  // convex, counter-clockwise like the triangle, depth >= near
  std::vector<Cut> cuts;             // empty unless the polygon is a piece of a split triangle
};

// Polygons of every primitive that survives culling and outcode rejection, in primitive-id order.
std::vector<ViewPolygon> make_view_polygons(const Scene& scene, const PreparedView& prepared, ViewPolygonStats& stats);

// Paints a polygon with NO depth test: every pixel it covers gets its id and its 1/w (reversed
// depth, see raster/triangle_setup.hpp). The pixels are those of its original triangle as the
// z-buffer rasterizes it (same snapping, same fill rule), kept when the pixel ray meets the
// triangle on the polygon's side of each of its cuts. That side test is the sign of one affine
// function of the pixel per cut, evaluated identically for both pieces of a split, so the pieces
// of a triangle partition its pixels exactly: splitting never opens a crack, whatever rounding
// did to the pieces' vertices.
void paint_view_polygon(const Scene& scene, const ViewPolygon& polygon, const PreparedView& prepared,
                        std::vector<float>& inv_w, std::vector<std::uint32_t>& ids, PrimitiveStats& stats);

}  // namespace sightline::raster
