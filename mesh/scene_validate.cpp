// validate_scene: the invariants of a Scene that every layer relies on (sightline/scene.hpp).
#include <cmath>
#include <fmt/format.h>
#include <glm/vector_relational.hpp>

#include <sightline/error.hpp>
#include <sightline/scene.hpp>
#include "mesh/scene_faces_p.hpp"
#include "mesh/scene_limits.hpp"

namespace sightline {
namespace {

// False for NaN bounds too.
bool holds(const Bounds& b, const glm::dvec3& p) {
  return glm::all(glm::greaterThanEqual(p, b.min)) && glm::all(glm::lessThanEqual(p, b.max));
}

}  // namespace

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
    check_coordinate_range(p, v, subject, ErrorKind::InvalidArgument);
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
  // Each mesh's triangles are its range of them, and use its range of vertices: the per-mesh
  // structures (Embree's geometries, the reports) are built from the ranges.
  std::uint64_t ranged = 0;
  for (std::size_t index = 0; index < scene.meshes.size(); ++index) {
    const SceneMesh& m = scene.meshes[index];
    if (std::uint64_t{m.first_triangle} + m.triangle_count > scene.triangles.size() ||
        std::uint64_t{m.first_vertex} + m.vertex_count > scene.vertices.size())
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("mesh '{}' names triangles or vertices beyond the scene's", m.name));
    for (std::uint32_t t = m.first_triangle; t < m.first_triangle + m.triangle_count; ++t) {
      if (scene.triangle_mesh[t] != index)
        throw Error(ErrorKind::InvalidArgument, subject,
                    fmt::format("triangle {} is in mesh '{}''s range but belongs to mesh {}", t, m.name, scene.triangle_mesh[t]));
      for (const std::uint32_t v : scene.triangles[t]) {
        if (v < m.first_vertex || v - m.first_vertex >= m.vertex_count)
          throw Error(ErrorKind::InvalidArgument, subject,
                      fmt::format("triangle {} of mesh '{}' uses vertex {}, outside the mesh's vertices {}..{}", t, m.name, v,
                                  m.first_vertex, std::uint64_t{m.first_vertex} + m.vertex_count));
        if (!holds(m.bounds, scene.vertices[v]))
          throw Error(ErrorKind::InvalidArgument, subject,
                      fmt::format("vertex {} lies outside the bounds of mesh '{}' (SceneMesh::bounds must hold its vertices)", v,
                                  m.name));
      }
    }
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(m.transform[c][r]))
          throw Error(ErrorKind::InvalidArgument, subject, fmt::format("mesh '{}' has a non-finite transform", m.name));
    ranged += m.triangle_count;
    if (!(m.opacity >= 0.0f && m.opacity <= 1.0f))
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("mesh '{}' has opacity {}, outside [0, 1]", m.name, m.opacity));
    for (int c = 0; c < 3; ++c)
      if (!(m.color[c] >= 0.0f && m.color[c] <= 1.0f))
        throw Error(ErrorKind::InvalidArgument, subject,
                    fmt::format("mesh '{}' has the colour component {}, outside [0, 1]", m.name, m.color[c]));
  }
  if (ranged != scene.triangles.size())
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("the meshes' ranges hold {} triangles of the scene's {}", ranged, scene.triangles.size()));
  if (scene.bounds.empty())
    throw Error(ErrorKind::InvalidArgument, subject,
                "the scene's bounds are empty (Scene::bounds must hold its vertices)");
  for (int k = 0; k < 3; ++k)
    if (!(std::abs(scene.bounds.min[k]) <= kMaxCoordinate && std::abs(scene.bounds.max[k]) <= kMaxCoordinate))
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("the scene's bounds reach beyond the supported range of +-{:g}", kMaxCoordinate));
  // Each vertex in use lies in its mesh's bounds (above), and those lie in the scene's.
  for (const SceneMesh& m : scene.meshes)
    if (m.triangle_count > 0 && !(holds(scene.bounds, m.bounds.min) && holds(scene.bounds, m.bounds.max)))
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("mesh '{}' reaches outside the scene's bounds (Scene::bounds must hold its vertices)", m.name));
}

}  // namespace sightline
