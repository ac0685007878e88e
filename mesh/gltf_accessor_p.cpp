// Accessor decoding: bounds checks on buffer views, strides and sparse substitution, then one
// conversion per element. Components are assembled little-endian byte by byte (glTF's byte
// order), so the reader does not depend on the host's.
#include "mesh/gltf_accessor_p.hpp"

#include <algorithm>
#include <bit>
#include <fmt/format.h>

#include <sightline/error.hpp>

namespace sightline {
namespace {

std::size_t component_bytes(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

std::string component_name(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "byte";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "unsigned byte";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "short";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "unsigned short";
    case TINYGLTF_COMPONENT_TYPE_INT: return "int";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "unsigned int";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "float";
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: return "double";
    default: return fmt::format("component type {}", component_type);
  }
}

std::uint32_t read_unsigned(const unsigned char* p, std::size_t bytes) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < bytes; ++i) v |= std::uint32_t{p[i]} << (8 * i);
  return v;
}

// One component as a number: glTF 2.0 §3.11 for normalized integers, the value itself otherwise.
double component_value(const unsigned char* p, int component_type, bool normalized) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return std::bit_cast<float>(read_unsigned(p, 4));
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double c = static_cast<std::int8_t>(p[0]);
      return normalized ? std::max(c / 127.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double c = static_cast<std::int16_t>(static_cast<std::uint16_t>(read_unsigned(p, 2)));
      return normalized ? std::max(c / 32767.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double c = read_unsigned(p, 2);
      return normalized ? c / 65535.0 : c;
    }
    default: return 0.0;  // unreachable: read_position_accessor admits only the types above
  }
}

// Where consecutive elements of a region start: element i at base + i * stride.
struct ElementRange {
  const unsigned char* base = nullptr;
  std::size_t stride = 0;
};

// The bytes of `count` elements of `element_bytes` each, `byte_offset` into bufferViews[view],
// spaced by the view's byteStride when `strided` (vertex attributes) or packed (indices, sparse).
ElementRange checked_range(const tinygltf::Model& model, int view_index, std::uint64_t byte_offset, std::uint64_t count,
                           std::size_t element_bytes, bool strided, const GltfSource& source, const std::string& what) {
  if (view_index < 0 || static_cast<std::size_t>(view_index) >= model.bufferViews.size())
    throw Error(
        ErrorKind::FileFormat, source.subject,
        fmt::format("{}: bufferView {} does not exist (the file has {})", what, view_index, model.bufferViews.size()));
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(view_index)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
    throw Error(ErrorKind::FileFormat, source.subject,
                fmt::format("bufferViews[{}]: buffer {} does not exist (the file has {})", view_index, view.buffer,
                            model.buffers.size()));
  const std::uint64_t buffer_bytes = model.buffers[static_cast<std::size_t>(view.buffer)].data.size();
  // Subtractions, not sums: offsets from the file may be near 2^64.
  if (view.byteOffset > buffer_bytes || view.byteLength > buffer_bytes - view.byteOffset)
    throw Error(ErrorKind::FileFormat, source.subject,
                fmt::format("bufferViews[{}]: bytes {} + {} run past the end of buffer {} ({} bytes)", view_index,
                            view.byteOffset, view.byteLength, view.buffer, buffer_bytes));
  const std::size_t stride = strided && view.byteStride != 0 ? view.byteStride : element_bytes;
  if (stride < element_bytes)
    throw Error(ErrorKind::FileFormat, source.subject,
                fmt::format("{}: bufferViews[{}] byteStride {} is smaller than one element ({} bytes)", what,
                            view_index, stride, element_bytes));
  const std::uint64_t length = view.byteLength;
  if (count > 0 && (byte_offset > length || element_bytes > length - byte_offset ||
                    count - 1 > (length - byte_offset - element_bytes) / stride))
    throw Error(
        ErrorKind::FileFormat, source.subject,
        fmt::format(
            "{}: {} elements of {} bytes, {} apart, from byte {} run past the end of bufferViews[{}] ({} bytes)", what,
            count, element_bytes, stride, byte_offset, view_index, length));
  const unsigned char* base = model.buffers[static_cast<std::size_t>(view.buffer)].data.data();
  return {base + view.byteOffset + byte_offset, stride};
}

// Replaces the elements a sparse accessor lists (glTF 2.0 §3.6.2.3).
template <class T, class Convert>
void apply_sparse(const tinygltf::Model& model, const tinygltf::Accessor& accessor, std::size_t element_bytes,
                  std::vector<T>& values, Convert convert, const GltfSource& source, const std::string& what) {
  const auto& sparse = accessor.sparse;
  if (sparse.count < 1 || static_cast<std::size_t>(sparse.count) > accessor.count)
    throw Error(ErrorKind::FileFormat, source.subject,
                fmt::format("{}: sparse count {} is outside 1..{}", what, sparse.count, accessor.count));
  const int index_type = sparse.indices.componentType;
  if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    throw Error(ErrorKind::FileFormat, source.subject,
                fmt::format("{}: sparse indices of type {} (expected unsigned byte, short or int)", what,
                            component_name(index_type)));
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
    throw Error(ErrorKind::FileFormat, source.subject, fmt::format("{}: negative sparse byteOffset", what));
  const auto count = static_cast<std::size_t>(sparse.count);
  const std::size_t index_bytes = component_bytes(index_type);
  const ElementRange indices =
      checked_range(model, sparse.indices.bufferView, static_cast<std::uint64_t>(sparse.indices.byteOffset), count,
                    index_bytes, false, source, what + ".sparse.indices");
  const ElementRange replacements =
      checked_range(model, sparse.values.bufferView, static_cast<std::uint64_t>(sparse.values.byteOffset), count,
                    element_bytes, false, source, what + ".sparse.values");
  std::uint32_t previous = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t index = read_unsigned(indices.base + k * index_bytes, index_bytes);
    if (index >= values.size())
      throw Error(ErrorKind::FileFormat, source.subject,
                  fmt::format("{}: sparse index {} (entry {}) is beyond the accessor's {} elements", what, index, k,
                              values.size()));
    if (k > 0 && index <= previous)
      throw Error(
          ErrorKind::FileFormat, source.subject,
          fmt::format("{}: sparse indices must increase, but entry {} is {} after {}", what, k, index, previous));
    values[index] = convert(replacements.base + k * element_bytes);
    previous = index;
  }
}

// Decodes accessors[index] into one T per element; `components` and the allowed component types
// were checked by the caller's `check`.
template <class T, class Convert>
std::vector<T> decode_accessor(const tinygltf::Model& model, const tinygltf::Accessor& accessor, std::size_t components,
                               Convert convert, const GltfSource& source, const std::string& what) {
  const std::size_t element_bytes = component_bytes(accessor.componentType) * components;
  std::vector<T> values;
  if (accessor.bufferView < 0) {
    // No bufferView: all zeros, then the sparse values. Nothing in the file bounds the count, so
    // allow at most one element per input byte; memory stays proportional to the input.
    if (accessor.count > source.input_bytes)
      throw Error(ErrorKind::FileFormat, source.subject,
                  fmt::format("{}: {} elements without a bufferView, more than the {} bytes of input justify", what,
                              accessor.count, source.input_bytes));
    values.assign(accessor.count, T{});
  } else {
    const ElementRange range = checked_range(model, accessor.bufferView, accessor.byteOffset, accessor.count,
                                             element_bytes, true, source, what);
    values.resize(accessor.count);
    for (std::size_t i = 0; i < accessor.count; ++i) values[i] = convert(range.base + i * range.stride);
  }
  if (accessor.sparse.isSparse) apply_sparse(model, accessor, element_bytes, values, convert, source, what);
  return values;
}

const tinygltf::Accessor& checked_accessor(const tinygltf::Model& model, int index, const GltfSource& source,
                                           const std::string& use) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
    throw Error(ErrorKind::FileFormat, source.subject,
                fmt::format("{}: accessor {} does not exist (the file has {})", use, index, model.accessors.size()));
  return model.accessors[static_cast<std::size_t>(index)];
}

}  // namespace

std::vector<glm::dvec3> read_position_accessor(const tinygltf::Model& model, int index, const GltfSource& source,
                                               const std::string& use) {
  const tinygltf::Accessor& accessor = checked_accessor(model, index, source, use);
  const std::string what = fmt::format("accessors[{}] ({})", index, use);
  if (accessor.type != TINYGLTF_TYPE_VEC3)
    throw Error(ErrorKind::FileFormat, source.subject, fmt::format("{}: positions must be VEC3", what));
  const int type = accessor.componentType;
  if (type != TINYGLTF_COMPONENT_TYPE_FLOAT && type != TINYGLTF_COMPONENT_TYPE_BYTE &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_SHORT &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
    throw Error(ErrorKind::FileFormat, source.subject,
                fmt::format("{}: positions of type {} (expected float, or byte or short with "
                            "KHR_mesh_quantization)",
                            what, component_name(type)));
  const std::size_t bytes = component_bytes(type);
  const bool normalized = accessor.normalized && type != TINYGLTF_COMPONENT_TYPE_FLOAT;
  const auto convert = [type, bytes, normalized](const unsigned char* p) {
    return glm::dvec3(component_value(p, type, normalized), component_value(p + bytes, type, normalized),
                      component_value(p + 2 * bytes, type, normalized));
  };
  return decode_accessor<glm::dvec3>(model, accessor, 3, convert, source, what);
}

std::vector<std::uint32_t> read_index_accessor(const tinygltf::Model& model, int index, const GltfSource& source,
                                               const std::string& use) {
  const tinygltf::Accessor& accessor = checked_accessor(model, index, source, use);
  const std::string what = fmt::format("accessors[{}] ({})", index, use);
  if (accessor.type != TINYGLTF_TYPE_SCALAR)
    throw Error(ErrorKind::FileFormat, source.subject, fmt::format("{}: indices must be SCALAR", what));
  const int type = accessor.componentType;
  if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    throw Error(
        ErrorKind::FileFormat, source.subject,
        fmt::format("{}: indices of type {} (expected unsigned byte, short or int)", what, component_name(type)));
  const std::size_t bytes = component_bytes(type);
  const auto convert = [bytes](const unsigned char* p) { return read_unsigned(p, bytes); };
  return decode_accessor<std::uint32_t>(model, accessor, 1, convert, source, what);
}

}  // namespace sightline
