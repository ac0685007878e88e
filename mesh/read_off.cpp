// OFF reader (Geomview Object File Format, ASCII): "OFF", counts "V F [E]", V vertex lines, F face
// lines "n i0 .. i(n-1) [colour]". Optional C/N/ST prefixes (vertex colours, normals, texture
// coordinates) are accepted and their extra numbers ignored; `#` starts a comment.
//
// Our own reader, not OpenMesh's. OpenMesh's OFF reader passes faces to the importer verbatim
// (repeated vertices included), but it alters valid files without any error: a `#` comment line
// makes it read garbage counts, counts on the "OFF" line ("OFF 8 6 0") become 0 and 0, and a face
// colour in a plain OFF file is read as the next face's vertex count, after which every face is
// wrong (see OffReader.OpenMeshMisreadsOffComments and ...FaceColours in tests/mesh/read_off_test.cpp).
// Detecting all of that takes a full parse, so this reader is that parse. Records are read one
// per line, as every OFF writer we know writes them; that is what makes face colours unambiguous.
#include <cmath>
#include <fmt/format.h>

#include <sightline/error.hpp>
#include "mesh/mesh_readers_p.hpp"
#include "mesh/text_scan_p.hpp"

namespace sightline {
namespace {

class OffParser {
 public:
  OffParser(std::string_view text, const std::string& subject)
      : text_size_(text.size()), scan_(text, {.comment = '#'}), subject_(subject) {}

  MeshData parse() {
    read_header();
    MeshData mesh;
    mesh.format = "off";
    mesh.positions.reserve(vertex_count_);
    mesh.face_starts.reserve(face_count_ + 1);
    mesh.face_starts.push_back(0);
    for (std::size_t v = 0; v < vertex_count_; ++v) mesh.positions.push_back(read_vertex(v));
    std::size_t triangles = 0;
    for (std::size_t f = 0; f < face_count_; ++f) {
      read_face(f, mesh);
      triangles += mesh.face_starts[f + 1] - mesh.face_starts[f] - 2;
      if (triangles > kMaxTrianglesPerScene) fail(fmt::format("more than {} triangles", kMaxTrianglesPerScene));
    }
    // More records than the header declares: its counts are wrong, and the faces past them lost.
    if (!scan_.at_end())
      fail(fmt::format("more data after the {} faces the header declares (its counts do not match the file)", face_count_));
    return mesh;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(ErrorKind::FileFormat, subject_, fmt::format("line {}: {}", scan_.line(), what));
  }

  // The first token on the next non-blank line; "truncated" when the file ends before it.
  std::string_view first_token_of_record(const char* what, std::size_t index, std::size_t count) {
    if (scan_.at_end())
      throw Error(ErrorKind::FileFormat, subject_,
                  fmt::format("truncated: the file ends before {} {} of {}", what, index, count));
    return scan_.next_on_line();
  }

  std::uint64_t read_count(std::string_view token, const char* what) {
    std::int64_t value = 0;
    if (!parse_int64(token, value) || value < 0)
      fail(fmt::format("expected the number of {}, got {}", what, quote_token(token)));
    return static_cast<std::uint64_t>(value);
  }

  // "[ST][C][N]OFF" then "V F [E]", on the same line or the next.
  void read_header() {
    const std::string_view keyword = scan_.at_end() ? std::string_view{} : scan_.next_on_line();
    const bool is_off = keyword.size() >= 3 && keyword.substr(keyword.size() - 3) == "OFF";
    const std::string_view prefix = is_off ? keyword.substr(0, keyword.size() - 3) : std::string_view{};
    if (!is_off || (prefix != "" && prefix != "C" && prefix != "N" && prefix != "CN" && prefix != "ST" &&
                    prefix != "STC" && prefix != "STN" && prefix != "STCN")) {
      if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos)
        fail(fmt::format("{} (vertices of dimension other than 3) is not supported", quote_token(keyword)));
      fail(fmt::format("not an OFF file: expected 'OFF' as the first token, got {}", quote_token(keyword)));
    }
    std::string_view token = scan_.next_on_line();
    if (token == "BINARY") fail("binary OFF is not supported");
    if (token.empty()) {
      scan_.skip_line();
      token = scan_.at_end() ? std::string_view{} : scan_.next_on_line();
    }
    vertex_count_ = read_count(token, "vertices");
    face_count_ = read_count(scan_.next_on_line(), "faces");
    const std::string_view edges = scan_.next_on_line();  // optional and unused
    if (!edges.empty()) read_count(edges, "edges");
    scan_.skip_line();

    // Declared counts against the file size: "0 0 0\n" and "3 0 1 2\n" are the shortest records.
    const std::uint64_t remaining = text_size_ - scan_.offset();
    check_declared_count(vertex_count_, 6, remaining, "vertices", subject_);
    check_declared_count(face_count_, 8, remaining, "faces", subject_);
    if (vertex_count_ >= kMaxVerticesPerMesh)
      fail(fmt::format("declares {} vertices, more than the {} accepted", vertex_count_, kMaxVerticesPerMesh - 1));
  }

  // "x y z [normal, colour, texture coordinates]": the extra numbers are ignored.
  glm::dvec3 read_vertex(std::size_t v) {
    double xyz[3] = {0, 0, 0};
    std::size_t numbers = 0;
    for (std::string_view token = first_token_of_record("vertex", v, vertex_count_); !token.empty();
         token = scan_.next_on_line(), ++numbers) {
      double value = 0;
      if (!parse_double(token, value)) fail(fmt::format("vertex {}: expected a number, got {}", v, quote_token(token)));
      if (numbers < 3) xyz[numbers] = value;
    }
    if (numbers < 3) fail(fmt::format("vertex {} has {} coordinates (expected x y z)", v, numbers));
    for (const double c : xyz)
      if (!std::isfinite(c))
        fail(fmt::format("vertex {} has a non-finite coordinate ({})", v,
                         std::isnan(c) ? "nan"
                         : c > 0       ? "inf"
                                       : "-inf"));
    scan_.skip_line();
    return {xyz[0], xyz[1], xyz[2]};
  }

  // "n i0 .. i(n-1) [colour]": the colour numbers are ignored.
  void read_face(std::size_t f, MeshData& mesh) {
    const std::string_view count_token = first_token_of_record("face", f, face_count_);
    std::int64_t degree = 0;
    if (!parse_int64(count_token, degree))
      fail(fmt::format("face {}: expected a vertex count, got {}", f, quote_token(count_token)));
    if (degree < 3) fail(fmt::format("face {} has {} vertices (at least 3 needed)", f, degree));
    if (static_cast<std::uint64_t>(degree) > kMaxFaceDegree)
      fail(fmt::format("face {} has {} vertices (at most {})", f, degree, kMaxFaceDegree));
    for (std::int64_t k = 0; k < degree; ++k) {
      const std::string_view token = scan_.next_on_line();
      std::int64_t index = 0;
      if (token.empty()) fail(fmt::format("face {} lists {} of its {} vertices", f, k, degree));
      if (!parse_int64(token, index))
        fail(fmt::format("face {}: expected a vertex index, got {}", f, quote_token(token)));
      if (index < 0 || static_cast<std::uint64_t>(index) >= vertex_count_)
        fail(fmt::format("face {} uses vertex {} (mesh has {})", f, index, vertex_count_));
      mesh.face_indices.push_back(static_cast<std::uint32_t>(index));
    }
    for (std::string_view token = scan_.next_on_line(); !token.empty(); token = scan_.next_on_line()) {
      double ignored = 0;
      if (!parse_double(token, ignored))
        fail(fmt::format("face {}: expected colour numbers after the indices, got {}", f, quote_token(token)));
    }
    scan_.skip_line();
    mesh.face_starts.push_back(static_cast<std::uint32_t>(mesh.face_indices.size()));
  }

  std::size_t text_size_;
  TextScanner scan_;
  const std::string& subject_;
  std::uint64_t vertex_count_ = 0;
  std::uint64_t face_count_ = 0;
};

}  // namespace

MeshData read_off(std::string_view text, const std::string& subject) {
  // Binary OFF's data would be taken for bad text: its header says what it is.
  const std::string_view first_line = text.substr(0, std::min(text.find('\n'), std::size_t{256}));
  if (first_line.find("OFF") != std::string_view::npos && first_line.find("BINARY") != std::string_view::npos)
    throw Error(ErrorKind::FileFormat, subject, "binary OFF ('OFF BINARY') is not supported; save it as text OFF");
  if (const char* why = encoding_error(text); *why) throw Error(ErrorKind::FileFormat, subject, why);
  return OffParser(without_utf8_bom(text), subject).parse();
}

}  // namespace sightline
