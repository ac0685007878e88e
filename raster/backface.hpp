// Back-face culling: which faces of each mesh may be skipped for a given eye point.
//
// Culling is safe only when no visible point of a mesh can be on a face turned away from the
// eye: the mesh is closed and consistently oriented, the eye is outside it and the near plane
// does not cut into it — checked conservatively on its bounding box: the whole box lies beyond
// the near plane, or it is farther from the eye than any point of the near-plane rectangle; or,
// when the vertices' outcodes are at hand, no vertex of the mesh is nearer than the near plane
// (the mesh then lies in the half-space beyond it, which the eye is not in). The last test
// matters for cameras fitted to a mesh, whose near plane sits just short of its box. Then every ray from the eye enters
// the solid before it leaves it, so the first hit is always on a face turned towards the eye. For
// an inward-facing closed mesh (negative signed volume) the faces turned towards the eye are the
// ones wound clockwise, so the culled side flips.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/options.hpp>
#include "core/view_transform.hpp"

namespace sightline::raster {

// Which winding to skip: Back = faces whose counter-clockwise side points away from the eye.
enum class CulledFaces : std::uint8_t { None, Back, Front };

// Per-mesh decision. Auto: as described above; `outcodes` (per scene vertex, raster/
// clip_homogeneous.hpp bits, or empty) adds the vertex test. On: Back for every mesh whose signed
// volume is not negative, Front for the others (the user asserts the eye is outside). Off: None.
std::vector<CulledFaces> decide_culling(const Scene& scene, const Camera& camera, CullMode mode,
                                        std::span<const std::uint8_t> outcodes = {});

// True when decide_culling's answer may depend on `outcodes` (some solid mesh's box cannot tell);
// otherwise it is the same with or without them.
bool culling_needs_outcodes(const Scene& scene, const Camera& camera, CullMode mode);

// Facing of world triangle (p0, p1, p2) from `eye`: > 0 when its counter-clockwise side faces the
// eye, < 0 when it faces away, 0 edge-on.
double facing(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& eye);
// The same from a view: from its eye, or for an orthographic view towards -forward (every ray
// runs along forward, so a face turned to the viewer has dot(normal, -forward) > 0).
double facing(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const ViewTransform& view);

// True when a triangle with facing f is skipped under decision d (edge-on triangles are skipped
// whenever culling is on: they cover no area).
inline bool is_culled(CulledFaces d, double f) {
  return (d == CulledFaces::Back && f <= 0.0) || (d == CulledFaces::Front && f >= 0.0);
}

}  // namespace sightline::raster
