// PLY reader (ascii, binary little and big endian): OpenMesh's reader behind a pre-scan of ours.
//
// OpenMesh 9's PLY reader is not hardened. On crafted files it loops on a garbage binary list
// count, reads past the end of a truncated body, and skips one scalar for a list it does not
// know; and it misreads without any error when a comment is the last header line (the binary
// body starts a byte late), a header line has trailing blanks, the list count type is not
// uchar/uint8/uint16/int, a colour or normal has a type it does not convert, or a face property
// precedes the index list. So, in order:
//  1. Parse the header ourselves; reject unknown types, lists other than the face's vertex
//     indices (up to the end of the face element), a face property before the index list, and
//     vertices after faces.
//  2. Walk the body (binary: every record inside the file, list counts 3..65536; ascii: every
//     token a number of the right kind) and check every index and coordinate.
//  3. Give OpenMesh a canonical header describing the same bytes: types spelled its way, list
//     counts as its type of the same width, every property it need not interpret renamed so it
//     is skipped by size, comments and the elements after `face` dropped.
//  4. Require OpenMesh's vertex, face and index counts to equal the pre-scan's.
//
// OpenMesh reads PLY coordinates as float, so double coordinates lose precision beyond float's
// 24 bits. That is acceptable for rendering; a coordinate outside the float range is an error.
#include <array>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <optional>
#include <vector>

#include <sightline/error.hpp>
#include "mesh/mesh_readers_p.hpp"
#include "mesh/openmesh_importer_p.hpp"
#include "mesh/text_scan_p.hpp"

namespace sightline {
namespace {

enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class PlyFormat : std::uint8_t { Ascii, BinaryLittleEndian, BinaryBigEndian };

// How much of the file may be header before we give up looking for end_header.
constexpr std::size_t kMaxHeaderBytes = std::size_t{1} << 20;

std::optional<PlyType> parse_type(std::string_view name) {
  static constexpr std::array<std::pair<std::string_view, PlyType>, 16> kNames = {{
      {"char", PlyType::Int8},
      {"int8", PlyType::Int8},
      {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},
      {"short", PlyType::Int16},
      {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16},
      {"uint16", PlyType::UInt16},
      {"int", PlyType::Int32},
      {"int32", PlyType::Int32},
      {"uint", PlyType::UInt32},
      {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32},
      {"float32", PlyType::Float32},
      {"double", PlyType::Float64},
      {"float64", PlyType::Float64},
  }};
  for (const auto& [n, t] : kNames)
    if (n == name) return t;
  return std::nullopt;
}

std::size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8: return 1;
    case PlyType::Int16:
    case PlyType::UInt16: return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 0;
}

bool is_float(PlyType t) { return t == PlyType::Float32 || t == PlyType::Float64; }

const char* type_name(PlyType t) {
  static constexpr const char* kNames[] = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double"};
  return kNames[static_cast<int>(t)];
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;  // of the value, or of each list entry
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;  // first byte after the end_header line
  std::size_t lines = 0;        // header lines, to number ascii body lines
  std::size_t vertex_element = 0;
  std::size_t face_element = 0;
  std::array<std::size_t, 3> xyz{};  // property indices of x, y, z in the vertex element
  std::size_t index_property = 0;    // property index of the face element's vertex index list
};

[[noreturn]] void header_error(const std::string& subject, const TextScanner& scan, const std::string& what) {
  throw Error(ErrorKind::FileFormat, subject, fmt::format("header line {}: {}", scan.line(), what));
}

// "property <type> <name>" or "property list <count type> <entry type> <name>" (args after "property").
PlyProperty parse_property(const std::vector<std::string_view>& args, const std::string& subject,
                           const TextScanner& scan) {
  PlyProperty property;
  property.is_list = !args.empty() && args[0] == "list";
  if (args.size() != (property.is_list ? 4u : 2u))
    header_error(subject, scan,
                 property.is_list ? "expected 'property list <count type> <entry type> <name>'"
                                  : "expected 'property <type> <name>'");
  const std::size_t type_arg = property.is_list ? 2 : 0;
  const auto type = parse_type(args[type_arg]);
  if (!type) header_error(subject, scan, "unsupported property type " + quote_token(args[type_arg]));
  property.type = *type;
  property.name = std::string(args[type_arg + 1]);
  if (property.is_list) {
    const auto count_type = parse_type(args[1]);
    if (!count_type || is_float(*count_type))
      header_error(subject, scan, "list count type " + quote_token(args[1]) + " is not an integer type");
    property.count_type = *count_type;
  }
  return property;
}

// Reads the header line by line; syntax only (semantic checks follow in check_header).
PlyHeader parse_header(std::string_view bytes, const std::string& subject) {
  TextScanner scan(bytes.substr(0, kMaxHeaderBytes));
  auto fail = [&](const std::string& what) { header_error(subject, scan, what); };
  PlyHeader header;
  if (scan.next_on_line() != "ply" || !scan.next_on_line().empty())
    throw Error(ErrorKind::FileFormat, subject, "not a PLY file: the first line is not 'ply'");
  // Without this check a missing end_header shows up as the first body token being a bad keyword.
  if (bytes.substr(0, kMaxHeaderBytes).find("\nend_header") == std::string_view::npos)
    throw Error(ErrorKind::FileFormat, subject,
                bytes.size() > kMaxHeaderBytes ? "PLY header has no end_header line in its first 1 MiB"
                                               : "PLY header has no end_header line");
  scan.skip_line();
  bool have_format = false;
  for (;;) {
    if (scan.at_end())
      throw Error(ErrorKind::FileFormat, subject,
                  bytes.size() > kMaxHeaderBytes ? "PLY header has no end_header line in its first 1 MiB"
                                                 : "PLY header has no end_header line");
    const std::string_view keyword = scan.next_on_line();
    if (keyword == "end_header") {
      if (!scan.next_on_line().empty()) fail("unexpected text after end_header");
      break;
    }
    if (keyword == "comment" || keyword == "obj_info") {
      scan.skip_line();
      continue;
    }
    if (keyword != "format" && !have_format) fail("expected the format line before " + quote_token(keyword));
    std::vector<std::string_view> args;
    for (std::string_view t = scan.next_on_line(); !t.empty(); t = scan.next_on_line()) args.push_back(t);
    if (keyword == "format") {
      if (have_format) fail("a second format line");
      if (args.size() != 2) fail("expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      if (args[0] == "ascii")
        header.format = PlyFormat::Ascii;
      else if (args[0] == "binary_little_endian")
        header.format = PlyFormat::BinaryLittleEndian;
      else if (args[0] == "binary_big_endian")
        header.format = PlyFormat::BinaryBigEndian;
      else
        fail("unknown format " + quote_token(args[0]));
      if (args[1] != "1.0" && args[1] != "1") fail("unsupported PLY version " + quote_token(args[1]));
      have_format = true;
    } else if (keyword == "element") {
      std::int64_t count = 0;
      if (args.size() != 2 || !parse_int64(args[1], count) || count < 0) fail("expected 'element <name> <count>'");
      for (const PlyElement& e : header.elements)
        if (e.name == args[0]) fail("a second element named " + quote_token(args[0]));
      header.elements.push_back({std::string(args[0]), static_cast<std::uint64_t>(count), {}});
    } else if (keyword == "property") {
      if (header.elements.empty()) fail("property before any element");
      PlyProperty property = parse_property(args, subject, scan);
      for (const PlyProperty& p : header.elements.back().properties)
        if (p.name == property.name) fail("a second property named " + quote_token(property.name));
      header.elements.back().properties.push_back(std::move(property));
    } else {
      fail("unknown header keyword " + quote_token(keyword));
    }
    scan.skip_line();
  }
  if (!have_format) throw Error(ErrorKind::FileFormat, subject, "PLY header has no format line");
  header.lines = scan.line();
  scan.skip_line();
  header.body_offset = scan.offset();
  return header;
}

std::optional<std::size_t> find_element(const PlyHeader& header, std::string_view name) {
  for (std::size_t i = 0; i < header.elements.size(); ++i)
    if (header.elements[i].name == name) return i;
  return std::nullopt;
}

std::optional<std::size_t> find_property(const PlyElement& element, std::string_view name) {
  for (std::size_t i = 0; i < element.properties.size(); ++i)
    if (element.properties[i].name == name) return i;
  return std::nullopt;
}

// What we need, and what OpenMesh can read: vertex x/y/z as float or double, a face list of
// integer vertex indices, no other lists up to the face element, vertices before faces.
void check_header(PlyHeader& header, const std::string& subject) {
  const auto vertex = find_element(header, "vertex");
  if (!vertex) throw Error(ErrorKind::FileFormat, subject, "PLY header has no 'vertex' element");
  const auto face = find_element(header, "face");
  if (!face) throw Error(ErrorKind::FileFormat, subject, "mesh has no faces: the PLY header has no 'face' element");
  if (header.elements[*face].count == 0) throw Error(ErrorKind::FileFormat, subject, "mesh has no faces");
  if (*face < *vertex)
    throw Error(ErrorKind::FileFormat, subject, "the 'face' element comes before the 'vertex' element (not supported)");
  header.vertex_element = *vertex;
  header.face_element = *face;

  const PlyElement& v = header.elements[*vertex];
  for (int axis = 0; axis < 3; ++axis) {
    const char* name = axis == 0 ? "x" : axis == 1 ? "y" : "z";
    const auto p = find_property(v, name);
    if (!p) throw Error(ErrorKind::FileFormat, subject, fmt::format("vertex element has no '{}' property", name));
    if (v.properties[*p].is_list || !is_float(v.properties[*p].type))
      throw Error(ErrorKind::FileFormat, subject, fmt::format("vertex property '{}' must be float or double", name));
    header.xyz[static_cast<std::size_t>(axis)] = *p;
  }

  const PlyElement& f = header.elements[*face];
  auto indices = find_property(f, "vertex_indices");
  if (!indices) indices = find_property(f, "vertex_index");
  if (!indices || !f.properties[*indices].is_list)
    throw Error(ErrorKind::FileFormat, subject, "face element has no 'vertex_indices' list");
  if (is_float(f.properties[*indices].type))
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("face vertex indices are {}, not an integer type", type_name(f.properties[*indices].type)));
  header.index_property = *indices;
  if (*indices != 0)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("face property '{}' comes before the vertex index list (not supported: OpenMesh's "
                            "PLY reader then misreads every face)",
                            f.properties[0].name));

  // Up to the face element OpenMesh reads every record, and it can skip scalars only.
  for (std::size_t e = 0; e <= *face; ++e) {
    const PlyElement& element = header.elements[e];
    for (std::size_t p = 0; p < element.properties.size(); ++p)
      if (element.properties[p].is_list && !(e == *face && p == *indices))
        throw Error(ErrorKind::FileFormat, subject,
                    fmt::format("list property '{}' of element '{}' is not supported (OpenMesh's PLY "
                                "reader cannot skip lists)",
                                element.properties[p].name, element.name));
    // OpenMesh loops over every record, even of an element without properties.
    if (element.properties.empty() && element.count > 0)
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("element '{}' declares {} records but no properties", element.name, element.count));
    // OpenMesh counts records in unsigned int.
    if (element.count >= kMaxVerticesPerMesh)
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("element '{}' declares {} records, more than the {} accepted", element.name,
                              element.count, kMaxVerticesPerMesh - 1));
  }
  if (f.count > kMaxTrianglesPerScene)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("declares {} faces, more than the {} accepted", f.count, kMaxTrianglesPerScene));
}

// The header OpenMesh is given (see the top of this file). Its property names are ours, its
// records byte-for-byte the file's.
std::string canonical_header(const PlyHeader& header) {
  static constexpr const char* kFormats[] = {"ascii", "binary_little_endian", "binary_big_endian"};
  std::string out = fmt::format("ply\nformat {} 1.0\n", kFormats[static_cast<int>(header.format)]);
  for (std::size_t e = 0; e <= header.face_element; ++e) {
    const PlyElement& element = header.elements[e];
    const bool is_vertex = e == header.vertex_element, is_face = e == header.face_element;
    out += fmt::format("element {} {}\n",
                       is_vertex ? "vertex"
                       : is_face ? "face"
                                 : fmt::format("skip{}", e),
                       element.count);
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      if (is_face && p == header.index_property) {
        // Same width, OpenMesh's spelling; counts are 3..65536 (checked), the same in any of them.
        const std::size_t width = type_size(property.count_type);
        out += fmt::format("property list {} {} vertex_indices\n",
                           width == 1   ? "uchar"
                           : width == 2 ? "uint16"
                                        : "int",
                           type_name(property.type));
        continue;
      }
      const char* name = nullptr;
      for (std::size_t axis = 0; axis < 3; ++axis)
        if (is_vertex && p == header.xyz[axis]) name = axis == 0 ? "x" : axis == 1 ? "y" : "z";
      // Any other name OpenMesh does not know, so it skips the value by its size.
      out += name ? fmt::format("property {} {}\n", type_name(property.type), name)
                  : fmt::format("property {} skip{}\n", type_name(property.type), p);
    }
  }
  out += "end_header\n";
  return out;
}

// Binary scalars in the file's byte order.
class BinaryReader {
 public:
  BinaryReader(std::string_view bytes, bool big_endian) : bytes_(bytes), big_endian_(big_endian) {}

  std::int64_t integer(std::size_t offset, PlyType t) const {
    const std::uint64_t bits = load(offset, type_size(t));
    switch (t) {
      case PlyType::Int8: return static_cast<std::int8_t>(bits);
      case PlyType::Int16: return static_cast<std::int16_t>(bits);
      case PlyType::Int32: return static_cast<std::int32_t>(bits);
      default: return static_cast<std::int64_t>(bits);
    }
  }

  double number(std::size_t offset, PlyType t) const {
    if (t == PlyType::Float32) {
      const auto bits = static_cast<std::uint32_t>(load(offset, 4));
      float f;
      std::memcpy(&f, &bits, 4);
      return f;
    }
    if (t == PlyType::Float64) {
      const std::uint64_t bits = load(offset, 8);
      double d;
      std::memcpy(&d, &bits, 8);
      return d;
    }
    return static_cast<double>(integer(offset, t));
  }

 private:
  std::uint64_t load(std::size_t offset, std::size_t size) const {
    std::uint64_t bits = 0;
    for (std::size_t i = 0; i < size; ++i) {
      const auto byte = static_cast<unsigned char>(bytes_[offset + (big_endian_ ? i : size - 1 - i)]);
      bits = bits << 8 | byte;
    }
    return bits;
  }

  std::string_view bytes_;
  bool big_endian_;
};

const char* non_finite_name(double v) { return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"); }

void check_coordinate(double value, std::uint64_t vertex, const std::string& subject, const std::string& where) {
  if (!std::isfinite(value))
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("{}vertex {} has a non-finite coordinate ({})", where, vertex, non_finite_name(value)));
  if (std::abs(value) > FLT_MAX)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("{}vertex {} coordinate {} is outside the float range (OpenMesh reads PLY "
                            "coordinates as float)",
                            where, vertex, value));
}

std::string record_noun(const PlyHeader& header, std::size_t element) {
  if (element == header.vertex_element) return "vertex";
  if (element == header.face_element) return "face";
  return fmt::format("'{}' record", header.elements[element].name);
}

// Counts the face list entries, so the caller can compare them with what OpenMesh returns.
struct BodyScan {
  std::uint64_t corners = 0;
};

void check_face_degree(std::int64_t degree, std::uint64_t face, const std::string& subject, const std::string& where) {
  if (degree < 3)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("{}face {} has {} vertices (at least 3 needed)", where, face, degree));
  if (static_cast<std::uint64_t>(degree) > kMaxFaceDegree)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("{}face {} has a vertex count of {} (at most {}): the data is corrupt", where, face, degree,
                            kMaxFaceDegree));
}

void check_vertex_index(std::int64_t index, std::uint64_t face, std::uint64_t vertices, const std::string& subject,
                        const std::string& where) {
  if (index < 0 || static_cast<std::uint64_t>(index) >= vertices)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("{}face {} uses vertex {} (mesh has {})", where, face, index, vertices));
}

[[noreturn]] void throw_truncated(const PlyHeader& header, std::size_t element, std::uint64_t record,
                                  std::size_t file_size, const std::string& subject) {
  throw Error(ErrorKind::FileFormat, subject,
              fmt::format("truncated: {} {} of {} ends past the end of the file (byte {})",
                          record_noun(header, element), record, header.elements[element].count, file_size));
}

// Walks the binary body up to the end of the face element: every record must lie inside the
// file, every face list count be sane, every index in range, every coordinate finite.
BodyScan walk_binary(const PlyHeader& header, std::string_view bytes, const std::string& subject) {
  const BinaryReader in(bytes, header.format == PlyFormat::BinaryBigEndian);
  const std::uint64_t vertices = header.elements[header.vertex_element].count;
  const std::size_t size = bytes.size();
  std::size_t offset = header.body_offset;
  BodyScan scan;
  auto truncated = [&](std::size_t element, std::uint64_t record) {
    throw_truncated(header, element, record, size, subject);
  };
  for (std::size_t e = 0; e < header.face_element; ++e) {
    // Fixed-size records (no lists before the face element).
    const PlyElement& element = header.elements[e];
    std::size_t record_bytes = 0;
    std::vector<std::size_t> starts;
    for (const PlyProperty& p : element.properties) {
      starts.push_back(record_bytes);
      record_bytes += type_size(p.type);
    }
    if (record_bytes > 0 && element.count > (size - offset) / record_bytes)
      truncated(e, (size - offset) / record_bytes);
    if (e == header.vertex_element)
      for (std::uint64_t v = 0; v < element.count; ++v)
        for (const std::size_t p : header.xyz)
          check_coordinate(in.number(offset + v * record_bytes + starts[p], element.properties[p].type), v, subject,
                           "");
    offset += static_cast<std::size_t>(element.count) * record_bytes;
  }

  const PlyElement& faces = header.elements[header.face_element];
  for (std::uint64_t f = 0; f < faces.count; ++f) {
    for (std::size_t p = 0; p < faces.properties.size(); ++p) {
      const PlyProperty& property = faces.properties[p];
      if (p != header.index_property) {
        if (type_size(property.type) > size - offset) truncated(header.face_element, f);
        offset += type_size(property.type);
        continue;
      }
      if (type_size(property.count_type) > size - offset) truncated(header.face_element, f);
      const std::int64_t degree = in.integer(offset, property.count_type);
      offset += type_size(property.count_type);
      check_face_degree(degree, f, subject, "");
      const std::size_t entry = type_size(property.type);
      if (static_cast<std::size_t>(degree) > (size - offset) / entry) truncated(header.face_element, f);
      for (std::int64_t k = 0; k < degree; ++k, offset += entry)
        check_vertex_index(in.integer(offset, property.type), f, vertices, subject, "");
      scan.corners += static_cast<std::uint64_t>(degree);
    }
  }
  return scan;
}

bool fits_integer_type(std::int64_t v, PlyType t) {
  switch (t) {
    case PlyType::Int8: return v >= INT8_MIN && v <= INT8_MAX;
    case PlyType::UInt8: return v >= 0 && v <= UINT8_MAX;
    case PlyType::Int16: return v >= INT16_MIN && v <= INT16_MAX;
    case PlyType::UInt16: return v >= 0 && v <= UINT16_MAX;
    case PlyType::Int32: return v >= INT32_MIN && v <= INT32_MAX;
    case PlyType::UInt32: return v >= 0 && v <= UINT32_MAX;
    default: return true;
  }
}

// Walks the ascii body token by token up to the end of the face element, as OpenMesh reads it.
BodyScan walk_ascii(const PlyHeader& header, std::string_view bytes, const std::string& subject) {
  TextScanner scan(bytes.substr(header.body_offset));
  const std::uint64_t vertices = header.elements[header.vertex_element].count;
  BodyScan result;
  auto where = [&] { return fmt::format("line {}: ", header.lines + scan.line()); };
  for (std::size_t e = 0; e <= header.face_element; ++e) {
    const PlyElement& element = header.elements[e];
    for (std::uint64_t r = 0; r < element.count; ++r) {
      auto next = [&] {
        const std::string_view token = scan.next();
        if (token.empty())
          throw Error(ErrorKind::FileFormat, subject,
                      fmt::format("truncated: the file ends in {} {} of {}", record_noun(header, e), r, element.count));
        return token;
      };
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (e == header.face_element && p == header.index_property) {
          std::int64_t degree = 0;
          const std::string_view count_token = next();
          if (!parse_int64(count_token, degree))
            throw Error(ErrorKind::FileFormat, subject,
                        where() + fmt::format("face {}: expected a vertex count, got {}", r, quote_token(count_token)));
          if (!fits_integer_type(degree, property.count_type))
            throw Error(ErrorKind::FileFormat, subject,
                        where() + fmt::format("face {}: vertex count {} does not fit the list's count type {}", r, degree,
                                              type_name(property.count_type)));
          check_face_degree(degree, r, subject, where());
          for (std::int64_t k = 0; k < degree; ++k) {
            const std::string_view token = next();
            std::int64_t index = 0;
            if (!parse_int64(token, index))
              throw Error(ErrorKind::FileFormat, subject,
                          where() + fmt::format("face {}: expected a vertex index, got {}", r, quote_token(token)));
            check_vertex_index(index, r, vertices, subject, where());
          }
          result.corners += static_cast<std::uint64_t>(degree);
          continue;
        }
        const std::string_view token = next();
        double value = 0;
        std::int64_t integer = 0;
        if (is_float(property.type) ? !parse_double(token, value) : !parse_int64(token, integer))
          throw Error(
              ErrorKind::FileFormat, subject,
              where() + fmt::format("{} {} property '{}': expected {} number, got {}", record_noun(header, e), r,
                                    property.name, is_float(property.type) ? "a" : "an integer", quote_token(token)));
        if (e == header.vertex_element && (p == header.xyz[0] || p == header.xyz[1] || p == header.xyz[2]))
          check_coordinate(value, r, subject, where());
      }
      // A record is a line: values left on it mean the header's properties do not match the file
      // (read on, they would shift into the next records).
      if (const std::string_view extra = scan.next_on_line(); !extra.empty())
        throw Error(ErrorKind::FileFormat, subject,
                    where() + fmt::format("{} {} has more values than the {} properties the header declares (next: {})",
                                          record_noun(header, e), r, element.properties.size(), quote_token(extra)));
    }
  }
  // When the faces are the last element, anything but blanks after them means the header's
  // counts are wrong (the faces past them would be lost).
  if (header.face_element + 1 == header.elements.size() && !scan.at_end())
    throw Error(ErrorKind::FileFormat, subject,
                where() + fmt::format("more data after the {} faces the header declares (its counts do not match the file)",
                                      header.elements[header.face_element].count));
  return result;
}

}  // namespace

MeshData read_ply(std::string& bytes, const std::string& subject) {
  // Pre-scan: header, then the whole body up to the faces.
  PlyHeader header = parse_header(bytes, subject);
  check_header(header, subject);
  const BodyScan scan =
      header.format == PlyFormat::Ascii ? walk_ascii(header, bytes, subject) : walk_binary(header, bytes, subject);

  // OpenMesh reads the same bytes behind a header it parses correctly. It is written over the
  // end of the original header when it fits, so the body is not copied; it fits unless the
  // original is as terse and has short property names we rename.
  const std::string canonical = canonical_header(header);
  std::string_view stream = bytes;
  if (canonical.size() <= header.body_offset) {
    const std::size_t start = header.body_offset - canonical.size();
    bytes.replace(start, canonical.size(), canonical);
    stream.remove_prefix(start);
  } else {
    bytes.replace(0, header.body_offset, canonical);
    stream = bytes;
  }
  MeshData mesh = read_with_openmesh(stream, "ply", subject);
  mesh.format = header.format == PlyFormat::Ascii                ? "ply-ascii"
                : header.format == PlyFormat::BinaryLittleEndian ? "ply-binary-le"
                                                                 : "ply-binary-be";

  // OpenMesh must have seen exactly what the pre-scan saw.
  const std::uint64_t vertices = header.elements[header.vertex_element].count;
  const std::uint64_t faces = header.elements[header.face_element].count;
  if (mesh.positions.size() != vertices || mesh.face_count() != faces || mesh.face_indices.size() != scan.corners)
    throw Error(
        ErrorKind::FileFormat, subject,
        fmt::format("OpenMesh's PLY reader returned {} vertices and {} faces ({} indices), the file "
                    "has {} vertices and {} faces ({} indices)",
                    mesh.positions.size(), mesh.face_count(), mesh.face_indices.size(), vertices, faces, scan.corners));
  return mesh;
}

}  // namespace sightline
