// Whether a mesh's triangles meet anywhere but at the vertices and edges they share, decided
// exactly (core/exact_predicates.hpp).
//
// Why: back-face culling is exact only for an embedded closed surface. Seen from outside, the
// nearest surface along any ray is then where the ray enters the solid, a front face; a surface
// that passes through itself (scans and modelled meshes often do, at a fold or where two parts
// were joined) puts back faces in front, and culling them shows what lies behind.
#pragma once

#include <glm/vec3.hpp>
#include <span>

#include <sightline/scene.hpp>

namespace sightline {

// Triangles indexing `positions`; degenerate ones (a repeated index, or collinear corners) take
// no part. Two triangles sharing vertex indices meet at those by construction; triangles whose
// corners coincide only in position count as meeting there. In parallel; bounded work: when the
// triangles crowd into one place (a fan of needles through one point), the broad phase gives up
// (Undecided) unless a meeting pair was found first (Found). Never NotTested.
SelfIntersection find_self_intersection(std::span<const glm::dvec3> positions, std::span<const Triangle> triangles);

}  // namespace sightline
