// Wavefront OBJ reader: positions (`v`) and polygon faces (`f`), every face kept as written.
//
// Our own reader, not OpenMesh's: OpenMesh's OBJ reader removes repeated vertices inside a face and
// drops faces left with fewer than three distinct vertices, which would shift every later
// primitive id. Supported: `v x y z [w]` (w and trailing vertex colours ignored), `f` with `v`,
// `v/vt`, `v//vn` and `v/vt/vn` references, negative (relative) indices, `\` line continuation and
// `#` comments. Every other statement (vt, vn, g, o, s, usemtl, mtllib, l, p, ...) is skipped.
#include <cmath>
#include <fmt/format.h>

#include <sightline/error.hpp>
#include "mesh/mesh_readers_p.hpp"
#include "mesh/text_scan_p.hpp"

namespace sightline {
namespace {

struct ObjParser {
  TextScanner scan;
  const std::string& subject;
  MeshData mesh;
  std::vector<std::size_t> face_lines;  // line of each face, for index-range errors
  std::size_t triangles = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(ErrorKind::FileFormat, subject, fmt::format("line {}: {}", scan.line(), what));
  }

  // `v x y z [w]`, possibly followed by r g b colours: 3 to 7 numbers, the first three kept.
  void read_vertex() {
    double values[3] = {0, 0, 0};
    int count = 0;
    for (std::string_view token = scan.next_on_line(); !token.empty(); token = scan.next_on_line()) {
      double value = 0;
      if (!parse_double(token, value)) fail("expected a number, got " + quote_token(token));
      if (count < 3) {
        if (!std::isfinite(value)) fail("non-finite coordinate " + quote_token(token));
        values[count] = value;
      }
      ++count;
    }
    if (count < 3 || count > 7) fail(fmt::format("vertex has {} numbers (expected x y z [w])", count));
    if (mesh.positions.size() + 1 >= kMaxVerticesPerMesh)
      fail(fmt::format("more than {} vertices", kMaxVerticesPerMesh - 1));
    mesh.positions.push_back({values[0], values[1], values[2]});
  }

  // One face corner: `v`, `v/vt`, `v//vn` or `v/vt/vn`; returns the 0-based position index.
  std::uint32_t read_corner(std::string_view token) {
    const std::size_t slash = token.find('/');
    std::int64_t index = 0;
    if (!parse_int64(token.substr(0, slash), index)) fail("bad face vertex " + quote_token(token));
    if (slash != std::string_view::npos) {
      // The texture and normal parts must be integers or empty, and at most two of them.
      std::string_view rest = token.substr(slash + 1);
      const std::size_t slash2 = rest.find('/');
      std::int64_t ignored = 0;
      const std::string_view vt = rest.substr(0, slash2);
      const std::string_view vn = slash2 == std::string_view::npos ? std::string_view{} : rest.substr(slash2 + 1);
      if ((!vt.empty() && !parse_int64(vt, ignored)) || (!vn.empty() && !parse_int64(vn, ignored)) ||
          (slash2 != std::string_view::npos && vn.empty() && vt.empty()))
        fail("bad face vertex " + quote_token(token));
    }
    if (index == 0) fail("vertex index 0 is invalid (OBJ indices start at 1)");
    const auto count = static_cast<std::int64_t>(mesh.positions.size());
    // Negative indices count back from the last vertex read so far.
    const std::int64_t resolved = index > 0 ? index - 1 : count + index;
    if (resolved < 0)
      fail(fmt::format("relative vertex index {} points before the first vertex ({} read so far)", index, count));
    if (resolved >= static_cast<std::int64_t>(kMaxVerticesPerMesh))
      fail(fmt::format("vertex index {} is out of range", index));
    return static_cast<std::uint32_t>(resolved);
  }

  void read_face() {
    const std::size_t start = mesh.face_indices.size();
    for (std::string_view token = scan.next_on_line(); !token.empty(); token = scan.next_on_line())
      mesh.face_indices.push_back(read_corner(token));
    const std::size_t degree = mesh.face_indices.size() - start;
    if (degree < 3) fail(fmt::format("face {} has {} vertices (at least 3 needed)", mesh.face_count(), degree));
    if (degree > kMaxFaceDegree) fail(fmt::format("face has {} vertices (at most {})", degree, kMaxFaceDegree));
    triangles += degree - 2;
    if (triangles > kMaxTrianglesPerScene) fail(fmt::format("more than {} triangles", kMaxTrianglesPerScene));
    mesh.face_starts.push_back(static_cast<std::uint32_t>(mesh.face_indices.size()));
    face_lines.push_back(scan.line());
  }

  // Positive indices may refer to vertices defined later, so the range is checked at the end.
  void check_index_range() const {
    const std::size_t count = mesh.positions.size();
    for (std::size_t f = 0; f < mesh.face_count(); ++f)
      for (std::uint32_t k = mesh.face_starts[f]; k < mesh.face_starts[f + 1]; ++k)
        if (mesh.face_indices[k] >= count)
          throw Error(ErrorKind::FileFormat, subject,
                      fmt::format("line {}: face {} uses vertex {} (mesh has {})", face_lines[f], f,
                                  std::size_t{mesh.face_indices[k]} + 1, count));
  }
};

}  // namespace

MeshData read_obj(std::string_view text, const std::string& subject) {
  if (const char* why = encoding_error(text); *why) throw Error(ErrorKind::FileFormat, subject, why);
  text = without_utf8_bom(text);
  ObjParser parser{TextScanner(text, {.comment = '#', .line_continuation = true}), subject, {}, {}, 0};
  parser.mesh.format = "obj";
  parser.mesh.face_starts.push_back(0);
  TextScanner& scan = parser.scan;
  while (!scan.at_end()) {
    const std::string_view keyword = scan.next_on_line();
    if (keyword == "v")
      parser.read_vertex();
    else if (keyword == "f")
      parser.read_face();
    scan.skip_line();
  }
  parser.check_index_range();
  return std::move(parser.mesh);
}

}  // namespace sightline
