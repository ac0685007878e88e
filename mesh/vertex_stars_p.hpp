// Which vertices have a star that is certainly embedded: the triangles around the vertex meet
// each other only at the vertices and edges they share. Lets the self-intersection test
// (mesh/self_intersection.cpp) skip the exact test of every pair that shares such a vertex, which
// on a mesh is nearly every pair whose boxes meet.
//
// The certificate: seen along one coordinate axis (exact orientations of the input doubles), every
// triangle of the star keeps one orientation, and their angles at the vertex go round it exactly
// once (counted at one direction, half-open). The projection is then one-to-one on the star, so
// two of its triangles can only meet where their shadows do: at what they share.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include <sightline/scene.hpp>

namespace sightline {

// Per vertex of `positions`: 1 when its star is certified as above, 0 when not (no triangles, a
// repeated index, a fold seen edge-on from every axis tried, an open or pinched star, or a star
// that winds round more than once). Conservative: 0 says nothing. In parallel.
std::vector<std::uint8_t> certified_vertex_stars(std::span<const glm::dvec3> positions, std::span<const Triangle> triangles);

}  // namespace sightline
