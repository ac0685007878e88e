#include "mesh/scene_limits.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include <sightline/error.hpp>

namespace sightline {

void check_coordinate_range(const glm::dvec3& p, std::size_t vertex, const std::string& subject, ErrorKind kind,
                            const char* where) {
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(p[i]) <= kMaxCoordinate))
      throw Error(kind, subject,
                  fmt::format("vertex {} has the coordinate {:g}{}, beyond the supported range of +-{:g}", vertex, p[i],
                              where, kMaxCoordinate));
}

void check_scene_precision(const Scene& scene, const std::string& subject, ErrorKind kind) {
  if (scene.bounds.empty()) throw Error(kind, subject, "the scene has no vertices in use");
  const double extent = scene.bounds.diagonal();
  const double offset = std::max({std::abs(scene.bounds.min.x), std::abs(scene.bounds.min.y), std::abs(scene.bounds.min.z),
                                  std::abs(scene.bounds.max.x), std::abs(scene.bounds.max.y), std::abs(scene.bounds.max.z)});
  if (!std::isfinite(extent) || !std::isfinite(offset))
    throw Error(kind, subject,
                fmt::format("the scene's coordinates reach {:g}, beyond the supported range of +-{:g}", offset,
                            kMaxCoordinate));
  if (!(extent > 0.0)) throw Error(kind, subject, "all vertices are at one point: the scene has no extent to render");
  if (offset > kMaxOffsetToExtent * extent)
    throw Error(kind, subject,
                fmt::format("the scene lies {:.3g} units from the origin but is only {:.3g} across; beyond {:.3g} "
                            "times its size doubles cannot resolve it (move it towards the origin)",
                            offset, extent, kMaxOffsetToExtent));
}

}  // namespace sightline
