// Building glTF 2.0 files in tests: a JSON document plus one binary buffer, written out as .gltf
// with a base64 data-URI buffer, as .gltf with an external .bin, or as .glb. Tests edit `doc`
// freely (nodes, meshes, materials, cameras, scenes, extensions) to make any case, bad ones too.
#pragma once

#include <cstdint>
#include <cstring>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

namespace sightline::testing {

inline constexpr int kGlByte = 5120, kGlUnsignedByte = 5121, kGlShort = 5122, kGlUnsignedShort = 5123,
                     kGlUnsignedInt = 5125, kGlFloat = 5126;
inline constexpr int kModePoints = 0, kModeLines = 1, kModeTriangles = 4, kModeStrip = 5, kModeFan = 6;

inline std::string base64(const std::string& bytes) {
  static const char* const kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
  }
  return out;
}

// Little-endian bytes of trivially copyable values (the test hosts are little-endian).
template <class T>
std::string bytes_of(const std::vector<T>& values) {
  static_assert(std::is_trivially_copyable_v<T>);
  std::string out(values.size() * sizeof(T), '\0');
  if (!values.empty()) std::memcpy(out.data(), values.data(), out.size());
  return out;
}

class GltfBuilder {
 public:
  nlohmann::json doc;
  std::string bin;  // the one buffer's bytes

  GltfBuilder() { doc["asset"]["version"] = "2.0"; }

  // Appends bytes (padded to 4) and a bufferView over them; returns the view's index.
  int add_view(const std::string& bytes, int byte_stride = 0) {
    while (bin.size() % 4 != 0) bin += '\0';
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}};
    if (byte_stride > 0) view["byteStride"] = byte_stride;
    bin += bytes;
    return push("bufferViews", view);
  }
  int add_accessor(int view, int component_type, std::size_t count, const std::string& type, bool normalized = false,
                   std::size_t byte_offset = 0) {
    nlohmann::json a = {{"componentType", component_type}, {"count", count}, {"type", type}};
    if (view >= 0) a["bufferView"] = view;
    if (byte_offset > 0) a["byteOffset"] = byte_offset;
    if (normalized) a["normalized"] = true;
    return push("accessors", a);
  }
  int add_positions(const std::vector<glm::vec3>& positions) {
    return add_accessor(add_view(bytes_of(positions)), kGlFloat, positions.size(), "VEC3");
  }
  template <class T>
  int add_indices(const std::vector<T>& indices) {
    const int type = sizeof(T) == 1 ? kGlUnsignedByte : sizeof(T) == 2 ? kGlUnsignedShort : kGlUnsignedInt;
    return add_accessor(add_view(bytes_of(indices)), type, indices.size(), "SCALAR");
  }
  static nlohmann::json primitive(int positions, int indices = -1, int mode = kModeTriangles, int material = -1) {
    nlohmann::json p = {{"attributes", {{"POSITION", positions}}}};
    if (indices >= 0) p["indices"] = indices;
    if (mode != kModeTriangles) p["mode"] = mode;
    if (material >= 0) p["material"] = material;
    return p;
  }
  int add_mesh(const std::vector<nlohmann::json>& primitives, const std::string& name = "") {
    nlohmann::json m = {{"primitives", primitives}};
    if (!name.empty()) m["name"] = name;
    return push("meshes", m);
  }
  int add_node(const nlohmann::json& node) { return push("nodes", node); }
  // scenes = [{"nodes": roots}], scene = 0.
  void set_scene(const std::vector<int>& roots) {
    doc["scenes"] = nlohmann::json::array({{{"nodes", roots}}});
    doc["scene"] = 0;
  }
  // One mesh of the given primitives on one node, as the only scene.
  void single_node_scene(const std::vector<nlohmann::json>& primitives) {
    const int mesh = add_mesh(primitives);
    set_scene({add_node({{"mesh", mesh}})});
  }

  // .gltf text, the buffer as a data URI (none when the buffer is empty).
  std::string gltf() const {
    return with_buffer(bin.empty() ? "" : "data:application/octet-stream;base64," + base64(bin)).dump();
  }
  // .gltf text whose buffer is the external file `bin_name` (write `bin` there).
  std::string gltf_external(const std::string& bin_name) const { return with_buffer(bin_name).dump(); }
  // .glb bytes: header, JSON chunk padded with spaces, BIN chunk padded with zeros.
  std::string glb() const {
    std::string json = with_buffer("").dump();
    while (json.size() % 4 != 0) json += ' ';
    std::string payload = bin;
    while (payload.size() % 4 != 0) payload += '\0';
    const std::uint32_t length =
        static_cast<std::uint32_t>(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + payload.size()));
    std::string out = "glTF";
    append_u32(out, 2);
    append_u32(out, length);
    append_u32(out, static_cast<std::uint32_t>(json.size()));
    out += "JSON" + json;
    if (!bin.empty()) {
      append_u32(out, static_cast<std::uint32_t>(payload.size()));
      out += std::string("BIN\0", 4) + payload;
    }
    return out;
  }

  static void append_u32(std::string& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
  }

 private:
  int push(const char* array, const nlohmann::json& value) {
    doc[array].push_back(value);
    return static_cast<int>(doc[array].size()) - 1;
  }
  // The document with its buffer: `uri` empty means the .glb's BIN chunk (or no buffer at all).
  nlohmann::json with_buffer(const std::string& uri) const {
    nlohmann::json out = doc;
    if (!bin.empty() && !out.contains("buffers")) {
      nlohmann::json buffer = {{"byteLength", bin.size()}};
      if (!uri.empty()) buffer["uri"] = uri;
      out["buffers"] = nlohmann::json::array({buffer});
    }
    return out;
  }
};

}  // namespace sightline::testing
