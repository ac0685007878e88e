// The per-format readers behind read_mesh_file, and the limits and checks they share.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "mesh/mesh_file.hpp"

namespace sightline {

// Vertex indices stay below 2^31, so an edge key packs two of them and a direction bit into 64
// bits (mesh_report.cpp) and global ids fit in uint32 with room to spare.
inline constexpr std::size_t kMaxVerticesPerMesh = std::size_t{1} << 31;
// Largest polygon accepted; a larger list count in a binary file is garbage, not a face.
inline constexpr std::size_t kMaxFaceDegree = std::size_t{1} << 16;

// Each reader parses one file's bytes (subject names it in errors) and returns every vertex and
// face as written. Readers check what only they can see (syntax, truncation, line numbers);
// check_mesh_data then checks what every format shares.
MeshData read_obj(std::string_view text, const std::string& subject);
MeshData read_off(std::string_view text, const std::string& subject);
MeshData read_stl(std::string_view bytes, const std::string& subject);
// May rewrite the header bytes in place (see read_ply.cpp), hence the mutable buffer.
MeshData read_ply(std::string& bytes, const std::string& subject);

// Throws Error(FileFormat, subject, ...) for zero faces, a face with fewer than three vertices, a
// vertex index out of range, a non-finite coordinate, or more than kMaxTrianglesPerScene triangles.
void check_mesh_data(const MeshData& mesh, const std::string& subject);

// Checks a declared element count against the bytes that could hold it, before anything is
// allocated: `what` is e.g. "vertices"; each element needs at least min_bytes_each bytes.
void check_declared_count(std::uint64_t count, std::uint64_t min_bytes_each, std::uint64_t bytes_available,
                          const char* what, const std::string& subject);

}  // namespace sightline
