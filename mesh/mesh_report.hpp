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

// A solid: closed, consistently oriented, with a volume whose sign survives rounding. Only a
// solid may be culled, and only one whose self_intersection is None (raster/backface.cpp).
inline bool is_solid(const MeshReport& r) { return r.closed && r.consistently_oriented && r.signed_volume != 0.0; }

}  // namespace sightline
