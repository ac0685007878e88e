// Topology and defect report of one mesh (see MeshReport): used to decide back-face culling.
#pragma once

#include <glm/vec3.hpp>
#include <span>

#include <sightline/scene.hpp>

namespace sightline {

// Analyses triangles indexing `positions` (world space; indices are local to this mesh).
// Edges are unordered pairs of vertex indices; triangles with a repeated index count as
// degenerate and take no part in the edge analysis. Fills every field except format, vertices,
// polygons and max_polygon_degree.
MeshReport analyze_mesh(std::span<const glm::dvec3> positions, std::span<const Triangle> triangles);

}  // namespace sightline
