// Reading a glTF 2.0 scene (.gltf JSON with external or data-URI buffers, or .glb binary) into
// meshes placed by their nodes, with colours, opacities, cameras and notes on what was left out.
//
// What is read: the default scene (or every scene when none is set; a node shared by several
// scenes is drawn once), nodes depth-first in the order glTF lists them with world matrices
// parent * T * R * S (or parent * matrix), and each mesh primitive of mode TRIANGLES,
// TRIANGLE_STRIP (alternate winding, glTF 2.0 §3.7.2.1) or TRIANGLE_FAN. Indices of any unsigned
// type or none; positions as float, or as integers (KHR_mesh_quantization), normalized or not;
// byteStride; sparse accessors. Ignored, each with a note: other primitive modes, textures (the
// colour is baseColorFactor), skins, morph targets, animations, orthographic cameras.
#pragma once

#include <filesystem>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh_file.hpp"
#include <sightline/scene.hpp>
#include "core/memory_budget.hpp"

namespace sightline {

// One (node instance, primitive) of the scene, in traversal order.
struct GltfMesh {
  std::string name;                      // "<node name or node#i>/<mesh name or mesh#j>/primitive k"
  std::shared_ptr<const MeshData> data;  // object space, triangles only; shared by instances alike in winding
  int node = 0, mesh = 0, primitive = 0;  // indices into the file's nodes, meshes and the mesh's primitives
  glm::dmat4 world{1.0};                 // object to world: the node's world matrix
  bool winding_flipped = false;          // world has a negative determinant, so data's triangles are
                                         // reversed (a, c, b): counter-clockwise stays the front in world space
  glm::vec3 color{1.0f};                 // linear RGB: the material's baseColorFactor (glTF's default: white)
  float opacity = 1.0f;                  // baseColorFactor alpha when alphaMode is BLEND, else 1
};

struct GltfScene {
  std::vector<GltfMesh> meshes;
  // Perspective cameras placed by nodes, in traversal order: eye at the node's origin, looking
  // down its -Z with its +Y up. Named by the camera's name, or "camera#i"; a camera placed by
  // several nodes gets "@<node>" added from its second placement on. Size: 1024 wide and
  // 1024 / aspectRatio high when aspectRatio is given; clip planes znear/zfar when zfar is given,
  // otherwise (an infinite projection) both fitted to the scene.
  std::vector<NamedCamera> cameras;
  std::vector<std::string> notes;  // what was ignored or skipped, one line each, no duplicates
};

// Image width given to a glTF camera that states its aspectRatio.
inline constexpr int kGltfCameraWidth = 1024;

// How read_gltf treats the files a glTF names.
struct GltfReadOptions {
  // A buffer's file (the only external files read: images are never opened) must resolve, with
  // symlinks followed, to a path inside the glTF file's folder or a subfolder of it. A URI that
  // leaves it ("../x.bin", "/abs/x.bin", a symlink pointing out) is refused with
  // Error(FileFormat, path, "buffer i's uri '...' leaves the glTF's folder ...") unless this is
  // true. data: URIs and a .glb's BIN chunk are not files and are never refused.
  bool allow_outside_uris = false;
};

// True for the extensions .gltf and .glb (any case).
bool is_gltf_path(const std::filesystem::path& path);

// Reads a .gltf or .glb file (told apart by content: a .glb starts with "glTF"); buffer files are
// looked up in its folder (see GltfReadOptions). Throws Error(FileIo, path, ...) when the file or
// a buffer file is missing or unreadable, and Error(FileFormat, path, ...) for: a short buffer
// file, a buffer URI leaving the folder, a truncated or malformed .glb, JSON errors, accessors or
// buffer views out of range, indices beyond the vertex count, non-finite positions or
// transforms, unsupported required extensions (named), invalid node trees or cameras, and a
// scene without a single triangle.
// With a ledger, the decoded primitives are counted there (BudgetExceeded past its budget).
GltfScene read_gltf(const std::filesystem::path& path, MemoryLedger* ledger = nullptr,
                    const GltfReadOptions& options = {});

// The same from bytes in memory; `subject` names them in errors and buffer URIs are resolved
// against base_dir (the folder they must stay in).
GltfScene read_gltf_bytes(std::string_view bytes, const std::string& subject, const std::filesystem::path& base_dir,
                          MemoryLedger* ledger = nullptr, const GltfReadOptions& options = {});

}  // namespace sightline
