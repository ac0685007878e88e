// The glTF scene graph (glTF 2.0 §3.5): extension policy, scene choice, an iterative depth-first
// walk over the node tree (no recursion, so a deep chain of nodes cannot overflow the stack),
// node matrices parent * T * R * S, primitives decoded once per winding, materials and cameras.
#include "core/memory_budget.hpp"
#include "mesh/gltf_scene_p.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <map>
#include <numbers>
#include <set>

#include <sightline/error.hpp>
#include "mesh/gltf_primitive_p.hpp"
#include "mesh/scene_limits.hpp"

namespace sightline {
namespace {

// Required extensions that change only how things look, which Sightline draws as a flat base
// colour anyway: a file that requires them still has the geometry Sightline reads.
bool only_changes_appearance(const std::string& extension) {
  return extension.starts_with("KHR_materials_") || extension == "KHR_texture_transform" ||
         extension == "KHR_texture_basisu" || extension == "EXT_texture_webp" || extension == "EXT_texture_avif";
}

bool is_finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// Notes in the order they arise, each once.
class Notes {
 public:
  void add(std::string note) {
    if (seen_.insert(note).second) list_.push_back(std::move(note));
  }
  std::vector<std::string> take() { return std::move(list_); }

 private:
  std::set<std::string> seen_;
  std::vector<std::string> list_;
};

class SceneBuilder {
 public:
  SceneBuilder(const tinygltf::Model& model, const GltfSource& source, std::string format)
      : model_(model), source_(source), format_(std::move(format)) {}

  GltfScene build();

 private:
  [[noreturn]] void fail(const std::string& what) const { throw Error(ErrorKind::FileFormat, source_.subject, what); }
  void check_extensions_and_version();
  std::vector<std::vector<int>> chosen_roots();
  void walk(const std::vector<int>& roots, int scene_index);
  glm::dmat4 local_matrix(int node_index) const;
  void place_mesh(int node_index, const glm::dmat4& world);
  void place_camera(int node_index, const glm::dmat4& world);
  void place_orthographic(const tinygltf::OrthographicCamera& camera, const std::string& where, const std::string& name,
                          CameraSpec& spec);
  void add_camera(const std::string& where, const std::string& name, const CameraSpec& spec);  // validated
  const PrimitiveTriangles& primitive(int mesh_index, int primitive_index);
  std::shared_ptr<const MeshData> reversed(int mesh_index, int primitive_index);
  void apply_material(int mesh_index, int primitive_index, GltfMesh& out);
  void note_ignored_features();

  std::string node_label(int n) const {
    const std::string& name = model_.nodes[static_cast<std::size_t>(n)].name;
    return name.empty() ? fmt::format("node#{}", n) : name;
  }

  const tinygltf::Model& model_;
  const GltfSource& source_;
  std::string format_;
  GltfScene scene_;
  Notes notes_;
  std::vector<int> scene_of_node_;  // the scene whose walk reached each node, -1 for none yet
  std::map<std::pair<int, int>, PrimitiveTriangles> primitives_;
  std::map<std::pair<int, int>, std::shared_ptr<const MeshData>> reversed_;
  MemoryLedger own_ledger_{0};
  std::size_t skipped_primitives_ = 0;
  std::string first_skip_;  // why the first skipped primitive was skipped
};

void SceneBuilder::check_extensions_and_version() {
  const std::string& version = model_.asset.version;
  if (!version.starts_with("2.")) fail(fmt::format("asset.version is '{}' (only glTF 2.x is read)", version));
  std::vector<std::string> unsupported;
  for (const std::string& extension : model_.extensionsRequired) {
    if (extension == "KHR_mesh_quantization") continue;  // read: integer positions (gltf_accessor_p.cpp)
    if (only_changes_appearance(extension))
      notes_.add(fmt::format("required extension {} changes only the look: ignored", extension));
    else if (std::find(unsupported.begin(), unsupported.end(), extension) == unsupported.end())
      unsupported.push_back(extension);
  }
  if (!unsupported.empty()) {
    std::string list;
    for (const std::string& e : unsupported) list += (list.empty() ? "" : ", ") + e;
    const bool compressed = std::any_of(unsupported.begin(), unsupported.end(), [](const std::string& e) {
      return e == "KHR_draco_mesh_compression" || e == "EXT_meshopt_compression" || e == "KHR_meshopt_compression";
    });
    fail(fmt::format("requires the extension{} {}, which Sightline does not support{}",
                     unsupported.size() > 1 ? "s" : "", list,
                     compressed ? " (compressed geometry: export the file without compression)" : ""));
  }
  for (const std::string& extension : model_.extensionsUsed)
    if (extension != "KHR_mesh_quantization" &&
        std::find(model_.extensionsRequired.begin(), model_.extensionsRequired.end(), extension) ==
            model_.extensionsRequired.end())
      notes_.add(fmt::format("extension {} ignored (the file does not require it)", extension));
}

// Root node lists to walk: the default scene's, or every scene's, or (no scenes) every node
// that is nobody's child.
std::vector<std::vector<int>> SceneBuilder::chosen_roots() {
  const int chosen = model_.defaultScene;
  if (chosen < -1 || chosen >= static_cast<int>(model_.scenes.size()))
    fail(fmt::format("scene: scene {} does not exist (the file has {})", chosen, model_.scenes.size()));
  if (chosen >= 0) {
    if (model_.scenes.size() > 1)
      notes_.add(
          fmt::format("the default scene, scenes[{}], is drawn; the file has {} scenes", chosen, model_.scenes.size()));
    return {model_.scenes[static_cast<std::size_t>(chosen)].nodes};
  }
  std::vector<std::vector<int>> roots;
  if (!model_.scenes.empty()) {
    if (model_.scenes.size() > 1)
      notes_.add(fmt::format("no default scene: all {} scenes are drawn", model_.scenes.size()));
    for (const tinygltf::Scene& s : model_.scenes) roots.push_back(s.nodes);
    return roots;
  }
  std::vector<bool> is_child(model_.nodes.size(), false);
  for (std::size_t n = 0; n < model_.nodes.size(); ++n)
    for (const int child : model_.nodes[n].children)
      if (child >= 0 && static_cast<std::size_t>(child) < model_.nodes.size())
        is_child[static_cast<std::size_t>(child)] = true;
  roots.emplace_back();
  for (std::size_t n = 0; n < model_.nodes.size(); ++n)
    if (!is_child[n]) roots.back().push_back(static_cast<int>(n));
  if (!model_.nodes.empty()) notes_.add("the file has no scenes: every root node is drawn");
  return roots;
}

// glTF 2.0 §3.5.3: a node's matrix (column-major), or T * R * S from translation, rotation
// (unit quaternion x, y, z, w) and scale.
glm::dmat4 SceneBuilder::local_matrix(int n) const {
  const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(n)];
  const auto check_size = [&](const std::vector<double>& values, std::size_t expected, const char* field) {
    if (!values.empty() && values.size() != expected)
      fail(fmt::format("nodes[{}].{} has {} numbers (expected {})", n, field, values.size(), expected));
    for (const double v : values)
      if (!std::isfinite(v)) fail(fmt::format("nodes[{}].{} has a non-finite number", n, field));
  };
  if (!node.matrix.empty()) {
    check_size(node.matrix, 16, "matrix");
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[static_cast<std::size_t>(4 * c + r)];
    if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
      fail(fmt::format("nodes[{}].matrix: the last row must be [0, 0, 0, 1] (node transforms are affine)", n));
    return m;
  }
  check_size(node.translation, 3, "translation");
  check_size(node.rotation, 4, "rotation");
  check_size(node.scale, 3, "scale");
  const glm::dmat4 identity(1.0);
  glm::dmat4 t(1.0), r(1.0), s(1.0);
  if (!node.translation.empty())
    t = glm::translate(identity, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  if (!node.rotation.empty()) {
    glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);  // glm: (w, x, y, z)
    const double norm2 = glm::dot(q, q);
    if (!(norm2 > 0.0)) fail(fmt::format("nodes[{}].rotation is the zero quaternion", n));
    if (norm2 != 1.0) q = q / std::sqrt(norm2);  // exporters round; a unit quaternion stays bit-exact
    r = glm::mat4_cast(q);
  }
  if (!node.scale.empty()) s = glm::scale(identity, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  return t * r * s;
}

void SceneBuilder::walk(const std::vector<int>& roots, int scene_index) {
  struct Pending {
    int node, parent;  // parent -1: a root of the scene
    glm::dmat4 parent_world;
  };
  std::vector<Pending> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, -1, glm::dmat4(1.0)});
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    // Reference checks: the node exists and this walk has not been here (glTF nodes form trees).
    const std::string from =
        p.parent < 0 ? fmt::format("scenes[{}].nodes", scene_index) : fmt::format("nodes[{}].children", p.parent);
    if (p.node < 0 || static_cast<std::size_t>(p.node) >= model_.nodes.size())
      fail(fmt::format("{}: node {} does not exist (the file has {})", from, p.node, model_.nodes.size()));
    int& reached_by = scene_of_node_[static_cast<std::size_t>(p.node)];
    if (reached_by == scene_index)
      fail(fmt::format("{}: node {} is reached twice (glTF nodes form trees: one parent each, no cycles)", from,
                       p.node));
    if (reached_by >= 0) {
      notes_.add(fmt::format("nodes[{}] is in scenes[{}] and scenes[{}]: drawn once", p.node, reached_by, scene_index));
      continue;
    }
    reached_by = scene_index;

    // Place what the node carries, then walk its children in order.
    const glm::dmat4 world = p.parent_world * local_matrix(p.node);
    if (!is_finite(world)) fail(fmt::format("nodes[{}]: the world transform is not finite", p.node));
    const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(p.node)];
    if (node.mesh >= 0) place_mesh(p.node, world);
    if (node.camera >= 0) place_camera(p.node, world);
    if (node.skin >= 0) notes_.add("skins ignored: skinned meshes are drawn unskinned, at their node's transform");
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back({*it, p.node, world});
  }
}

const PrimitiveTriangles& SceneBuilder::primitive(int m, int k) {
  const auto key = std::make_pair(m, k);
  auto it = primitives_.find(key);
  if (it != primitives_.end()) return it->second;
  const tinygltf::Primitive& source_primitive =
      model_.meshes[static_cast<std::size_t>(m)].primitives[static_cast<std::size_t>(k)];
  PrimitiveTriangles decoded =
      read_primitive(model_, source_primitive, source_, fmt::format("meshes[{}].primitives[{}]", m, k), format_);
  if (!decoded.data && skipped_primitives_++ == 0) first_skip_ = decoded.notes.front();
  for (std::string& note : decoded.notes) notes_.add(std::move(note));
  if (decoded.data) {
    // Primitives sharing one large accessor are decoded once each: keep the total in the budget.
    MemoryLedger& ledger = source_.ledger ? *source_.ledger : own_ledger_;
    ledger.reserve(decoded.data->positions.size() * sizeof(glm::dvec3) +
                       (decoded.data->face_indices.size() + decoded.data->face_starts.size()) * sizeof(std::uint32_t),
                   fmt::format("the decoded glTF primitive meshes[{}].primitives[{}]", m, k), source_.subject);
  }
  if (source_primitive.attributes.contains("COLOR_0"))
    notes_.add("vertex colours (COLOR_0) ignored: colours come from materials");
  if (!source_primitive.targets.empty()) notes_.add("morph targets ignored: meshes are drawn in their base shape");
  return primitives_.emplace(key, std::move(decoded)).first->second;
}

std::shared_ptr<const MeshData> SceneBuilder::reversed(int m, int k) {
  auto& slot = reversed_[{m, k}];
  if (!slot) slot = std::make_shared<const MeshData>(with_reversed_winding(*primitive(m, k).data));
  return slot;
}

// glTF 2.0 §3.9: baseColorFactor (linear RGB), alpha as opacity only when alphaMode is BLEND;
// no material means the default material, white and opaque.
void SceneBuilder::apply_material(int m, int k, GltfMesh& out) {
  const int index = model_.meshes[static_cast<std::size_t>(m)].primitives[static_cast<std::size_t>(k)].material;
  if (index < 0) return;
  if (static_cast<std::size_t>(index) >= model_.materials.size())
    fail(fmt::format("meshes[{}].primitives[{}].material: material {} does not exist (the file has {})", m, k, index,
                     model_.materials.size()));
  const tinygltf::Material& material = model_.materials[static_cast<std::size_t>(index)];
  const std::vector<double>& factor = material.pbrMetallicRoughness.baseColorFactor;
  for (std::size_t c = 0; c < factor.size(); ++c)
    if (!(factor[c] >= 0.0 && factor[c] <= 1.0))
      fail(fmt::format("materials[{}].pbrMetallicRoughness.baseColorFactor[{}]: {} is outside [0, 1]", index, c,
                       factor[c]));
  if (factor.size() == 4) {
    out.color = glm::vec3(static_cast<float>(factor[0]), static_cast<float>(factor[1]), static_cast<float>(factor[2]));
    if (material.alphaMode == "BLEND") out.opacity = static_cast<float>(factor[3]);
  }
  if (material.alphaMode == "MASK")
    notes_.add(fmt::format(
        "materials[{}]: alphaMode MASK drawn opaque (its cut-outs come from textures, which are ignored)", index));
  else if (material.alphaMode != "BLEND" && material.alphaMode != "OPAQUE" && !material.alphaMode.empty())
    notes_.add(fmt::format("materials[{}]: unknown alphaMode '{}' drawn opaque", index, material.alphaMode));
}

void SceneBuilder::place_mesh(int n, const glm::dmat4& world) {
  const int m = model_.nodes[static_cast<std::size_t>(n)].mesh;
  if (static_cast<std::size_t>(m) >= model_.meshes.size())
    fail(fmt::format("nodes[{}].mesh: mesh {} does not exist (the file has {})", n, m, model_.meshes.size()));
  const tinygltf::Mesh& mesh = model_.meshes[static_cast<std::size_t>(m)];
  // glTF 2.0 (meshes): a negative determinant mirrors, which turns counter-clockwise faces clockwise.
  const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
  for (std::size_t k = 0; k < mesh.primitives.size(); ++k) {
    const int ki = static_cast<int>(k);
    if (!primitive(m, ki).data) continue;
    GltfMesh placed;
    placed.name =
        fmt::format("{}/{}/primitive {}", node_label(n), mesh.name.empty() ? fmt::format("mesh#{}", m) : mesh.name, k);
    placed.data = mirrored ? reversed(m, ki) : primitive(m, ki).data;
    placed.node = n, placed.mesh = m, placed.primitive = ki;
    placed.world = world;
    placed.winding_flipped = mirrored;
    apply_material(m, ki, placed);
    scene_.meshes.push_back(std::move(placed));
  }
}

// glTF 2.0 §3.10: the camera looks down its node's -Z with +Y up; yfov is vertical, in radians;
// an orthographic camera's xmag and ymag are half the view's width and height in scene units.
void SceneBuilder::place_camera(int n, const glm::dmat4& world) {
  const int c = model_.nodes[static_cast<std::size_t>(n)].camera;
  if (static_cast<std::size_t>(c) >= model_.cameras.size())
    fail(fmt::format("nodes[{}].camera: camera {} does not exist (the file has {})", n, c, model_.cameras.size()));
  const tinygltf::Camera& camera = model_.cameras[static_cast<std::size_t>(c)];
  const std::string where = fmt::format("cameras[{}]", c);
  if (camera.type != "perspective" && camera.type != "orthographic") {
    notes_.add(fmt::format("{}: {} camera skipped (only perspective and orthographic cameras are read)", where, camera.type));
    return;
  }
  // Name: the camera's, or camera#i; a second placement of one camera gets its node added.
  std::string name = camera.name.empty() ? fmt::format("camera#{}", c) : camera.name;
  const auto taken = [&](const std::string& candidate) {
    return std::any_of(scene_.cameras.begin(), scene_.cameras.end(),
                       [&](const NamedCamera& nc) { return nc.name == candidate; });
  };
  const std::string base = name;
  if (taken(name)) name = base + "@" + node_label(n);
  for (int k = 2; taken(name); ++k) name = fmt::format("{}@{}#{}", base, node_label(n), k);

  // Placement from the node's world matrix.
  const tinygltf::PerspectiveCamera& p = camera.perspective;
  CameraSpec spec;
  const glm::dvec3 eye(world * glm::dvec4(0, 0, 0, 1));
  const glm::dvec3 forward(world * glm::dvec4(0, 0, -1, 0)), up(world * glm::dvec4(0, 1, 0, 0));
  if (!(glm::length(forward) > 0.0) || !(glm::length(up) > 0.0))
    fail(fmt::format("nodes[{}]: the transform of {} collapses its view direction or up vector", n, where));
  spec.camera.eye = eye;
  // The target's distance only sets a direction; scale it with the eye so it stays resolvable.
  spec.camera.target = eye + std::max(1.0, glm::length(eye)) * glm::normalize(forward);
  spec.camera.up = glm::normalize(up);
  if (camera.type == "orthographic") {
    place_orthographic(camera.orthographic, where, name, spec);
    return;
  }
  if (!(p.yfov > 0.0 && p.yfov < std::numbers::pi))
    fail(fmt::format("{}.perspective.yfov: {} is not in (0, pi)", where, p.yfov));
  spec.camera.fov_y_deg = p.yfov * 180.0 / std::numbers::pi;
  if (!(p.znear > 0.0) || !std::isfinite(p.znear))
    fail(fmt::format("{}.perspective.znear: {} is not > 0", where, p.znear));
  if (p.zfar > 0.0) {  // tinygltf leaves 0 when zfar is absent
    if (!(p.zfar > p.znear) || !std::isfinite(p.zfar))
      fail(fmt::format("{}.perspective.zfar: {} is not > znear ({})", where, p.zfar, p.znear));
    spec.camera.near = p.znear;
    spec.camera.far = p.zfar;
    spec.has_clip = true;
  } else {
    notes_.add(fmt::format(
        "camera '{}' has no zfar (an infinite projection): its near and far planes are fitted to the scene", name));
  }
  // tinygltf leaves 0 when aspectRatio is absent (so an explicit 0 reads as absent too).
  if (p.aspectRatio != 0.0) {
    const double height = std::round(kGltfCameraWidth / p.aspectRatio);
    if (!(p.aspectRatio > 0.0) || !std::isfinite(p.aspectRatio) || !(height >= 1.0 && height <= kMaxImageSide))
      fail(fmt::format("{}.perspective.aspectRatio: {} is not a ratio of image sides (positive, {} pixels across "
                       "giving 1..{} down)",
                       where, p.aspectRatio, kGltfCameraWidth, kMaxImageSide));
    spec.camera.width = kGltfCameraWidth;
    spec.camera.height = static_cast<int>(height);
    spec.has_size = true;
  }
  add_camera(where, name, spec);
}

void SceneBuilder::place_orthographic(const tinygltf::OrthographicCamera& o, const std::string& where,
                                      const std::string& name, CameraSpec& spec) {
  if (!(o.xmag > 0.0) || !std::isfinite(o.xmag) || !(o.ymag > 0.0) || !std::isfinite(o.ymag))
    fail(fmt::format("{}.orthographic: xmag {} and ymag {} must be positive (half the view's width and height)", where,
                     o.xmag, o.ymag));
  if (!(o.znear >= 0.0) || !std::isfinite(o.znear) || !(o.zfar > o.znear) || !std::isfinite(o.zfar))
    fail(fmt::format("{}.orthographic: znear {} and zfar {} must satisfy 0 <= znear < zfar", where, o.znear, o.zfar));
  // The image keeps the view's aspect at kGltfCameraWidth pixels across; square pixels.
  spec.camera.width = kGltfCameraWidth;
  spec.camera.height = static_cast<int>(std::clamp(std::round(kGltfCameraWidth * o.ymag / o.xmag), 1.0, 1e9));
  spec.camera.orthographic = Orthographic{2.0 * o.ymag / spec.camera.height};
  spec.has_size = true;
  spec.camera.near = o.znear, spec.camera.far = o.zfar;
  if (o.znear == 0.0) {
    // Sightline's clip range starts after the eye's plane.
    spec.camera.near = 1e-9 * o.zfar;
    notes_.add(fmt::format("camera '{}' has znear 0: its near plane is taken at {:g} (1e-9 of zfar)", name, spec.camera.near));
  }
  spec.has_clip = true;
  add_camera(where, name, spec);
}

void SceneBuilder::add_camera(const std::string& where, const std::string& name, const CameraSpec& spec) {
  try {
    validate_camera(spec.camera, source_.subject + ": " + where);
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::InvalidArgument) throw;
    throw Error(ErrorKind::FileFormat, e.subject(), e.detail());  // a camera read from the file
  }
  scene_.cameras.push_back({name, spec});
}

void SceneBuilder::note_ignored_features() {
  if (!model_.textures.empty()) notes_.add("textures ignored: colours are the materials' baseColorFactor");
  if (!model_.animations.empty()) notes_.add("animations ignored: nodes are drawn at their static transforms");
}

GltfScene SceneBuilder::build() {
  check_extensions_and_version();
  scene_of_node_.assign(model_.nodes.size(), -1);
  const std::vector<std::vector<int>> roots = chosen_roots();
  for (std::size_t s = 0; s < roots.size(); ++s) walk(roots[s], static_cast<int>(s));
  note_ignored_features();
  if (scene_.meshes.empty())
    fail(skipped_primitives_ == 0 ? std::string("no triangles: the scene places no mesh")
                                  : fmt::format("no triangles: the {} primitive{} placed in the scene {} skipped ({})",
                                                skipped_primitives_, skipped_primitives_ > 1 ? "s" : "",
                                                skipped_primitives_ > 1 ? "were all" : "was", first_skip_));
  scene_.notes = notes_.take();
  return std::move(scene_);
}

}  // namespace

GltfScene build_gltf_scene(const tinygltf::Model& model, const GltfSource& source, const std::string& format) {
  return SceneBuilder(model, source, format).build();
}

}  // namespace sightline
