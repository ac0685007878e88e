// The survey's binary outputs, little-endian, each ending with a checksum (ContentHasher,
// mesh/scene_hash.hpp, over every byte before it). Readers validate everything and throw
// Error(FileFormat, path, ...) with "not a Sightline faces file" / "not a Sightline pvs file",
// "unsupported format version", "truncated" or "corrupted" (read_file_bytes: FileIo).
//
// faces (per-face visibility):
//   offset  size
//   0       8     magic "SLFACES\0"
//   8       4     u32 format version (1)
//   12      4     u32 length L of the method name
//   16      L     method name (ASCII, e.g. "zbuffer"): the method whose visible sets were counted
//   16+L    8     u64 triangles T
//           8     u64 views counted V (views that ran; cells: the sample views, not the test points)
//           8     u64 scene geometry digest (scene_content_hash)
//           4*T   u32 per triangle, in primitive-id order: how many of the V views see it
//           8     u64 checksum
//
// pvs (sampled potentially visible sets, with --cells):
//   0       8     magic "SLPVS\0\0\0"
//   8       4     u32 format version (1)
//   12      12    u32 nx, ny, nz (cells; cell = ix + nx * (iy + ny * iz))
//   24      4     u32 samples per cell K
//   28      48    f64 region xmin, ymin, zmin, xmax, ymax, zmax
//   76      8     u64 triangles T
//           8     u64 seed of the sample points
//           8     u64 scene geometry digest
//           8*(C+1) u64 offsets of each cell's entry from the start of the entries (C = nx ny nz;
//                 the last one is the entries' total size)
//           ...   entries, per cell: u32 id count n, then the ids in runs-varint form
//                 (survey/id_codec.hpp): the sorted triangle ids seen from any of its samples
//           8     u64 checksum
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <sightline/bounds.hpp>

#include "core/output_file.hpp"

namespace sightline::survey {

struct FacesFile {
  std::string method;
  std::uint64_t views = 0;
  std::uint64_t scene_hash = 0;
  std::vector<std::uint32_t> counts;  // per triangle
};

struct PvsFile {
  std::array<std::uint32_t, 3> cells{0, 0, 0};
  std::uint32_t samples_per_cell = 0;
  Bounds region;
  std::uint64_t triangles = 0;
  std::uint64_t seed = 0;
  std::uint64_t scene_hash = 0;
  std::vector<std::vector<std::uint32_t>> sets;  // per cell, sorted ids
};

std::vector<std::uint8_t> faces_to_bytes(const FacesFile& faces);
FacesFile faces_from_bytes(std::span<const std::uint8_t> bytes, const std::string& subject);
std::vector<std::uint8_t> pvs_to_bytes(const PvsFile& pvs);
PvsFile pvs_from_bytes(std::span<const std::uint8_t> bytes, const std::string& subject);

FacesFile read_faces_file(const std::filesystem::path& path);
PvsFile read_pvs_file(const std::filesystem::path& path);

// Files written whole or not at all (core/output_file.hpp), from text or from bytes.
using sightline::write_file_atomically;
inline void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}
std::vector<std::uint8_t> read_file_bytes(const std::filesystem::path& path);

}  // namespace sightline::survey
