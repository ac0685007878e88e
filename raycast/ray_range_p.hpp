// Embree's range for a ray. Embree checks it with an assertion that aborts the process (Debian's
// build keeps them), not with an error it reports: every component of a ray's origin and
// direction must be finite and at most FLT_LARGE (1.844e18) in magnitude. A camera far from the
// scene (relative to the scene's centre, where the casters put their origin), an image centre
// pushed far off, or a huge orthographic image can pass it; they are refused here first.
#pragma once

#include <glm/vec3.hpp>

#include "core/pixel_ray_table.hpp"
#include "core/view_transform.hpp"

namespace sightline::raycast {

inline constexpr double kLargestRayComponent = 1.8e18;  // under Embree's FLT_LARGE, 1.844e18

// Throws Error(InvalidArgument, "ray", ...) when the ray (origin relative to the caster's local
// origin) is outside Embree's range.
void require_ray_in_range(const glm::dvec3& origin, const glm::dvec3& direction);

// The same for every pixel ray of a view, from its four corners (each pixel's direction, and an
// orthographic view's origin, lies between theirs); throws Error(InvalidArgument, "camera", ...).
void require_view_in_range(const ViewTransform& view, const PixelRayTable& rays, const glm::dvec3& local_origin);

}  // namespace sightline::raycast
