// read_mesh_file: reads the bytes, picks the reader by extension, and checks what every format
// shares (index range, finite coordinates, face degrees, limits).
#include "mesh/mesh_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>

#include <sightline/error.hpp>
#include "mesh/mesh_readers_p.hpp"
#include "mesh/read_file_p.hpp"
#include "mesh/scene_limits.hpp"

namespace sightline {
namespace {

std::string lowercase_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

const char* first_non_finite_name(const glm::dvec3& p) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(p[i])) return std::isnan(p[i]) ? "nan" : (p[i] > 0 ? "inf" : "-inf");
  return nullptr;
}

}  // namespace

void check_declared_count(std::uint64_t count, std::uint64_t min_bytes_each, std::uint64_t bytes_available,
                          const char* what, const std::string& subject) {
  // Division, not multiplication: count * min_bytes_each may overflow on a lying header.
  if (min_bytes_each > 0 && count > bytes_available / min_bytes_each)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("declares {} {} but only {} bytes of data follow (at least {} per element)", count, what,
                            bytes_available, min_bytes_each));
}

void check_mesh_data(const MeshData& mesh, const std::string& subject) {
  // Counts and limits.
  const std::size_t faces = mesh.face_count();
  if (faces == 0) throw Error(ErrorKind::FileFormat, subject, "mesh has no faces");
  if (mesh.positions.size() >= kMaxVerticesPerMesh)
    throw Error(
        ErrorKind::FileFormat, subject,
        fmt::format("mesh has {} vertices, more than the {} accepted", mesh.positions.size(), kMaxVerticesPerMesh - 1));

  // Faces: degree and index range.
  std::size_t triangles = 0;
  const std::size_t vertex_count = mesh.positions.size();
  for (std::size_t f = 0; f < faces; ++f) {
    const std::uint32_t begin = mesh.face_starts[f], end = mesh.face_starts[f + 1];
    const std::size_t degree = end - begin;
    if (degree < 3)
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("face {} has {} vertices (at least 3 needed)", f, degree));
    triangles += degree - 2;
    for (std::uint32_t k = begin; k < end; ++k)
      if (mesh.face_indices[k] >= vertex_count)
        throw Error(ErrorKind::FileFormat, subject,
                    fmt::format("face {} uses vertex {} (mesh has {})", f, mesh.face_indices[k], vertex_count));
  }
  if (triangles > kMaxTrianglesPerScene)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("mesh has {} triangles, more than the {} accepted", triangles, kMaxTrianglesPerScene));

  // Coordinates.
  for (std::size_t v = 0; v < vertex_count; ++v)
    if (const char* bad = first_non_finite_name(mesh.positions[v]))
      throw Error(ErrorKind::FileFormat, subject, fmt::format("vertex {} has a non-finite coordinate ({})", v, bad));
    else
      check_coordinate_range(mesh.positions[v], v, subject, ErrorKind::FileFormat);
}

MeshData read_mesh_file(const std::filesystem::path& path) {
  const std::string subject = path.string();
  const std::string ext = lowercase_extension(path);
  // Check the extension first: an unknown format is an error even before the file is opened.
  // Every caller also accepts a glTF scene (load_scene reads those itself), so the lists name it.
  if (ext.empty())
    throw Error(ErrorKind::FileFormat, subject,
                "mesh file has no extension (expected .obj, .off, .ply, .stl, .gltf or .glb)");
  if (ext == ".gltf" || ext == ".glb")
    throw Error(ErrorKind::FileFormat, subject,
                "a glTF file is a scene, not one mesh: load it with load_scene or read_gltf");
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl")
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("unknown mesh extension '{}' (expected .obj, .off, .ply, .stl, .gltf or .glb)", ext));

  std::string bytes = read_file_bytes(path);
  MeshData mesh = ext == ".obj"   ? read_obj(bytes, subject)
                  : ext == ".off" ? read_off(bytes, subject)
                  : ext == ".ply" ? read_ply(bytes, subject)
                                  : read_stl(bytes, subject);
  check_mesh_data(mesh, subject);
  return mesh;
}

}  // namespace sightline
