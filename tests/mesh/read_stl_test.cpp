// STL reader: ascii and binary, binary detected by size even behind a "solid" header, exactly
// equal positions merged, and every facet kept (degenerate ones too) in file order.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "mesh/mesh_file.hpp"
#include "tests/mesh/mesh_test_util.hpp"

namespace sightline {
namespace {

using testing::Bytes;
using testing::Faces;
using testing::faces_of;
using testing::TempDir;

using Facet = std::array<glm::vec3, 3>;

std::string binary_stl(const std::vector<Facet>& facets, const std::string& header = "binary stl") {
  Bytes b;
  std::string h = header;
  h.resize(80, ' ');
  b.text(h).put<std::uint32_t>(static_cast<std::uint32_t>(facets.size()));
  for (const Facet& f : facets) {
    b.put(0.0f).put(0.0f).put(1.0f);  // normal
    for (const glm::vec3& p : f) b.put(p.x).put(p.y).put(p.z);
    b.put<std::uint16_t>(0);
  }
  return b.str();
}

// Two triangles of a unit square (sharing edge 1-2), a facet collapsing to a line (corners 0, 1
// and 1 again), and a third facet on edge 1-2, which makes that edge non-manifold.
const std::vector<Facet> kFacets = {
    {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)},
    {glm::vec3(1, 0, 0), glm::vec3(1, 1, 0), glm::vec3(0, 1, 0)},
    {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 0, 0)},
    {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0.5f, 0.5f, 1)},
};
const Faces kWeldedFaces = {{0, 1, 2}, {1, 3, 2}, {0, 1, 1}, {1, 2, 4}};

void expect_known_mesh(const MeshData& mesh) {
  ASSERT_EQ(mesh.positions.size(), 5u);
  EXPECT_EQ(mesh.positions[0], glm::dvec3(0, 0, 0));
  EXPECT_EQ(mesh.positions[3], glm::dvec3(1, 1, 0));
  EXPECT_EQ(mesh.positions[4], glm::dvec3(0.5, 0.5, 1));
  EXPECT_EQ(faces_of(mesh), kWeldedFaces);
  EXPECT_TRUE(mesh.welded_positions);
}

TEST(StlReader, ReadsBinaryMergingEqualPositionsAndKeepingEveryFacet) {
  TempDir dir;
  const MeshData mesh = read_mesh_file(dir.write("m.stl", binary_stl(kFacets)));
  EXPECT_EQ(mesh.format, "stl-binary");
  expect_known_mesh(mesh);
}

TEST(StlReader, ReadsBinaryWhoseHeaderStartsWithSolid) {
  TempDir dir;
  const MeshData mesh = read_mesh_file(dir.write("m.stl", binary_stl(kFacets, "solid exported by a binary writer")));
  EXPECT_EQ(mesh.format, "stl-binary");
  expect_known_mesh(mesh);
}

TEST(StlReader, ReadsAsciiMergingEqualPositionsAndKeepingEveryFacet) {
  TempDir dir;
  std::string text = "solid square\n";
  for (const Facet& f : kFacets) {
    text += "  facet normal 0 0 1\n    outer loop\n";
    for (const glm::vec3& p : f) text += fmt::format("      vertex {} {} {}\n", p.x, p.y, p.z);
    text += "    endloop\n  endfacet\n";
  }
  text += "endsolid square\n";
  const MeshData mesh = read_mesh_file(dir.write("m.stl", text));
  EXPECT_EQ(mesh.format, "stl-ascii");
  expect_known_mesh(mesh);
}

TEST(StlReader, ReadsAsciiWithSeveralSolidsPolygonLoopsAndUppercaseKeywords) {
  TempDir dir;
  const std::string text =
      "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid a\n"
      "SOLID b\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX +0.5 1E0 -0\nENDLOOP\nENDFACET\n"
      "ENDSOLID b\n";
  const MeshData mesh = read_mesh_file(dir.write("m.stl", text));
  EXPECT_EQ(faces_of(mesh), (Faces{{0, 1, 2, 3}, {0, 1, 4}}));
  EXPECT_EQ(mesh.positions[4], glm::dvec3(0.5, 1, 0));
}

TEST(StlReader, MergesNegativeAndPositiveZero) {
  TempDir dir;
  const MeshData mesh = read_mesh_file(
      dir.write("m.stl", binary_stl({{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)},
                                     {glm::vec3(-0.0f, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}})));
  EXPECT_EQ(faces_of(mesh), (Faces{{0, 1, 2}, {0, 2, 3}}));
}

TEST(StlReader, RejectsTruncatedBinary) {
  TempDir dir;
  std::string bytes = binary_stl(kFacets);
  bytes.resize(bytes.size() - 20);
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.stl", bytes)), ErrorKind::FileFormat,
                       "truncated: binary STL declares 4 facets (284 bytes) but the file has 264 bytes");
}

TEST(StlReader, RejectsTruncatedBinaryWhoseHeaderStartsWithSolid) {
  TempDir dir;
  std::string bytes = binary_stl(kFacets, "solid but binary");
  bytes.resize(bytes.size() - 50);
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.stl", bytes)), ErrorKind::FileFormat,
                       "truncated: binary STL declares 4 facets (284 bytes)");
}

TEST(StlReader, RejectsNonFiniteBinaryCoordinate) {
  TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  SL_EXPECT_ERROR_KIND(
      read_mesh_file(dir.write("m.stl", binary_stl({kFacets[0], {glm::vec3(0), glm::vec3(nan), glm::vec3(1)}}))),
      ErrorKind::FileFormat, "facet 1 vertex 1 has a non-finite coordinate (nan)");
}

TEST(StlReader, RejectsAsciiSyntaxErrorsNamingTheLine) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(
      read_mesh_file(dir.write("m.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertx 1 0 0\n")),
      ErrorKind::FileFormat, "line 5: expected 'vertex' or 'endloop', got 'vertx'");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n")),
                       ErrorKind::FileFormat, "line 5: unexpected end of file, expected 'vertex' or 'endloop'");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write(
                           "m.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n")),
                       ErrorKind::FileFormat, "line 6: facet 0 has 2 vertices (at least 3 needed)");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\n")),
                       ErrorKind::FileFormat, "line 4: facet 0 vertex 0 has a non-finite coordinate (nan)");
}

TEST(StlReader, RejectsShortFileThatIsNotAscii) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.stl", "hello")), ErrorKind::FileFormat, "not an STL file");
}

TEST(StlReader, AShortFileStartingWithSolidButNoFacetsSaysSo) {
  TempDir dir;
  for (const char* text : {"solid", "solid x\n", "solid x\nvertex 1 2 3\n"})
    SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.stl", text)), ErrorKind::FileFormat,
                         "it starts with 'solid' but no 'facet' or 'endsolid' follows the first line");
}

TEST(StlReader, RejectsEmptyAsciiSolid) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.stl", "solid x\nendsolid x\n")), ErrorKind::FileFormat,
                       "mesh has no faces");
}

}  // namespace
}  // namespace sightline
