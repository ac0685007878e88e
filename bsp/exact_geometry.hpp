// Exact geometric decisions on double-precision input (CGAL's exact rationals behind a small
// interface, so only bsp/*.cpp pays CGAL's compile time).
//
// Every input double is taken as the exact rational it represents: vertices, and the camera's
// eye, basis vectors and projection scales as ViewTransform holds them. The ray through pixel
// (x, y) is eye + t * d with d = forward + right * ndc_x / scale_x + up * ndc_y / scale_y, exactly.
#pragma once

#include <glm/vec3.hpp>

#include "raster/view_transform.hpp"

namespace sightline::bsp {

// Sign (-1, 0, +1) of det[b - a, c - a, d - a]: > 0 when d lies on the side of plane (a, b, c)
// that its normal (b - a) x (c - a) points to.
int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

// Sign of det[b - a, c - a] in 2D.
int orient2d(double ax, double ay, double bx, double by, double cx, double cy);

// True when the centre of pixel (x, y) lies within `tolerance_px` (screen pixels, Euclidean) of
// the projection of the part of segment ab with near <= depth <= far. Decided exactly against
// tolerance_px^2 (which must be a double; its square is taken exactly).
bool pixel_centre_near_segment(const raster::ViewTransform& view, int x, int y, const glm::dvec3& a,
                               const glm::dvec3& b, double tolerance_px);

enum class RayCoverage { Inside, OnBoundary, Outside };

// How the ray through the centre of pixel (x, y) meets triangle abc, exactly: Inside when it
// crosses the interior at a depth within [near, far], OnBoundary when it touches an edge or a
// vertex there (or the hit is exactly at near or far), Outside otherwise (including degenerate
// triangles and rays in the triangle's plane).
RayCoverage pixel_ray_coverage(const raster::ViewTransform& view, int x, int y, const glm::dvec3& a,
                               const glm::dvec3& b, const glm::dvec3& c);

}  // namespace sightline::bsp
