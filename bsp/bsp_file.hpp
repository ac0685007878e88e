// The precomputed BSP file (.bsp): a versioned little-endian dump of a Tree, tied to the scene
// it was built from by the scene's content hash (mesh/scene_hash.hpp).
//
// Layout, format version 1 (all integers little-endian, floats IEEE 754):
//   header   184 bytes: magic "SLBSP\r\n\x1a", u32 version, u32 header size, u64 scene hash,
//            u64 scene triangle and vertex counts, u64 counts of nodes, fragments, corners, lineage
//            steps and chords, the build parameters and the build statistics
//   nodes      40 bytes each: u32 splitter, back, front, coplanar fragment count; f32 lo[3], hi[3]
//   fragments  12 bytes each: u32 triangle, corner count, last lineage step (0xFFFFFFFF: none)
//   corners    32 bytes each: f64 point[3], f32 radius, u32 plane reference (triangle << 3 | kind)
//   lineage     8 bytes each: u32 parent step, u32 chord | (front << 31)
//   chords     52 bytes each: u32 splitter, f64 point[3], f64 direction[3]
//   trailer     8 bytes: u64 checksum (ContentHasher) of every byte before it
// Fragments are stored as planes (their corners' plane references), so the exact geometry comes
// back exactly; corner points and radii are the double approximations the renderer uses.
//
// Loading checks, in order, and throws Error(FileFormat, path, detail) with detail starting with:
//   "not a Sightline BSP file"    the magic is missing
//   "unsupported format version"  another version (the detail says which)
//   "truncated"                   shorter than its header says (checked before any allocation)
//   "corrupted"                   longer than its header says, a bad checksum, or any index,
//                                 count or value out of range
//   "stale"                       built from a different scene (hash or counts differ): FileStale
// A path that is a directory or cannot be opened or read is Error(FileIo, path, ...).
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>

#include "bsp/bsp_tree.hpp"
#include <sightline/scene.hpp>

namespace sightline::bsp {

inline constexpr std::uint32_t kBspFormatVersion = 1;

// What a file's header says, without the tree.
struct BspFileHeader {
  std::uint32_t version = 0;
  std::uint64_t scene_hash = 0;
  std::uint64_t scene_triangles = 0, scene_vertices = 0;
  std::uint64_t nodes = 0, fragments = 0, corners = 0, lineage = 0, chords = 0;
  BspBuildOptions parameters;
  BspBuildStats stats;
  std::uint64_t file_bytes = 0;
};

// Writes the tree atomically (a temporary file renamed into place). Throws Error(FileIo, path, ...)
// when the file cannot be written.
void write_bsp_file(const Tree& tree, const Scene& scene, const std::filesystem::path& path);
void write_bsp_file(const Tree& tree, std::uint64_t scene_triangles, std::uint64_t scene_vertices,
                    const std::filesystem::path& path);

// Size in bytes of the tree's encoding (its file).
std::uint64_t encoded_bytes(const Tree& tree);

// The same encoding to and from any stream: `size` is the number of bytes the stream holds,
// `subject` names it in errors. write_bsp records the scene's triangle and vertex counts.
void write_bsp(const Tree& tree, std::uint64_t scene_triangles, std::uint64_t scene_vertices, std::ostream& out);
Tree read_bsp(std::istream& in, std::uint64_t size, const std::string& subject, const Scene* scene,
              BspFileHeader* header = nullptr);

// Reads and validates the whole file (see above). With a scene, also checks that the file was
// built from it and attaches its planes; without one, triangle ids are checked against the
// header's scene counts.
Tree read_bsp_file(const std::filesystem::path& path, const Scene* scene);

// Reads and validates the whole file, keeping only the header (for `sightline bsp info`).
BspFileHeader read_bsp_header(const std::filesystem::path& path);

}  // namespace sightline::bsp
