// The .glb layout check and the JSON nesting check, both single passes over the bytes.
#include "mesh/gltf_container_p.hpp"

#include <cstdint>
#include <cstring>
#include <fmt/format.h>

#include <sightline/error.hpp>

namespace sightline {
namespace {

constexpr std::uint32_t kChunkJson = 0x4E4F534Au;  // "JSON" little-endian
constexpr std::uint32_t kChunkBin = 0x004E4942u;   // "BIN\0"
constexpr std::size_t kHeaderBytes = 12, kChunkHeaderBytes = 8;

std::uint32_t read_u32_le(std::string_view bytes, std::size_t offset) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + offset);
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
}

}  // namespace

bool has_glb_magic(std::string_view bytes) { return bytes.size() >= 4 && bytes.substr(0, 4) == "glTF"; }

std::string_view check_glb_layout(std::string_view bytes, const std::string& subject) {
  // Header: magic, version, total length.
  if (!has_glb_magic(bytes))
    throw Error(ErrorKind::FileFormat, subject, "malformed .glb: the file does not start with the magic 'glTF'");
  if (bytes.size() < kHeaderBytes)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("truncated .glb: {} bytes, shorter than the 12-byte header", bytes.size()));
  const std::uint32_t version = read_u32_le(bytes, 4), length = read_u32_le(bytes, 8);
  if (version != 2)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("malformed .glb: container version {} (only glTF 2 is read)", version));
  if (length > bytes.size())
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("truncated .glb: the header declares {} bytes but the file has {}", length, bytes.size()));
  if (length < bytes.size())
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("malformed .glb: the header declares {} bytes but the file has {} (data after the end)",
                            length, bytes.size()));

  // Chunks: JSON first, then BIN (if any), then any others; each must fit in the file.
  std::string_view json;
  std::size_t offset = kHeaderBytes;
  for (int chunk = 0; offset < bytes.size() || chunk == 0; ++chunk) {
    if (bytes.size() - offset < kChunkHeaderBytes)
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("truncated .glb: chunk {} header at byte {} needs 8 bytes, {} remain", chunk, offset,
                              bytes.size() - offset));
    const std::uint64_t chunk_length = read_u32_le(bytes, offset), type = read_u32_le(bytes, offset + 4);
    const std::size_t data_offset = offset + kChunkHeaderBytes;
    if (chunk_length > bytes.size() - data_offset)
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("truncated .glb: chunk {} declares {} bytes at byte {} but only {} remain", chunk,
                              chunk_length, data_offset, bytes.size() - data_offset));
    if (chunk == 0) {
      if (type != kChunkJson)
        throw Error(ErrorKind::FileFormat, subject,
                    fmt::format("malformed .glb: the first chunk is not JSON (type 0x{:08x})", type));
      if (chunk_length == 0) throw Error(ErrorKind::FileFormat, subject, "malformed .glb: the JSON chunk is empty");
      json = bytes.substr(data_offset, chunk_length);
    } else if (chunk > 1 && type == kChunkBin) {
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("malformed .glb: chunk {} is a second BIN chunk (only chunk 1 may be BIN)", chunk));
    }
    // The spec pads every chunk to 4 bytes; tinygltf insists on it for BIN only, and so do we
    // (some exporters leave the JSON chunk unpadded, which costs nothing to accept).
    if (type == kChunkBin && chunk_length % 4 != 0)
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("malformed .glb: the BIN chunk's length {} is not a multiple of 4", chunk_length));
    offset = data_offset + static_cast<std::size_t>(chunk_length);
  }
  return json;
}

void check_json_nesting(std::string_view text, const std::string& subject) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;  // skip the escaped character (\" does not end the string)
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxGltfJsonNesting)
        throw Error(
            ErrorKind::FileFormat, subject,
            fmt::format("JSON nests arrays and objects deeper than {} levels (at byte {})", kMaxGltfJsonNesting, i));
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

}  // namespace sightline
