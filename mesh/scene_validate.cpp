// validate_scene: the invariants of a Scene that every layer relies on (sightline/scene.hpp).
#include <cmath>
#include <fmt/format.h>

#include <sightline/error.hpp>
#include <sightline/scene.hpp>
#include "mesh/scene_faces_p.hpp"

namespace sightline {

void validate_scene(const Scene& scene) {
  const std::string subject = scene.source.string().empty() ? "scene" : scene.source.string();
  if (scene.triangles.empty()) throw Error(ErrorKind::InvalidArgument, subject, "the scene has no triangles");
  if (scene.triangle_mesh.size() != scene.triangles.size())
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("{} triangles but {} triangle-to-mesh entries", scene.triangles.size(),
                            scene.triangle_mesh.size()));
  if (scene.vertices.size() >= kNoHit || scene.triangles.size() >= kNoHit)
    throw Error(ErrorKind::InvalidArgument, subject, "more than 2^32 - 2 vertices or triangles");
  for (std::size_t v = 0; v < scene.vertices.size(); ++v) {
    const glm::dvec3& p = scene.vertices[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(ErrorKind::InvalidArgument, subject, fmt::format("vertex {} has a non-finite coordinate", v));
  }
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    for (const std::uint32_t v : scene.triangles[t])
      if (v >= scene.vertices.size())
        throw Error(ErrorKind::InvalidArgument, subject,
                    fmt::format("triangle {} uses vertex {} (the scene has {})", t, v, scene.vertices.size()));
    if (scene.triangle_mesh[t] >= scene.meshes.size())
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("triangle {} belongs to mesh {} (the scene has {})", t, scene.triangle_mesh[t],
                              scene.meshes.size()));
  }
  validate_face_ids(scene, subject);
  for (const SceneMesh& m : scene.meshes) {
    if (std::uint64_t{m.first_triangle} + m.triangle_count > scene.triangles.size() ||
        std::uint64_t{m.first_vertex} + m.vertex_count > scene.vertices.size())
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("mesh '{}' names triangles or vertices beyond the scene's", m.name));
    if (!(m.opacity >= 0.0f && m.opacity <= 1.0f))
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("mesh '{}' has opacity {}, outside [0, 1]", m.name, m.opacity));
  }
  if (scene.bounds.empty())
    throw Error(ErrorKind::InvalidArgument, subject,
                "the scene's bounds are empty (Scene::bounds must hold its vertices)");
}

}  // namespace sightline
