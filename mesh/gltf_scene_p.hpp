// From a loaded tinygltf model to a GltfScene: which extensions are acceptable, which scene is
// drawn, the node tree walked depth-first with world matrices, primitives decoded once and placed
// by every node that uses them, materials and cameras. Private to mesh/.
#pragma once

#include <string>

#include "mesh/gltf_accessor_p.hpp"
#include "mesh/read_gltf.hpp"

namespace sightline {

// Throws Error(FileFormat, source.subject, ...) for unsupported required extensions (all named),
// a glTF version other than 2.x, references to missing scenes, nodes, meshes, materials or
// cameras, a node reached twice in one scene (a cycle, or two parents), malformed or non-finite
// node transforms, invalid material colours and cameras, every error of read_primitive, and a
// scene in which not one triangle is left to draw; BudgetExceeded past the ledger's budget.
// `format` is "gltf" or "glb".
GltfScene build_gltf_scene(const tinygltf::Model& model, const GltfSource& source, const std::string& format);

}  // namespace sightline
