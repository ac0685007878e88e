#include "raycast/ray_range_p.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <glm/common.hpp>
#include <limits>

#include <sightline/error.hpp>

namespace sightline::raycast {

EmbreeRange measure_scene_range(const Scene& scene) {
  EmbreeRange range;
  if (scene.bounds.empty()) return range;
  range.origin = scene.bounds.center();
  range.reach = std::max(largest_component(scene.bounds.max - range.origin), largest_component(scene.bounds.min - range.origin));
  for (const Triangle& t : scene.triangles) {
    const glm::dvec3 &a = scene.vertices[t[0]], &b = scene.vertices[t[1]], &c = scene.vertices[t[2]];
    range.largest_edge = std::max(range.largest_edge, largest_component(glm::max(a, glm::max(b, c)) - glm::min(a, glm::min(b, c))));
  }
  const double product = range.largest_edge * range.largest_edge * (2.0 * range.reach);
  const double normal_size = range.largest_edge * range.largest_edge;  // the triangle test's denominator
  if (normal_size > 0.0 && normal_size < kSmallestNormalSize)
    throw Error(ErrorKind::InvalidArgument, scene.source.string(),
                fmt::format("the ray caster (Embree, float32) cannot take this scene: its triangles (at most {:g} across, "
                            "reaching {:g} from its centre) are so small that its float products underflow (the "
                            "square of the largest must stay above {:g}); scale it up (the other methods take it as it is)",
                            range.largest_edge, range.reach, kSmallestNormalSize));
  if (product > kLargestProduct)
    throw Error(ErrorKind::InvalidArgument, scene.source.string(),
                fmt::format("the ray caster (Embree, float32) cannot take this scene: a triangle {:g} across in a scene "
                            "reaching {:g} from its centre overflows its float products (their product must stay under "
                            "{:g}); scale it down (the other methods take it as it is)",
                            range.largest_edge, range.reach, kLargestProduct));
  return range;
}

void throw_ray_out_of_range(const glm::dvec3& origin, const glm::dvec3& direction) {
  throw Error(ErrorKind::InvalidArgument, "ray",
              fmt::format("origin ({:g}, {:g}, {:g}) and direction ({:g}, {:g}, {:g}) are out of the ray caster's "
                          "range (Embree, float32): finite, the direction at most {:g} a component, the origin near "
                          "enough to the scene's centre that its float products do not overflow",
                          origin.x, origin.y, origin.z, direction.x, direction.y, direction.z, kLargestDirectionComponent));
}

void require_view_in_range(const EmbreeRange& range, const ViewTransform& view, const PixelRayTable& rays) {
  const int corners[4][2] = {{0, 0}, {view.width - 1, 0}, {0, view.height - 1}, {view.width - 1, view.height - 1}};
  for (const auto& [x, y] : corners) {
    const glm::dvec3 origin = view.orthographic ? view.pixel_ray_origin(x, y) : view.eye;
    const glm::dvec3 direction = rays(x, y);
    if (ray_in_range(range, origin - range.origin, direction)) continue;
    throw Error(ErrorKind::InvalidArgument, "camera",
                fmt::format("pixel ({}, {})'s ray, from ({:g}, {:g}, {:g}) in direction ({:g}, {:g}, {:g}), is out of "
                            "the ray caster's range (Embree, float32: a direction of at most {:g} a component, an origin "
                            "near enough to the scene that its float products do not overflow): place the eye nearer "
                            "the scene, the principal point nearer the image, or make an orthographic image smaller",
                            x, y, origin.x, origin.y, origin.z, direction.x, direction.y, direction.z,
                            kLargestDirectionComponent));
  }
}

}  // namespace sightline::raycast
