// What Embree's float32 arithmetic can take. Two limits, both refused here first:
// - Embree asserts (aborting the process: Debian's build keeps its assertions) that every
//   component of a ray's direction, and of its origin, is finite and at most FLT_LARGE
//   (1.844e18): an image centre pushed far off, or a camera far from the scene, passes it.
// - Its watertight triangle test multiplies a triangle's edge vectors with each other and with
//   the ray origin's offset from the triangle: with edges e and offsets d, about e^2 d, which
//   past FLT_MAX (3.4e38) overflows and the ray misses. A torus scaled by 1e14 drew nothing, and
//   the check counted every covered pixel an error. Kept under 1e37; and the square of the
//   largest triangle's extent (the test's denominator) above 1e-28, float32's smallest normal
//   number being 1.2e-38 (a scene 1e-20 across underflowed into misses).
#pragma once

#include <glm/vec3.hpp>

#include <sightline/scene.hpp>
#include "core/pixel_ray_table.hpp"
#include "core/view_transform.hpp"

namespace sightline::raycast {

inline constexpr double kLargestDirectionComponent = 1.8e18;  // under Embree's FLT_LARGE, 1.844e18
inline constexpr double kLargestProduct = 1e37;               // e^2 d, under FLT_MAX
inline constexpr double kSmallestNormalSize = 1e-28;          // e^2, above FLT_MIN (1e-30 still lost hits)

// A caster's scene as Embree holds it: relative to `origin` (the scene's centre), the largest
// coordinate of a vertex and the largest extent of a triangle along an axis.
struct EmbreeRange {
  glm::dvec3 origin{0.0};
  double reach = 0.0, largest_edge = 0.0;
};

// The scene's range about its centre. Throws Error(InvalidArgument, scene.source, ...) when even
// rays from inside it would overflow (its triangles too large for how far the scene reaches).
EmbreeRange measure_scene_range(const Scene& scene);

// Throws Error(InvalidArgument, "ray", ...) when the ray (origin in world space) is outside
// Embree's range for the scene.
void require_ray_in_range(const EmbreeRange& range, const glm::dvec3& origin, const glm::dvec3& direction);

// The same for every pixel ray of a view, from its four corners (each pixel's direction, and an
// orthographic view's origin, lies between theirs); throws Error(InvalidArgument, "camera", ...).
void require_view_in_range(const EmbreeRange& range, const ViewTransform& view, const PixelRayTable& rays);

}  // namespace sightline::raycast
