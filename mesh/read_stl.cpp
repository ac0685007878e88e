// STL reader, binary and ASCII. Facets become faces in file order; exactly equal positions are
// merged into one vertex (MeshData::welded_positions), so shared edges are shared indices.
//
// Our own reader, not OpenMesh's: OpenMesh's STL reader welds vertices and then drops facets that
// became degenerate, which would shift every later primitive id. Here no facet is ever dropped,
// even one whose corners merge into fewer than three distinct vertices.
//
// Binary or ASCII: a file is binary when its size is exactly 84 + 50 * (the uint32 at byte 80),
// whatever its header says; many binary exporters begin the 80-byte header with "solid". Otherwise
// it is ASCII when it begins with "solid" and the next line starts a facet or ends the solid.
#include <cctype>
#include <cmath>
#include <cstring>
#include <fmt/format.h>

#include <sightline/error.hpp>
#include "mesh/mesh_readers_p.hpp"
#include "mesh/text_scan_p.hpp"

namespace sightline {
namespace {

constexpr std::size_t kBinaryHeaderBytes = 84;  // 80-byte header + uint32 facet count
constexpr std::size_t kBinaryFacetBytes = 50;   // normal, 3 corners (float32 x 12), uint16 attribute

std::uint32_t load_u32_le(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24;
}

float load_f32_le(const char* p) {
  const std::uint32_t bits = load_u32_le(p);
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

// Gives each distinct position one index, in order of first appearance: an open-addressing hash
// table of indices into `positions`. -0.0 and +0.0 are the same position.
class PositionWelder {
 public:
  PositionWelder(std::vector<glm::dvec3>& positions, std::size_t expected) : positions_(positions) {
    std::size_t capacity = 64;
    while (capacity < 2 * expected) capacity *= 2;
    table_.assign(capacity, kEmpty);
  }

  std::uint32_t index_of(glm::dvec3 p) {
    p += glm::dvec3(0.0);  // -0.0 + 0.0 == +0.0: one key for both zeros
    if (2 * (positions_.size() + 1) > table_.size()) grow();
    const std::size_t mask = table_.size() - 1;
    for (std::size_t slot = hash(p) & mask;; slot = (slot + 1) & mask) {
      const std::uint32_t index = table_[slot];
      if (index == kEmpty) {
        table_[slot] = static_cast<std::uint32_t>(positions_.size());
        positions_.push_back(p);
        return table_[slot];
      }
      if (positions_[index] == p) return index;
    }
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;

  static std::size_t hash(const glm::dvec3& p) {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (int i = 0; i < 3; ++i) {
      std::uint64_t bits;
      std::memcpy(&bits, &p[i], 8);
      h = (h ^ bits) * 0xBF58476D1CE4E5B9ull;
      h ^= h >> 31;
    }
    return static_cast<std::size_t>(h);
  }

  void grow() {
    std::vector<std::uint32_t> old;
    old.swap(table_);
    table_.assign(old.size() * 2, kEmpty);
    const std::size_t mask = table_.size() - 1;
    for (const std::uint32_t index : old) {
      if (index == kEmpty) continue;
      std::size_t slot = hash(positions_[index]) & mask;
      while (table_[slot] != kEmpty) slot = (slot + 1) & mask;
      table_[slot] = index;
    }
  }

  std::vector<glm::dvec3>& positions_;
  std::vector<std::uint32_t> table_;
};

const char* non_finite_name(double v) { return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"); }

MeshData read_binary(std::string_view bytes, std::uint32_t facets, const std::string& subject) {
  MeshData mesh;
  mesh.format = "stl-binary";
  mesh.welded_positions = true;
  mesh.face_indices.reserve(std::size_t{facets} * 3);
  mesh.face_starts.reserve(std::size_t{facets} + 1);
  mesh.face_starts.push_back(0);
  PositionWelder welder(mesh.positions, facets);
  for (std::size_t f = 0; f < facets; ++f) {
    const char* corner = bytes.data() + kBinaryHeaderBytes + f * kBinaryFacetBytes + 12;  // skip the normal
    for (int c = 0; c < 3; ++c, corner += 12) {
      const glm::dvec3 p(load_f32_le(corner), load_f32_le(corner + 4), load_f32_le(corner + 8));
      for (int i = 0; i < 3; ++i)
        if (!std::isfinite(p[i]))
          throw Error(ErrorKind::FileFormat, subject,
                      fmt::format("facet {} vertex {} has a non-finite coordinate ({})", f, c, non_finite_name(p[i])));
      mesh.face_indices.push_back(welder.index_of(p));
    }
    mesh.face_starts.push_back(static_cast<std::uint32_t>(mesh.face_indices.size()));
  }
  return mesh;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

bool starts_with_solid(std::string_view bytes) {
  TextScanner scan(bytes.substr(0, 4096));
  return iequals(scan.next_on_line(), "solid");
}

// True for "solid <name>" followed by a facet or the end of the solid.
bool looks_like_ascii(std::string_view bytes) {
  TextScanner scan(bytes.substr(0, 4096));
  if (!iequals(scan.next_on_line(), "solid")) return false;
  scan.skip_line();
  const std::string_view next = scan.next();
  return iequals(next, "facet") || iequals(next, "endsolid");
}

class AsciiParser {
 public:
  AsciiParser(std::string_view text, const std::string& subject) : scan_(text), subject_(subject) {}

  MeshData parse() {
    MeshData mesh;
    mesh.format = "stl-ascii";
    mesh.welded_positions = true;
    mesh.face_starts.push_back(0);
    PositionWelder welder(mesh.positions, 1024);
    std::size_t triangles = 0;
    // Solids: "solid name" facets... "endsolid name", possibly several in one file.
    do {
      expect("solid");
      scan_.skip_line();  // the name
      for (std::string_view token = scan_.next(); !iequals(token, "endsolid"); token = scan_.next()) {
        if (!iequals(token, "facet")) unexpected(token, "'facet' or 'endsolid'");
        read_facet(mesh, welder);
        triangles += mesh.face_starts.back() - mesh.face_starts[mesh.face_starts.size() - 2] - 2;
        if (triangles > kMaxTrianglesPerScene) fail(fmt::format("more than {} triangles", kMaxTrianglesPerScene));
      }
      scan_.skip_line();  // the name after endsolid
    } while (!scan_.at_end());
    return mesh;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(ErrorKind::FileFormat, subject_, fmt::format("line {}: {}", scan_.line(), what));
  }
  [[noreturn]] void unexpected(std::string_view token, const char* expected) const {
    fail(token.empty() ? fmt::format("unexpected end of file, expected {}", expected)
                       : fmt::format("expected {}, got {}", expected, quote_token(token)));
  }
  void expect(const char* keyword) {
    const std::string_view token = scan_.next();
    if (!iequals(token, keyword)) unexpected(token, fmt::format("'{}'", keyword).c_str());
  }
  double number() {
    const std::string_view token = scan_.next();
    double value = 0;
    if (!parse_double(token, value)) unexpected(token, "a number");
    return value;
  }

  // "facet normal nx ny nz / outer loop / vertex x y z (3 or more) / endloop / endfacet".
  void read_facet(MeshData& mesh, PositionWelder& welder) {
    expect("normal");
    for (int i = 0; i < 3; ++i) number();  // the normal is recomputed from the corners when needed
    expect("outer");
    expect("loop");
    const std::size_t facet = mesh.face_count();
    std::size_t corners = 0;
    std::string_view token = scan_.next();
    for (; iequals(token, "vertex"); token = scan_.next(), ++corners) {
      glm::dvec3 p;
      for (int i = 0; i < 3; ++i) p[i] = number();  // in order: argument evaluation order is unspecified
      for (int i = 0; i < 3; ++i)
        if (!std::isfinite(p[i]))
          fail(fmt::format("facet {} vertex {} has a non-finite coordinate ({})", facet, corners,
                           non_finite_name(p[i])));
      if (corners >= kMaxFaceDegree) fail(fmt::format("facet {} has more than {} vertices", facet, kMaxFaceDegree));
      mesh.face_indices.push_back(welder.index_of(p));
    }
    if (!iequals(token, "endloop")) unexpected(token, "'vertex' or 'endloop'");
    if (corners < 3) fail(fmt::format("facet {} has {} vertices (at least 3 needed)", facet, corners));
    expect("endfacet");
    mesh.face_starts.push_back(static_cast<std::uint32_t>(mesh.face_indices.size()));
  }

  TextScanner scan_;
  const std::string& subject_;
};

}  // namespace

MeshData read_stl(std::string_view bytes, const std::string& subject) {
  // Binary when the size matches the declared facet count exactly.
  if (bytes.size() >= kBinaryHeaderBytes) {
    const std::uint32_t facets = load_u32_le(bytes.data() + 80);
    const std::uint64_t expected = kBinaryHeaderBytes + std::uint64_t{facets} * kBinaryFacetBytes;
    if (bytes.size() == expected) {
      if (facets > kMaxTrianglesPerScene)
        throw Error(ErrorKind::FileFormat, subject,
                    fmt::format("binary STL has {} facets, more than the {} accepted", facets, kMaxTrianglesPerScene));
      return read_binary(bytes, facets, subject);
    }
    if (!looks_like_ascii(bytes)) {
      if (bytes.size() < expected)
        throw Error(ErrorKind::FileFormat, subject,
                    fmt::format("truncated: binary STL declares {} facets ({} bytes) but the file has {} bytes", facets,
                                expected, bytes.size()));
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("binary STL declares {} facets ({} bytes) but the file has {} bytes", facets, expected,
                              bytes.size()));
    }
  } else if (!looks_like_ascii(bytes)) {
    throw Error(ErrorKind::FileFormat, subject,
                starts_with_solid(bytes)
                    ? fmt::format("not an STL file: it starts with 'solid' but no 'facet' or 'endsolid' follows the first "
                                  "line, and {} bytes is too short for binary STL",
                                  bytes.size())
                    : fmt::format("not an STL file: {} bytes is too short for binary STL and it does not "
                                  "start with 'solid'",
                                  bytes.size()));
  }
  return AsciiParser(bytes, subject).parse();
}

}  // namespace sightline
