// A static scene: every input triangle in world space, in scene order, with its mesh.
//
// Primitive id = index into Scene::triangles: meshes in scene order, triangles in file order,
// polygons fanned in order (v0 v1 v2, v0 v2 v3, ...). Every input face keeps its id, including
// degenerate ones (they simply never win a pixel). kNoHit is never a valid id.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <utility>
#include <vector>

#include "mesh/bounds.hpp"
#include "mesh/camera.hpp"

namespace sightline {

inline constexpr std::uint32_t kNoHit = 0xFFFFFFFFu;

using Triangle = std::array<std::uint32_t, 3>;  // indices into Scene::vertices

// What was found in one mesh file; reported, never silently repaired.
struct MeshReport {
  std::string format;                       // "obj", "off", "ply-ascii", "ply-binary-le", "stl-binary", ...
  std::size_t vertices = 0;                 // as stored (STL: after merging exactly equal positions)
  std::size_t faces = 0;                    // polygons in the file
  std::size_t triangles = 0;                // after fanning: sum of (degree - 2)
  std::size_t max_face_degree = 0;
  std::size_t degenerate_triangles = 0;     // repeated vertex index, or exactly zero area
  std::size_t duplicate_triangles = 0;      // same vertex-index set as an earlier triangle
  std::size_t boundary_edges = 0;           // edges with one incident triangle
  std::size_t nonmanifold_edges = 0;        // edges with more than two incident triangles
  std::size_t inconsistent_edges = 0;       // two-triangle edges traversed in the same direction
  std::size_t unreferenced_vertices = 0;
  bool closed = false;                      // every edge has exactly two incident triangles
  bool consistently_oriented = false;       // every two-triangle edge is traversed both ways
  double signed_volume = 0.0;               // world space; > 0: faces point outward
};

struct SceneMesh {
  std::string name;
  std::filesystem::path file;
  glm::dmat4 transform{1.0};                // object to world
  glm::vec3 color{0.8f, 0.8f, 0.8f};        // linear RGB in [0, 1]
  float opacity = 1.0f;                     // 1 = opaque
  std::uint32_t first_vertex = 0, vertex_count = 0;
  std::uint32_t first_triangle = 0, triangle_count = 0;
  Bounds bounds;                            // world space
  MeshReport report;
};

struct NamedCamera {
  std::string name;
  CameraSpec spec;
};

struct Scene {
  std::filesystem::path source;                  // the scene JSON or bare mesh file
  std::vector<glm::dvec3> vertices;              // world space
  std::vector<Triangle> triangles;               // index == primitive id
  std::vector<std::uint32_t> triangle_mesh;      // mesh index of each triangle
  std::vector<SceneMesh> meshes;
  std::vector<NamedCamera> cameras;              // in file order; the first is the default
  std::vector<std::string> notes;                // "<file>: <what was ignored or skipped>" (glTF input)
  Bounds bounds;                                 // of all referenced vertices

  std::size_t triangle_count() const { return triangles.size(); }
  const SceneMesh& mesh_of(std::uint32_t primitive_id) const { return meshes[triangle_mesh[primitive_id]]; }
};

}  // namespace sightline
