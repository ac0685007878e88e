// Reading one mesh file verbatim: every vertex and every face, in file order, nothing dropped.
//
// Formats (chosen by extension, case-insensitive): .obj, .off, .ply (ascii, binary little and big
// endian), .stl (ascii and binary). Faces are polygons; fan_triangulate turns them into triangles.
// glTF files hold scenes, not one mesh: mesh/read_gltf.hpp reads them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include <sightline/scene.hpp>

namespace sightline {

// Largest mesh accepted from one file: primitive ids must stay below kNoHit and memory bounded.
inline constexpr std::size_t kMaxTrianglesPerScene = 200'000'000;

struct MeshData {
  std::string format;                       // as in MeshReport::format
  std::vector<glm::dvec3> positions;        // as written in the file (object space)
  std::vector<std::uint32_t> face_indices;  // all faces' vertex indices, concatenated
  std::vector<std::uint32_t> face_starts;   // face f is face_indices[face_starts[f] .. face_starts[f + 1])
  bool welded_positions = false;            // STL only: exactly equal positions share one index

  std::size_t face_count() const { return face_starts.empty() ? 0 : face_starts.size() - 1; }
};

// Reads a mesh file. Throws Error(FileIo, path, what) for a missing or unreadable file, and
// Error(FileFormat, path, what) for an unknown extension, a syntax error (with line or byte
// offset), a truncated binary file, a face index out of range ("face 17 uses vertex 9001 (mesh has
// 4000)"), a face with fewer than three vertices, a non-finite coordinate, zero faces, or more
// than kMaxTrianglesPerScene triangles.
MeshData read_mesh_file(const std::filesystem::path& path);

// Triangles of every face in order: face f of degree n gives n - 2 triangles. Convex faces are
// fanned (v0 v1 v2, v0 v2 v3, ...); non-convex planar faces are ear-clipped in their plane, so a
// concave polygon never covers area outside itself. Output size is the sum of (degree - 2).
std::vector<Triangle> triangulate_faces(const MeshData& mesh);

}  // namespace sightline
