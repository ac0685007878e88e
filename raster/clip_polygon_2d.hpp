// Sutherland-Hodgman polygon clipping in 2D (Sutherland & Hodgman 1974): against an upright
// rectangle or any convex window, one border at a time, through the half-space core shared with
// the 3D homogeneous clipper (core/clip_half_space.hpp).
//
// Any subject polygon is accepted (concave or self-intersecting). The result is one polygon: where
// the true intersection has several pieces, they come out joined by zero-width bridges along the
// window's border, which add no area and no pixel centre under the top-left rule (the usual
// Sutherland-Hodgman output). Consecutive duplicate vertices are removed; fewer than 3 vertices
// left means nothing is inside.
#pragma once

#include <glm/vec2.hpp>
#include <span>
#include <vector>

#include "raster/clip_line.hpp"

namespace sightline::raster {

// Clips to the closed rectangle; crossings lie exactly on the border they cross.
std::vector<glm::dvec2> clip_polygon_to_rect(std::span<const glm::dvec2> polygon, const ClipRect& window);

// Clips to a convex window given by its vertices in either orientation. Throws
// Error(InvalidArgument, "window", ...) when the window has fewer than 3 vertices, is not convex,
// or has no area.
std::vector<glm::dvec2> clip_polygon_to_convex(std::span<const glm::dvec2> polygon,
                                               std::span<const glm::dvec2> window);

// Twice the signed area (shoelace), positive for counter-clockwise vertices in a y-up frame.
double twice_signed_area(std::span<const glm::dvec2> polygon);

}  // namespace sightline::raster
