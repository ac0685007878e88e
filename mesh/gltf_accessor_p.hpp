// Decoding glTF accessors (glTF 2.0 §3.6) into positions and indices. Every index, offset, length,
// stride and sparse entry is checked against the loaded buffers before a byte is read, so a lying
// file is an Error, never an out-of-bounds read or a huge allocation. Private to mesh/.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "mesh/tinygltf_p.hpp"
#include "core/memory_budget.hpp"

namespace sightline {

// What the decoders need to know about the file besides the model.
struct GltfSource {
  std::string subject;            // the file, as errors name it
  std::uint64_t input_bytes = 0;  // JSON plus every buffer: bounds accessors without a bufferView
  MemoryLedger* ledger = nullptr;  // counts the decoded primitives (null: the default budget)
};

// The elements of accessors[accessor] as positions. POSITION is VEC3 of float, or with
// KHR_mesh_quantization of (unsigned) byte or short; normalized integers are mapped by the glTF
// formulas c / 255, max(c / 127, -1), c / 65535, max(c / 32767, -1) (in double), others taken as
// they are. `use` names where the accessor is used ("meshes[2].primitives[0].attributes.POSITION").
// Throws Error(FileFormat, source.subject, ...) for a missing accessor or buffer view, a wrong type, bytes out
// of range, or bad sparse entries.
std::vector<glm::dvec3> read_position_accessor(const tinygltf::Model& model, int accessor, const GltfSource& source,
                                               const std::string& use);

// The elements of accessors[accessor] as vertex indices: SCALAR of unsigned byte, short or int.
// Throws as read_position_accessor.
std::vector<std::uint32_t> read_index_accessor(const tinygltf::Model& model, int accessor, const GltfSource& source,
                                               const std::string& use);

}  // namespace sightline
