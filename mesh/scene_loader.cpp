// load_scene: a scene JSON (meshes with transforms, colours, opacities, and named cameras) or a
// bare mesh file, flattened into one world-space triangle list with global primitive ids.
#include <sightline/scene.hpp>
#include "core/memory_budget.hpp"
#include "mesh/scene_limits.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "mesh/camera_fields_p.hpp"
#include <sightline/error.hpp>
#include "mesh/json_read_p.hpp"
#include "mesh/mesh_file.hpp"
#include "mesh/mesh_report.hpp"
#include "mesh/read_file_p.hpp"
#include "mesh/transform_check.hpp"
#include "mesh/read_gltf.hpp"
#include "mesh/scene_faces_p.hpp"

namespace sightline {
namespace {

// A mesh entry of the scene file, checked, before its mesh is read.
struct MeshEntry {
  std::string name;
  std::filesystem::path file;  // resolved against the scene file's directory
  glm::dmat4 transform{1.0};
  glm::vec3 color{0.8f, 0.8f, 0.8f};
  float opacity = 1.0f;
  bool color_given = false, opacity_given = false;  // a glTF file's materials apply otherwise
};

// "transform": [[4 numbers] x 4] (rows as written). Only affine matrices: a projective last row
// would need a per-vertex divide and can flip triangles.
glm::dmat4 parse_matrix(const JsonField& field) {
  if (field.size() != 4) field.fail(fmt::format("expected 4 rows of 4 numbers, got {} rows", field.size()));
  glm::dmat4 m(1.0);
  for (std::size_t r = 0; r < 4; ++r) {
    const JsonField row = field.at(r);
    row.expect_array();
    if (row.size() != 4) row.fail(fmt::format("expected 4 numbers, got {}", row.size()));
    for (std::size_t c = 0; c < 4; ++c)
      m[static_cast<int>(c)][static_cast<int>(r)] = row.at(c).number();  // glm: m[column][row]
  }
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
    field.fail("the last row must be [0, 0, 0, 1] (only affine transforms are supported)");
  return m;
}

// "transform": {"translate": [x,y,z], "rotate_deg": [rx,ry,rz], "scale": s or [sx,sy,sz]},
// composed as T * Rz * Ry * Rx * S.
glm::dmat4 parse_trs(const JsonField& field) {
  field.expect_object({"translate", "rotate_deg", "scale"});
  glm::dvec3 translate(0.0), rotate_deg(0.0), scale(1.0);
  if (field.has("translate")) translate = field["translate"].vec3();
  if (field.has("rotate_deg")) rotate_deg = field["rotate_deg"].vec3();
  if (field.has("scale")) {
    const JsonField s = field["scale"];
    scale = s.json().is_number() ? glm::dvec3(s.number()) : s.vec3();
  }
  const glm::dmat4 identity(1.0);
  const glm::dmat4 t = glm::translate(identity, translate);
  const glm::dmat4 rz = glm::rotate(identity, glm::radians(rotate_deg.z), glm::dvec3(0, 0, 1));
  const glm::dmat4 ry = glm::rotate(identity, glm::radians(rotate_deg.y), glm::dvec3(0, 1, 0));
  const glm::dmat4 rx = glm::rotate(identity, glm::radians(rotate_deg.x), glm::dvec3(1, 0, 0));
  return t * rz * ry * rx * glm::scale(identity, scale);
}

glm::dmat4 parse_transform(const JsonField& field) {
  glm::dmat4 m(1.0);
  if (field.json().is_array())
    m = parse_matrix(field);
  else if (field.json().is_object())
    m = parse_trs(field);
  else
    field.fail(fmt::format("expected a 4x4 array of rows or an object with translate, rotate_deg and scale, got {}",
                           field.json().type_name()));
  if (const std::optional<std::string> problem = transform_problem(m)) field.fail(*problem);
  return m;
}

MeshEntry parse_mesh_entry(const JsonField& field, const std::filesystem::path& scene_dir) {
  field.expect_object({"file", "name", "transform", "color", "opacity"});
  MeshEntry entry;
  const std::filesystem::path file = field.required("file").string();
  entry.file = file.is_absolute() ? file : (scene_dir / file).lexically_normal();
  entry.name = field.has("name") ? field["name"].string() : file.stem().string();
  if (field.has("transform")) entry.transform = parse_transform(field["transform"]);
  if (field.has("color")) {
    const JsonField color = field["color"];
    const glm::dvec3 c = color.vec3();
    for (std::size_t i = 0; i < 3; ++i) color.at(i).number_in(0.0, 1.0);
    entry.color = glm::vec3(c);
    entry.color_given = true;
  }
  if (field.has("opacity")) entry.opacity = static_cast<float>(field["opacity"].number_in(0.0, 1.0));
  entry.opacity_given = field.has("opacity");
  return entry;
}

struct SceneFile {
  std::vector<MeshEntry> meshes;
  std::vector<NamedCamera> cameras;
};

// Parses and checks the whole scene JSON before any mesh is read, so a typo costs no loading.
SceneFile parse_scene_json(const std::filesystem::path& path) {
  const std::string subject = path.string();
  const Json json = parse_json_text(read_file_bytes(path), subject);
  const JsonField root(json, "", subject);
  root.expect_object({"meshes", "cameras"});
  SceneFile scene;
  const JsonField meshes = root.required("meshes");
  meshes.expect_array();
  if (meshes.size() == 0) meshes.fail("the scene lists no meshes");
  const std::filesystem::path dir = path.parent_path();
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    scene.meshes.push_back(parse_mesh_entry(meshes.at(i), dir));
    // A missing mesh file (or a folder, or a link loop) is an I/O error, as reading it would report.
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(scene.meshes.back().file, error);
    const std::string entry = fmt::format("{}: mesh file '{}'", meshes.at(i)["file"].path(), json["meshes"][i]["file"].get<std::string>());
    if (error && error != std::errc::no_such_file_or_directory)
      throw Error(ErrorKind::FileIo, subject,
                  fmt::format("{} cannot be opened ({}): {}", entry, scene.meshes.back().file.string(), error.message()));
    if (!std::filesystem::exists(status))
      throw Error(ErrorKind::FileIo, subject, fmt::format("{} not found (looked for {})", entry, scene.meshes.back().file.string()));
    if (std::filesystem::is_directory(status))
      throw Error(ErrorKind::FileIo, subject,
                  fmt::format("{} is a directory, not a mesh file ({})", entry, scene.meshes.back().file.string()));
  }
  if (root.has("cameras")) {
    const JsonField cameras = root["cameras"];
    if (!cameras.json().is_object())
      cameras.fail(fmt::format("expected an object of named cameras, got {}", cameras.json().type_name()));
    for (const auto& [name, value] : cameras.json().items())
      scene.cameras.push_back({name, parse_camera_fields(cameras[name])});
  }
  return scene;
}

// Appends one mesh, transformed to world space, with global vertex and triangle ids.
void append_mesh_data(Scene& scene, const MeshEntry& entry, const MeshData& data, const std::string& scene_subject) {
  const std::vector<Triangle> local = triangulate_faces(data);
  if (scene.triangles.size() + local.size() > kMaxTrianglesPerScene)
    throw Error(ErrorKind::FileFormat, scene_subject,
                fmt::format("the scene has more than {} triangles", kMaxTrianglesPerScene));
  if (scene.vertices.size() + data.positions.size() >= kNoHit)
    throw Error(ErrorKind::FileFormat, scene_subject, "the scene has more than 2^32 - 1 vertices");

  SceneMesh mesh;
  mesh.name = entry.name;
  mesh.file = entry.file;
  mesh.transform = entry.transform;
  mesh.color = entry.color;
  mesh.opacity = entry.opacity;
  mesh.first_vertex = static_cast<std::uint32_t>(scene.vertices.size());
  mesh.vertex_count = static_cast<std::uint32_t>(data.positions.size());
  mesh.first_triangle = static_cast<std::uint32_t>(scene.triangles.size());
  mesh.triangle_count = static_cast<std::uint32_t>(local.size());

  scene.vertices.reserve(scene.vertices.size() + data.positions.size());
  scene.triangles.reserve(scene.triangles.size() + local.size());
  scene.triangle_mesh.reserve(scene.triangle_mesh.size() + local.size());

  // World positions, in double.
  for (std::size_t v = 0; v < data.positions.size(); ++v) {
    const glm::dvec3 p(entry.transform * glm::dvec4(data.positions[v], 1.0));
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(ErrorKind::FileFormat, entry.file.string(),
                  fmt::format("vertex {} is not finite after the mesh's transform", v));
    check_coordinate_range(p, v, entry.file.string(), ErrorKind::FileFormat, " after the mesh's transform");
    scene.vertices.push_back(p);
  }
  const std::span<const glm::dvec3> world(scene.vertices.data() + mesh.first_vertex, mesh.vertex_count);

  // Triangles with global indices; bounds over the vertices they use.
  const auto mesh_index = static_cast<std::uint32_t>(scene.meshes.size());
  for (const Triangle& t : local) {
    scene.triangles.push_back({t[0] + mesh.first_vertex, t[1] + mesh.first_vertex, t[2] + mesh.first_vertex});
    scene.triangle_mesh.push_back(mesh_index);
    for (const std::uint32_t v : t) mesh.bounds.extend(world[v]);
  }
  append_face_ids(scene, local.size(), data.face_starts);

  // Report: file facts plus the analysis of the world-space triangles.
  mesh.report = analyze_mesh(world, local);
  mesh.report.format = data.format;
  mesh.report.vertices = data.positions.size();
  mesh.report.polygons = data.face_count();
  for (std::size_t f = 0; f < data.face_count(); ++f)
    mesh.report.max_polygon_degree =
        std::max<std::size_t>(mesh.report.max_polygon_degree, data.face_starts[f + 1] - data.face_starts[f]);
  scene.bounds.extend(mesh.bounds);
  scene.meshes.push_back(std::move(mesh));
}

// A glTF entry: one mesh per (node instance, primitive), the entry's transform applied on top of
// the node's (with no winding change, as for any entry), its colour and opacity when it sets them.
void append_gltf(Scene& scene, const MeshEntry& entry, const std::string& scene_subject, bool take_cameras,
                 MemoryLedger& ledger, const GltfReadOptions& gltf_options) {
  const GltfScene gltf = read_gltf(entry.file, &ledger, gltf_options);
  std::uint64_t bytes = 0;  // the instances' world-space copies, before any is made
  for (const GltfMesh& m : gltf.meshes) bytes += m.data->positions.size() * 24 + m.data->face_count() * 16;
  ledger.reserve(bytes, "the placed glTF meshes", scene_subject);
  for (const GltfMesh& m : gltf.meshes) {
    MeshEntry part = entry;
    part.name = take_cameras ? m.name : entry.name + "/" + m.name;
    part.transform = entry.transform * m.world;
    if (!entry.color_given) part.color = m.color;
    if (!entry.opacity_given) part.opacity = m.opacity;
    append_mesh_data(scene, part, *m.data, scene_subject);
    SceneMesh& placed = scene.meshes.back();
    placed.gltf_node = m.node, placed.gltf_mesh = m.mesh, placed.gltf_primitive = m.primitive;
  }
  for (const std::string& note : gltf.notes) scene.notes.push_back(entry.file.string() + ": " + note);
  if (take_cameras) scene.cameras = gltf.cameras;
}

void append_mesh(Scene& scene, const MeshEntry& entry, const std::string& scene_subject, MemoryLedger& ledger,
                 const GltfReadOptions& gltf_options) {
  if (is_gltf_path(entry.file)) return append_gltf(scene, entry, scene_subject, false, ledger, gltf_options);
  const MeshData data = read_mesh_file(entry.file);
  // The file's arrays as read, and the scene's world-space copy of them (triangles <= indices).
  ledger.reserve(2 * data.positions.size() * sizeof(glm::dvec3) +
                     data.face_indices.size() * (sizeof(std::uint32_t) + sizeof(Triangle) + sizeof(std::uint32_t)),
                 fmt::format("the {} vertices and {} faces of the mesh", data.positions.size(), data.face_count()),
                 entry.file.string());
  append_mesh_data(scene, entry, data, scene_subject);
}

bool has_json_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".json";
}

}  // namespace

Scene load_scene(const std::filesystem::path& path, std::uint64_t memory_budget_bytes) {
  return load_scene(path, SceneLoadOptions{.memory_budget_bytes = memory_budget_bytes});
}

Scene load_scene(const std::filesystem::path& path, const SceneLoadOptions& options) {
  MemoryLedger ledger(options.memory_budget_bytes);
  const GltfReadOptions gltf_options{.allow_outside_uris = options.allow_outside_uris};
  Scene scene;
  scene.source = path;
  const std::string subject = path.string();
  if (is_gltf_path(path)) {
    // A bare glTF file: its meshes, materials and cameras as they are.
    MeshEntry entry;
    entry.file = path;
    append_gltf(scene, entry, subject, true, ledger, gltf_options);
  } else if (!has_json_extension(path)) {
    // A bare mesh file: one mesh named after the file, identity transform, default look.
    MeshEntry entry;
    entry.name = path.stem().string();
    entry.file = path;
    append_mesh(scene, entry, subject, ledger, gltf_options);
  } else {
    const SceneFile file = parse_scene_json(path);
    scene.cameras = file.cameras;
    for (const MeshEntry& entry : file.meshes) append_mesh(scene, entry, subject, ledger, gltf_options);
  }
  if (scene.triangles.empty()) throw Error(ErrorKind::FileFormat, subject, "the scene has no triangles");
  check_scene_precision(scene, subject, ErrorKind::FileFormat);
  return scene;
}

}  // namespace sightline
