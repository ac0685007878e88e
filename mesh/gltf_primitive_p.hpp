// One glTF mesh primitive as a triangle MeshData (glTF 2.0 §3.7.2.1), or why it was skipped.
// Private to mesh/.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mesh/gltf_accessor_p.hpp"
#include "mesh/mesh_file.hpp"

namespace sightline {

struct PrimitiveTriangles {
  std::shared_ptr<const MeshData> data;  // null when the primitive is skipped
  std::vector<std::string> notes;        // why it was skipped, or what part of it was ignored
};

// Triangles of `primitive` in index order: TRIANGLES (v[3i], v[3i+1], v[3i+2]), TRIANGLE_STRIP
// (v[i], v[i+1+i%2], v[i+2-i%2]), TRIANGLE_FAN (v[i+1], v[i+2], v[0]), over the index accessor or,
// without one, over the vertices in order. Points and lines, a primitive without POSITION and
// one with fewer than three vertices are skipped with a note. `use` is the primitive's JSON path
// ("meshes[2].primitives[0]"); `format` becomes MeshData::format. Throws
// Error(FileFormat, source.subject, ...) for an invalid mode, an index beyond the vertex count,
// non-finite positions, and every error of the accessor decoders.
PrimitiveTriangles read_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                  const GltfSource& source, const std::string& use, const std::string& format);

// The same triangles wound the other way, (a, b, c) -> (a, c, b): same ids, same vertices.
MeshData with_reversed_winding(const MeshData& mesh);

}  // namespace sightline
