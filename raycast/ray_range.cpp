#include "raycast/ray_range_p.hpp"

#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <sightline/error.hpp>

namespace sightline::raycast {
namespace {

bool in_range(const glm::dvec3& v) {
  // Written so that NaN fails: !(|x| <= limit).
  return std::abs(v.x) <= kLargestRayComponent && std::abs(v.y) <= kLargestRayComponent &&
         std::abs(v.z) <= kLargestRayComponent;
}

}  // namespace

void require_ray_in_range(const glm::dvec3& origin, const glm::dvec3& direction) {
  if (in_range(origin) && in_range(direction)) return;
  throw Error(ErrorKind::InvalidArgument, "ray",
              fmt::format("origin ({:g}, {:g}, {:g}) relative to the scene's centre and direction ({:g}, {:g}, {:g}) must be finite "
                          "and at most {:g} a component for the ray caster (Embree, float32)",
                          origin.x, origin.y, origin.z, direction.x, direction.y, direction.z, kLargestRayComponent));
}

void require_view_in_range(const ViewTransform& view, const PixelRayTable& rays, const glm::dvec3& local_origin) {
  const int corners[4][2] = {{0, 0}, {view.width - 1, 0}, {0, view.height - 1}, {view.width - 1, view.height - 1}};
  for (const auto& [x, y] : corners) {
    const glm::dvec3 origin = (view.orthographic ? view.pixel_ray_origin(x, y) : view.eye) - local_origin;
    const glm::dvec3 direction = rays(x, y);
    if (in_range(origin) && in_range(direction)) continue;
    throw Error(ErrorKind::InvalidArgument, "camera",
                fmt::format("the ray caster (Embree, float32) takes ray origins (relative to the scene's centre) and "
                            "directions of at most {:g} a component; pixel ({}, {})'s ray starts at ({:g}, {:g}, {:g}) "
                            "with direction ({:g}, {:g}, {:g}): place the eye nearer the scene, the principal point nearer "
                            "the image, or make an orthographic image smaller",
                            kLargestRayComponent, x, y, origin.x, origin.y, origin.z, direction.x, direction.y, direction.z));
  }
}

}  // namespace sightline::raycast
