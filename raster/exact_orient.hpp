// Exact orientation of four points with double coordinates, for the object-space visible-surface
// methods (depth sort's plane-side and projection-overlap tests).
//
// A floating-point determinant with Shewchuk's a-priori error bound decides almost every call;
// only when |det| is below the bound is it recomputed exactly with GMP rationals. (The BSP builder
// has its own CGAL-based predicates in bsp/; raster/ stays free of CGAL to compile fast.)
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>

namespace sightline::raster {

struct OrientStats {
  std::uint64_t calls = 0;
  std::uint64_t exact_fallbacks = 0;
};

// Sign (-1, 0, +1) of det[b - a, c - a, d - a]: +1 when d is on the side of plane (a, b, c) its
// normal (b - a) x (c - a) points to. Exact for all finite inputs (a non-finite input is an
// InternalError). Counts into stats when given.
int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
             OrientStats* stats = nullptr);

}  // namespace sightline::raster
