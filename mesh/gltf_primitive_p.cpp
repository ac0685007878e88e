// Primitive assembly: the index sequence (or the vertex order) cut into triangles by mode.
#include "mesh/gltf_primitive_p.hpp"

#include <fmt/format.h>
#include <utility>

#include <sightline/error.hpp>
#include "mesh/mesh_readers_p.hpp"

namespace sightline {
namespace {

const char* mode_name(int mode) {
  static const char* const kNames[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                       "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  return kNames[mode];
}

std::size_t triangle_count(int mode, std::size_t vertices) {
  if (mode == TINYGLTF_MODE_TRIANGLES) return vertices / 3;
  return vertices >= 3 ? vertices - 2 : 0;  // strips and fans
}

// Appends the vertex indices of every triangle; vertex(k) is the k-th entry of the sequence.
template <class VertexAt>
void assemble_triangles(int mode, std::size_t triangles, VertexAt vertex, std::vector<std::uint32_t>& out) {
  out.reserve(3 * triangles);
  for (std::size_t i = 0; i < triangles; ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      out.insert(out.end(), {vertex(3 * i), vertex(3 * i + 1), vertex(3 * i + 2)});
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      // Every other triangle swaps its last two vertices, so all keep the strip's winding.
      const std::size_t odd = i % 2;
      out.insert(out.end(), {vertex(i), vertex(i + 1 + odd), vertex(i + 2 - odd)});
    } else {
      out.insert(out.end(), {vertex(i + 1), vertex(i + 2), vertex(0)});
    }
  }
}

}  // namespace

PrimitiveTriangles read_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                  const GltfSource& source, const std::string& use, const std::string& format) {
  PrimitiveTriangles result;
  // Mode: triangles only.
  const int mode = primitive.mode;
  if (mode < TINYGLTF_MODE_POINTS || mode > TINYGLTF_MODE_TRIANGLE_FAN)
    throw Error(ErrorKind::FileFormat, source.subject,
                fmt::format("{}: mode {} is not a glTF primitive mode (0 to 6)", use, mode));
  if (mode < TINYGLTF_MODE_TRIANGLES) {
    result.notes.push_back(fmt::format("{}: mode {} skipped (only triangles are drawn)", use, mode_name(mode)));
    return result;
  }
  const auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end()) {
    result.notes.push_back(fmt::format("{}: no POSITION attribute, skipped", use));
    return result;
  }

  // Vertices, then the index sequence (checked against them) or the vertices in order.
  MeshData mesh;
  mesh.format = format;
  mesh.positions = read_position_accessor(model, position->second, source, use + ".attributes.POSITION");
  std::vector<std::uint32_t> indices;
  const bool indexed = primitive.indices >= 0;
  if (indexed) {
    indices = read_index_accessor(model, primitive.indices, source, use + ".indices");
    for (std::size_t k = 0; k < indices.size(); ++k)
      if (indices[k] >= mesh.positions.size())
        throw Error(ErrorKind::FileFormat, source.subject,
                    fmt::format("{}.indices: index {} (entry {}) is beyond the {} vertices of its POSITION", use,
                                indices[k], k, mesh.positions.size()));
  }
  const std::size_t sequence = indexed ? indices.size() : mesh.positions.size();
  const std::size_t triangles = triangle_count(mode, sequence);
  if (triangles == 0) {
    result.notes.push_back(fmt::format("{}: {} {} make no {} triangle, skipped", use, sequence,
                                       indexed ? "indices" : "vertices", mode_name(mode)));
    return result;
  }
  if (mode == TINYGLTF_MODE_TRIANGLES && sequence % 3 != 0)
    result.notes.push_back(fmt::format("{}: TRIANGLES over {} {}: the last {} ignored", use, sequence,
                                       indexed ? "indices" : "vertices", sequence % 3));
  if (triangles > kMaxTrianglesPerScene)
    throw Error(ErrorKind::FileFormat, source.subject,
                fmt::format("{}: {} triangles, more than the {} accepted", use, triangles, kMaxTrianglesPerScene));

  // Triangles: one face of degree 3 each.
  if (indexed)
    assemble_triangles(
        mode, triangles, [&](std::size_t k) { return indices[k]; }, mesh.face_indices);
  else
    assemble_triangles(
        mode, triangles, [](std::size_t k) { return static_cast<std::uint32_t>(k); }, mesh.face_indices);
  mesh.face_starts.resize(triangles + 1);
  for (std::size_t t = 0; t <= triangles; ++t) mesh.face_starts[t] = static_cast<std::uint32_t>(3 * t);

  // What every format shares (non-finite coordinates, limits), named by the primitive.
  try {
    check_mesh_data(mesh, source.subject);
  } catch (const Error& e) {
    throw Error(e.kind(), source.subject, use + ": " + e.detail());
  }
  result.data = std::make_shared<const MeshData>(std::move(mesh));
  return result;
}

MeshData with_reversed_winding(const MeshData& mesh) {
  MeshData reversed = mesh;
  for (std::size_t f = 0; f < reversed.face_count(); ++f)
    std::swap(reversed.face_indices[reversed.face_starts[f] + 1], reversed.face_indices[reversed.face_starts[f] + 2]);
  return reversed;
}

}  // namespace sightline
