// A static scene: every input triangle in world space, in scene order, with its mesh.
//
// Primitive id = index into Scene::triangles: meshes in scene order, triangles in file order,
// polygons fanned in order (v0 v1 v2, v0 v2 v3, ...). Every input face keeps its id, including
// degenerate ones (they simply never win a pixel). kNoHit is never a valid id.
//
// File face id: the faces as the mesh files hold them, meshes in scene order and faces in file
// order. A polygon of degree d is d - 2 consecutive triangles, so a face id names a run of
// primitive ids (Scene::face_of, face_triangles); where every face is a triangle the two agree.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <glm/mat4x4.hpp>
#include <optional>
#include <span>
#include <glm/vec3.hpp>
#include <string>
#include <utility>
#include <vector>

#include <sightline/bounds.hpp>
#include <sightline/camera.hpp>
#include <sightline/export.hpp>

namespace sightline {

inline constexpr std::uint32_t kNoHit = 0xFFFFFFFFu;

using Triangle = std::array<std::uint32_t, 3>;  // indices into Scene::vertices

// Whether a mesh passes through itself: tested, exactly, for closed and consistently oriented
// meshes only, the ones back-face culling needs embedded (mesh/self_intersection.hpp says why).
enum class SelfIntersection : std::uint8_t {
  NotTested,
  None,       // no two triangles meet beyond the vertices and edges they share
  Found,      // two triangles cross, overlap or touch beyond what they share
  Undecided,  // the test would pass its work bound (boxes overlapping in too many places)
};

// "not_tested", "none", "found" or "undecided" (reports, Python).
inline const char* self_intersection_name(SelfIntersection s) {
  switch (s) {
    case SelfIntersection::None: return "none";
    case SelfIntersection::Found: return "found";
    case SelfIntersection::Undecided: return "undecided";
    case SelfIntersection::NotTested: break;
  }
  return "not_tested";
}

// What was found in one mesh file; reported, never silently repaired.
struct MeshReport {
  std::string format;                       // "obj", "off", "ply-ascii", "ply-binary-le", "stl-binary", ...
  std::size_t vertices = 0;                 // as stored (STL: after merging exactly equal positions)
  std::size_t polygons = 0;                 // polygons in the file (faces of any degree)
  std::size_t triangles = 0;                // after fanning: sum of (degree - 2) over the polygons
  std::size_t max_polygon_degree = 0;
  std::size_t degenerate_triangles = 0;     // repeated vertex index, or exactly zero area
  std::size_t duplicate_triangles = 0;      // same vertex-index set as an earlier triangle
  std::size_t boundary_edges = 0;           // edges with one incident triangle
  std::size_t nonmanifold_edges = 0;        // edges with more than two incident triangles
  std::size_t inconsistent_edges = 0;       // two-triangle edges traversed in the same direction
  std::size_t unreferenced_vertices = 0;
  bool closed = false;                      // every edge has exactly two incident triangles
  bool consistently_oriented = false;       // every two-triangle edge is traversed both ways
  double signed_volume = 0.0;               // world space; > 0: faces point outward
  SelfIntersection self_intersection = SelfIntersection::NotTested;
};

struct SceneMesh {
  std::string name;
  std::filesystem::path file;
  glm::dmat4 transform{1.0};                // object to world
  glm::vec3 color{0.8f, 0.8f, 0.8f};        // linear RGB in [0, 1]
  float opacity = 1.0f;                     // 1 = opaque
  std::uint32_t first_vertex = 0, vertex_count = 0;
  std::uint32_t first_triangle = 0, triangle_count = 0;
  // A mesh placed from a glTF file: the node, mesh and primitive it places (-1 otherwise).
  // Triangle k of that primitive (index order; strips and fans as decoded, one triangle per
  // gl_PrimitiveID) is primitive id first_triangle + k.
  int gltf_node = -1, gltf_mesh = -1, gltf_primitive = -1;
  Bounds bounds;                            // world space
  MeshReport report;
};

// A camera as the scene file wrote it: `spec.camera` holds defaults (1024x768, near 0.01, far 100)
// where the file left size or clip planes out. Scene::camera gives it completed.
struct NamedCamera {
  std::string name;
  CameraSpec spec;
};

struct Scene {
  std::filesystem::path source;                  // the scene JSON or bare mesh file
  std::vector<glm::dvec3> vertices;              // world space
  std::vector<Triangle> triangles;               // index == primitive id
  std::vector<std::uint32_t> triangle_mesh;      // mesh index of each triangle
  // The file face of each triangle, non-decreasing from 0 in steps of at most 1; empty when every
  // face is a triangle (then a triangle's face id is its primitive id). Use face_of.
  std::vector<std::uint32_t> triangle_face;
  std::vector<SceneMesh> meshes;
  std::vector<NamedCamera> cameras;              // in file order; the first is the default
  std::vector<std::string> notes;                // "<file>: <what was ignored or skipped>" (glTF input)
  Bounds bounds;                                 // of all referenced vertices

  std::size_t triangle_count() const { return triangles.size(); }
  // The camera called `name`, complete and validated, as scene_camera gives it (below); an empty
  // name is the scene's first camera, or frame_scene's automatic one when the scene has none.
  Camera camera(const std::string& name = "", std::optional<int> width = std::nullopt,
                std::optional<int> height = std::nullopt) const;
  const SceneMesh& mesh_of(std::uint32_t primitive_id) const { return meshes[triangle_mesh[primitive_id]]; }
  // The file face that triangle `primitive_id` comes from.
  std::uint32_t face_of(std::uint32_t primitive_id) const {
    return triangle_face.empty() ? primitive_id : triangle_face[primitive_id];
  }
  // Faces in all the mesh files (the triangle count when every face is a triangle).
  std::size_t face_count() const { return triangle_face.empty() ? triangles.size() : std::size_t{triangle_face.back()} + 1; }
};

// The primitive ids [first, end) of file face `face` (< scene.face_count()).
SL_API std::pair<std::uint32_t, std::uint32_t> face_triangles(const Scene& scene, std::uint32_t face);

// Loads a scene: a scene JSON file, or a bare mesh file (.obj .off .ply .stl: one mesh, identity
// transform). Scene JSON (paths relative to the scene file):
//   {"meshes": [{"file": "torus.obj", "name": "torus",
//                "transform": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]     (4x4, rows as written)
//                          or {"translate": [x,y,z], "rotate_deg": [rx,ry,rz], "scale": s or [sx,sy,sz]},
//                "color": [r,g,b] (0..1), "opacity": 1.0}, ...],
//    "cameras": {"main": {camera JSON}, ...}}
// The composed transform is T * Rz * Ry * Rx * S. Throws Error naming the scene file (or the
// mesh file) and the problem: JSON syntax errors with line and column, wrong types with the JSON
// path of the field, missing mesh files, every reader error (bad syntax, truncation, indices out of
// range, non-finite coordinates), no triangles, coordinates beyond the supported range, and
// Error(file, "needs about N MiB for ...") when the meshes would pass the memory budget (0: the
// default budget). The kinds: FileIo for a file that cannot be read, BudgetExceeded for the budget,
// FileFormat for everything wrong inside a file.
SL_API Scene load_scene(const std::filesystem::path& path, std::uint64_t memory_budget_bytes = 0);

struct SceneLoadOptions {
  std::uint64_t memory_budget_bytes = 0;  // what the meshes may take; 0: the default budget
  // A glTF's buffer files are read only from its own folder (or below it): a URI that leaves it
  // ("../../etc/x.bin", an absolute path, a symlink out) is refused with Error(FileFormat, ...)
  // unless this is set. Scene JSON mesh paths are the scene author's and are not confined.
  bool allow_outside_uris = false;
};
// The same, with every option.
SL_API Scene load_scene(const std::filesystem::path& path, const SceneLoadOptions& options);

// The scene's camera called `name`, completed as the command completes it: the spec's image size
// (1024x768 when it has none) unless width/height are given, and clip planes fitted to the scene
// bounds when the spec has none; then validated. Throws Error(InvalidArgument, source, "no camera '<name>' ...")
// naming the scene's cameras when there is none of that name, and Error(FileFormat, "<source>:
// camera '<name>'", ...) when the completed camera is invalid (InvalidArgument when only the given
// width or height is).
SL_API Camera scene_camera(const Scene& scene, const std::string& name, std::optional<int> width = std::nullopt,
                    std::optional<int> height = std::nullopt);

// A camera that sees the whole scene (the command's automatic camera): it looks at the centre of
// the bounds from the +X +Y +Z octant, +Y up, from where the bounding sphere fits the field of
// view, with clip planes fitted to the bounds. Throws Error(InvalidArgument, source, ...) for an empty scene and
// what validate_camera throws (e.g. a size outside [1, kMaxImageSide]).
SL_API Camera frame_scene(const Scene& scene, int width = 1024, int height = 768, double fov_y_deg = 45.0);

inline Camera Scene::camera(const std::string& name, std::optional<int> width, std::optional<int> height) const {
  if (!name.empty()) return scene_camera(*this, name, width, height);
  if (!cameras.empty()) return scene_camera(*this, cameras.front().name, width, height);
  return frame_scene(*this, width.value_or(1024), height.value_or(768));
}

// One mesh as a program holds it: vertices and triangles (indices into `vertices`), with its
// object-to-world transform and look.
struct MeshArrays {
  std::string name = "mesh";
  std::span<const glm::dvec3> vertices;
  std::span<const Triangle> triangles;
  glm::dmat4 transform{1.0};                 // affine, non-singular
  glm::vec3 color{0.8f, 0.8f, 0.8f};         // linear RGB in [0, 1]
  float opacity = 1.0f;                      // in [0, 1]; 1 = opaque
};

// Appends a mesh to the scene, with global ids continuing the scene's (its first primitive id is
// the scene's triangle count before the call) and the full mesh report. Throws Error(InvalidArgument, mesh name,
// ...) for an index out of range, a non-finite position (before or after the transform), a
// singular or projective transform, a colour or opacity outside [0, 1], or too many triangles; the
// scene is unchanged then.
SL_API void add_mesh(Scene& scene, const MeshArrays& mesh);

// A scene made of meshes held in memory; `name` is its Scene::source, used in messages. Throws
// what add_mesh throws, and Error(InvalidArgument, name, ...) when there is no triangle at all or the geometry lies
// beyond the supported range (as load_scene does).
SL_API Scene scene_from_meshes(std::span<const MeshArrays> meshes, const std::string& name = "arrays");

// Throws Error(InvalidArgument, scene source, ...) unless the scene holds together: at least one triangle, finite
// vertices within +-1e100, indices in range, a mesh for every triangle, each mesh's triangles
// exactly its range of them and using only its range of vertices, colours and opacities in
// [0, 1], finite transforms, and bounds (each mesh's and the scene's) that hold the vertices in
// use. Scenes from load_scene and add_mesh always do; a program that fills a Scene's vectors
// itself gets this check from the Renderer.
SL_API void validate_scene(const Scene& scene);

// The whole scene as bytes (versioned little-endian with a checksum), for other processes and
// pickling; scene_from_bytes(scene_to_bytes(s)) equals s field for field. scene_from_bytes throws
// Error(FileFormat, subject, ...) with "not a Sightline scene", "unsupported format version", "truncated" or
// "corrupted" (a bad checksum, a count that cannot fit, or a scene that fails validate_scene).
SL_API std::vector<std::uint8_t> scene_to_bytes(const Scene& scene);
SL_API Scene scene_from_bytes(std::span<const std::uint8_t> bytes, const std::string& subject = "scene bytes");

}  // namespace sightline
