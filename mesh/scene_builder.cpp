#include "mesh/scene_builder.hpp"

#include <cmath>
#include <fmt/format.h>

#include <sightline/error.hpp>
#include "mesh/mesh_file.hpp"
#include "mesh/mesh_report.hpp"
#include "mesh/scene_faces_p.hpp"
#include "mesh/scene_limits.hpp"
#include "mesh/transform_check.hpp"

namespace sightline {

std::uint32_t append_mesh(Scene& scene, const std::vector<glm::dvec3>& vertices, const std::vector<Triangle>& triangles,
                          const std::string& name, glm::vec3 color, float opacity) {
  if (scene.triangles.size() + triangles.size() > kMaxTrianglesPerScene)
    throw Error(ErrorKind::InvalidArgument, name,
                fmt::format("more than {} triangles in the scene", kMaxTrianglesPerScene));
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::uint32_t v : triangles[t])
      if (v >= vertices.size())
        throw Error(ErrorKind::InvalidArgument, name,
                    fmt::format("triangle {} uses vertex {} (mesh has {})", t, v, vertices.size()));
  SceneMesh mesh;
  mesh.name = name;
  mesh.color = color;
  mesh.opacity = opacity;
  mesh.first_vertex = static_cast<std::uint32_t>(scene.vertices.size());
  mesh.vertex_count = static_cast<std::uint32_t>(vertices.size());
  mesh.first_triangle = static_cast<std::uint32_t>(scene.triangles.size());
  mesh.triangle_count = static_cast<std::uint32_t>(triangles.size());
  mesh.report = analyze_mesh(vertices, triangles);
  mesh.report.format = "generated";
  mesh.report.vertices = vertices.size();
  mesh.report.polygons = mesh.report.triangles = triangles.size();
  mesh.report.max_polygon_degree = triangles.empty() ? 0 : 3;
  for (const Triangle& t : triangles)
    for (std::uint32_t v : t) mesh.bounds.extend(vertices[v]);
  const auto mesh_index = static_cast<std::uint32_t>(scene.meshes.size());
  for (const Triangle& t : triangles) {
    scene.triangles.push_back({t[0] + mesh.first_vertex, t[1] + mesh.first_vertex, t[2] + mesh.first_vertex});
    scene.triangle_mesh.push_back(mesh_index);
  }
  append_face_ids(scene, triangles.size());
  scene.vertices.insert(scene.vertices.end(), vertices.begin(), vertices.end());
  scene.bounds.extend(mesh.bounds);
  scene.meshes.push_back(std::move(mesh));
  return scene.meshes.back().first_triangle;
}

std::uint32_t append_box(Scene& scene, glm::dvec3 lo, glm::dvec3 hi, const std::string& name, glm::vec3 color) {
  std::vector<glm::dvec3> v;
  for (int i = 0; i < 8; ++i) v.push_back({(i & 4) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 1) ? hi.z : lo.z});
  static constexpr std::uint32_t kQuads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  std::vector<Triangle> t;
  for (const auto& q : kQuads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return append_mesh(scene, v, t, name, color);
}

void add_mesh(Scene& scene, const MeshArrays& mesh) {
  const std::string& subject = mesh.name;
  // Check everything before the scene changes.
  const glm::dmat4& m = mesh.transform;
  if (const std::optional<std::string> problem = transform_problem(m))
    throw Error(ErrorKind::InvalidArgument, subject, *problem);
  for (int i = 0; i < 3; ++i)
    if (!(mesh.color[i] >= 0.0f && mesh.color[i] <= 1.0f))
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("colour component {} is {}, outside [0, 1]", i, mesh.color[i]));
  if (!(mesh.opacity >= 0.0f && mesh.opacity <= 1.0f))
    throw Error(ErrorKind::InvalidArgument, subject, fmt::format("opacity is {}, outside [0, 1]", mesh.opacity));
  if (scene.vertices.size() + mesh.vertices.size() >= kNoHit)
    throw Error(ErrorKind::InvalidArgument, subject, "the scene would have 2^32 or more vertices");
  std::vector<glm::dvec3> world(mesh.vertices.size());
  for (std::size_t v = 0; v < world.size(); ++v) {
    const glm::dvec3& p = mesh.vertices[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("vertex {} has a non-finite coordinate ({}, {}, {})", v, p.x, p.y, p.z));
    world[v] = glm::dvec3(m * glm::dvec4(p, 1.0));
    if (!std::isfinite(world[v].x) || !std::isfinite(world[v].y) || !std::isfinite(world[v].z))
      throw Error(ErrorKind::InvalidArgument, subject, fmt::format("vertex {} is not finite after the transform", v));
    check_coordinate_range(world[v], v, subject, ErrorKind::InvalidArgument, " after the transform");
  }
  // append_mesh checks the indices and the triangle count before it appends anything.
  const std::vector<Triangle> triangles(mesh.triangles.begin(), mesh.triangles.end());
  append_mesh(scene, world, triangles, mesh.name, mesh.color, mesh.opacity);
  scene.meshes.back().transform = mesh.transform;
}

Scene scene_from_meshes(std::span<const MeshArrays> meshes, const std::string& name) {
  Scene scene;
  scene.source = name;
  for (const MeshArrays& mesh : meshes) add_mesh(scene, mesh);
  if (scene.triangles.empty()) throw Error(ErrorKind::InvalidArgument, name, "the scene has no triangles");
  check_scene_precision(scene, name, ErrorKind::InvalidArgument);
  return scene;
}

}  // namespace sightline
