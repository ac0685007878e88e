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

#include <algorithm>
#include <cmath>
#include <glm/vec3.hpp>
#include <limits>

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

// The largest |component|, or NaN when any component is NaN (std::max would pass it over).
inline double largest_component(const glm::dvec3& v) {
  if (std::isnan(v.x) || std::isnan(v.y) || std::isnan(v.z)) return std::numeric_limits<double>::quiet_NaN();
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// Whether a ray from `offset` (from the range's origin) is within the range; NaN fails every test.
inline bool ray_in_range(const EmbreeRange& range, const glm::dvec3& offset, const glm::dvec3& direction) {
  const double from_centre = largest_component(offset), reach = std::max(range.reach, from_centre);
  return largest_component(direction) <= kLargestDirectionComponent && from_centre <= kLargestDirectionComponent &&
         range.largest_edge * range.largest_edge * (2.0 * reach) <= kLargestProduct;
}

// Throws Error(InvalidArgument, "ray", ...) naming the ray.
[[noreturn]] void throw_ray_out_of_range(const glm::dvec3& origin, const glm::dvec3& direction);

// Throws Error(InvalidArgument, "ray", ...) when the ray (origin in world space) is outside
// Embree's range for the scene. Inline: every ray a caster traces one by one passes it.
inline void require_ray_in_range(const EmbreeRange& range, const glm::dvec3& origin, const glm::dvec3& direction) {
  if (!ray_in_range(range, origin - range.origin, direction)) throw_ray_out_of_range(origin, direction);
}

// The same for every pixel ray of a view, from its four corners (each pixel's direction, and an
// orthographic view's origin, lies between theirs); throws Error(InvalidArgument, "camera", ...).
void require_view_in_range(const EmbreeRange& range, const ViewTransform& view, const PixelRayTable& rays);

}  // namespace sightline::raycast
