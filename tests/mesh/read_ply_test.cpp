// PLY reader (through OpenMesh behind our pre-scan): ascii and binary in both byte orders read
// exactly, nothing dropped, header quirks that trip OpenMesh handled, bad bodies rejected before
// OpenMesh sees them.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "mesh/mesh_file.hpp"
#include "mesh/openmesh_importer_p.hpp"
#include "tests/mesh/mesh_test_util.hpp"

namespace sightline {
namespace {

using testing::Bytes;
using testing::Faces;
using testing::faces_of;
using testing::TempDir;

// A quad, a face repeating a vertex, and two triangles that put a third face on edge 1-2.
const std::vector<glm::vec3> kPositions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5f, 0.5f, 1.25f}};
const Faces kFaces = {{0, 1, 2, 3}, {0, 1, 1}, {1, 2, 4}, {2, 1, 4}};

const char* kVertexHeader = "element vertex {}\nproperty float x\nproperty float y\nproperty float z\n";

std::string ascii_ply(const std::string& extra_header = "") {
  std::string s = "ply\nformat ascii 1.0\ncomment made by a test\n";
  s += fmt::format(fmt::runtime(kVertexHeader), kPositions.size());
  s += fmt::format("element face {}\nproperty list uchar int vertex_indices\n", kFaces.size());
  s += extra_header;
  s += "end_header\n";
  for (const glm::vec3& p : kPositions) s += fmt::format("{} {} {}\n", p.x, p.y, p.z);
  for (const auto& f : kFaces) {
    s += std::to_string(f.size());
    for (const std::uint32_t i : f) s += fmt::format(" {}", i);
    s += "\n";
  }
  return s;
}

// Binary body with the given list count and index types; `header_tail` goes just before end_header.
template <typename Count = std::uint8_t, typename Index = std::int32_t>
std::string binary_ply(bool big_endian, const std::string& count_type = "uchar", const std::string& index_type = "int",
                       const std::string& header_tail = "") {
  Bytes b(big_endian);
  b.text(fmt::format("ply\nformat {} 1.0\n", big_endian ? "binary_big_endian" : "binary_little_endian"))
      .text(fmt::format(fmt::runtime(kVertexHeader), kPositions.size()))
      .text(fmt::format("element face {}\nproperty list {} {} vertex_indices\n", kFaces.size(), count_type, index_type))
      .text(header_tail)
      .text("end_header\n");
  for (const glm::vec3& p : kPositions) b.put(p.x).put(p.y).put(p.z);
  for (const auto& f : kFaces) {
    b.put(static_cast<Count>(f.size()));
    for (const std::uint32_t i : f) b.put(static_cast<Index>(i));
  }
  return b.str();
}

void expect_known_mesh(const MeshData& mesh) {
  ASSERT_EQ(mesh.positions.size(), kPositions.size());
  for (std::size_t i = 0; i < kPositions.size(); ++i) EXPECT_EQ(mesh.positions[i], glm::dvec3(kPositions[i])) << i;
  EXPECT_EQ(faces_of(mesh), kFaces);
}

TEST(PlyReader, ReadsAsciiExactlyKeepingDegenerateAndNonManifoldFaces) {
  TempDir dir;
  const MeshData mesh = read_mesh_file(dir.write("m.ply", ascii_ply()));
  EXPECT_EQ(mesh.format, "ply-ascii");
  expect_known_mesh(mesh);
}

TEST(PlyReader, RefusesAsciiFacesBeyondTheHeadersCount) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("more.ply", ascii_ply() + "3 0 1 2\n")), ErrorKind::FileFormat,
                       "more data after the 4 faces the header declares");
  expect_known_mesh(read_mesh_file(dir.write("blank.ply", ascii_ply() + "\n  \n")));  // trailing blanks are fine
}

TEST(PlyReader, ReadsBinaryLittleEndianExactly) {
  TempDir dir;
  const MeshData mesh = read_mesh_file(dir.write("m.ply", binary_ply(false)));
  EXPECT_EQ(mesh.format, "ply-binary-le");
  expect_known_mesh(mesh);
}

TEST(PlyReader, ReadsBinaryBigEndianExactly) {
  TempDir dir;
  const MeshData mesh = read_mesh_file(dir.write("m.ply", binary_ply(true)));
  EXPECT_EQ(mesh.format, "ply-binary-be");
  expect_known_mesh(mesh);
}

TEST(PlyReader, ReadsListCountTypesOpenMeshDoesNotKnow) {
  TempDir dir;
  expect_known_mesh(
      read_mesh_file(dir.write("a.ply", binary_ply<std::uint32_t, std::uint32_t>(false, "uint", "uint"))));
  expect_known_mesh(
      read_mesh_file(dir.write("b.ply", binary_ply<std::uint16_t, std::int16_t>(true, "ushort", "short"))));
  expect_known_mesh(read_mesh_file(dir.write("c.ply", binary_ply<std::int8_t, std::uint8_t>(false, "int8", "uint8"))));
}

// OpenMesh 9 misplaces the binary body by a byte after a final comment line, and fails on
// trailing blanks; the canonical header it is given avoids both.
TEST(PlyReader, ReadsBinaryWhoseLastHeaderLineIsACommentOrHasTrailingBlanks) {
  TempDir dir;
  expect_known_mesh(read_mesh_file(dir.write("a.ply", binary_ply(false, "uchar", "int", "comment last line\n"))));
  std::string bytes = binary_ply(false);
  bytes.replace(bytes.find("vertex_indices\n"), 15, "vertex_indices  \r\n");
  bytes.replace(bytes.find("end_header\n"), 11, "end_header\r\n");
  expect_known_mesh(read_mesh_file(dir.write("b.ply", bytes)));
}

TEST(PlyReader, SkipsOtherPropertiesOfAnyTypeAndElementsAfterTheFaces) {
  TempDir dir;
  // Vertex normals as uchar and colours as double would desync OpenMesh's own readers.
  Bytes b;
  b.text("ply\nformat binary_little_endian 1.0\nobj_info generated\nelement material 1\nproperty uchar id\n")
      .text("element vertex 3\nproperty double red\nproperty float x\nproperty float y\nproperty float z\n")
      .text("property uchar nx\nproperty short u\n")
      .text("element face 1\nproperty list uchar uint vertex_index\nproperty float quality\nproperty double blue\n")
      .text("element edge 1\nproperty list uint int vertices\nend_header\n");
  b.put<std::uint8_t>(7);
  const float xyz[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (const auto& p : xyz) b.put(0.25).put(p[0]).put(p[1]).put(p[2]).put<std::uint8_t>(9).put<std::int16_t>(-3);
  b.put<std::uint8_t>(3).put<std::uint32_t>(2).put<std::uint32_t>(1).put<std::uint32_t>(0).put(0.5f).put(0.75);
  b.put<std::uint32_t>(2).put<std::int32_t>(0).put<std::int32_t>(1);
  const MeshData mesh = read_mesh_file(dir.write("m.ply", b.str()));
  EXPECT_EQ(mesh.positions, (std::vector<glm::dvec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  EXPECT_EQ(faces_of(mesh), (Faces{{2, 1, 0}}));
}

TEST(PlyReader, ReadsDoubleCoordinatesAtFloatPrecision) {
  TempDir dir;
  std::string text = ascii_ply();
  text.replace(text.find("property float x"), 16, "property double x");
  text.replace(text.find("\n1 0 0\n"), 7, "\n0.1 0 0\n");
  const MeshData mesh = read_mesh_file(dir.write("m.ply", text));
  // OpenMesh reads PLY coordinates as float (see read_ply.cpp).
  EXPECT_EQ(mesh.positions[1].x, static_cast<double>(0.1f));
}

TEST(PlyReader, RejectsTruncatedBinaryNamingTheFace) {
  TempDir dir;
  std::string bytes = binary_ply(false);
  bytes.resize(bytes.size() - 3);
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.ply", bytes)), ErrorKind::FileFormat,
                       fmt::format("truncated: face 3 of 4 ends past the end of the file (byte {})", bytes.size()));
  bytes.resize(bytes.size() - 70);
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.ply", bytes)), ErrorKind::FileFormat,
                       "truncated: vertex 3 of 5 ends past the end of the file");
}

TEST(PlyReader, RejectsGarbageListCountBeforeOpenMeshLoopsOnIt) {
  TempDir dir;
  std::string bytes = binary_ply<std::uint32_t, std::int32_t>(false, "uint", "int");
  const std::size_t first_face = bytes.find("end_header\n") + 11 + kPositions.size() * 12;
  const std::uint32_t garbage = 0xFFFFFFFFu;
  std::memcpy(bytes.data() + first_face, &garbage, 4);
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.ply", bytes)), ErrorKind::FileFormat,
                       "face 0 has a vertex count of 4294967295 (at most 65536): the data is corrupt");
}

TEST(PlyReader, RejectsHugeDeclaredCountInATinyFile) {
  TempDir dir;
  std::string bytes = binary_ply(false);
  bytes.replace(bytes.find("vertex 5"), 8, "vertex 1000000000");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.ply", bytes)), ErrorKind::FileFormat,
                       "truncated: vertex 9 of 1000000000 ends past the end of the file (byte 294)");
  std::string text = ascii_ply();
  text.replace(text.find("face 4"), 6, "face 199999999");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.ply", text)), ErrorKind::FileFormat,
                       "truncated: the file ends in face 4 of 199999999");
}

TEST(PlyReader, RejectsIndexOutOfRange) {
  TempDir dir;
  std::string text = ascii_ply();
  text.replace(text.rfind("2 1 4"), 5, "2 1 9");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("a.ply", text)), ErrorKind::FileFormat,
                       "line 19: face 3 uses vertex 9 (mesh has 5)");
  std::string bytes = binary_ply(true);
  bytes[bytes.size() - 1] = 5;
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("b.ply", bytes)), ErrorKind::FileFormat,
                       "face 3 uses vertex 5 (mesh has 5)");
  bytes[bytes.size() - 4] = static_cast<char>(0xFF);
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("b.ply", bytes)), ErrorKind::FileFormat,
                       "face 3 uses vertex -16777211 (mesh has 5)");
}

TEST(PlyReader, RejectsNonFiniteCoordinates) {
  TempDir dir;
  std::string text = ascii_ply();
  text.replace(text.find("\n1 1 0\n"), 7, "\n1 inf 0\n");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("a.ply", text)), ErrorKind::FileFormat,
                       "line 13: vertex 2 has a non-finite coordinate (inf)");
  text.replace(text.find("1 inf 0"), 7, "1 1e39 0");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("a.ply", text)), ErrorKind::FileFormat,
                       "vertex 2 coordinate 1e+39 is outside the float range");
  std::string bytes = binary_ply(false);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bytes.data() + bytes.find("end_header\n") + 11 + 12 + 8, &nan, 4);
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("b.ply", bytes)), ErrorKind::FileFormat,
                       "vertex 1 has a non-finite coordinate (nan)");
}

TEST(PlyReader, RejectsWhatOpenMeshWouldMisread) {
  TempDir dir;
  std::string face_first = ascii_ply();
  face_first.replace(face_first.find("property list"), 0, "property uchar flags\n");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("f.ply", face_first)), ErrorKind::FileFormat,
                       "face property 'flags' comes before the vertex index list");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("a.ply", ascii_ply("property list uchar float texcoord\n"))),
                       ErrorKind::FileFormat, "list property 'texcoord' of element 'face' is not supported");
  std::string text = ascii_ply();
  text.replace(text.find("property float y"), 16, "property int64 y");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("b.ply", text)), ErrorKind::FileFormat,
                       "header line 6: unsupported property type 'int64'");
  text = ascii_ply();
  text.replace(text.find("property float y"), 16, "property uchar y");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("c.ply", text)), ErrorKind::FileFormat,
                       "vertex property 'y' must be float or double");
  text = ascii_ply();
  text.replace(text.find("uchar int vertex_indices"), 24, "float int vertex_indices");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("d.ply", text)), ErrorKind::FileFormat,
                       "list count type 'float' is not an integer type");
}

TEST(PlyReader, RejectsBrokenHeaders) {
  TempDir dir;
  std::string text = ascii_ply();
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("a.ply", text.substr(0, text.find("end_header")))),
                       ErrorKind::FileFormat, "no end_header line");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("b.ply", "plyx\n" + text.substr(4))), ErrorKind::FileFormat,
                       "not a PLY file");
  text = ascii_ply();
  text.replace(text.find("comment"), 7, "remark");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("c.ply", text)), ErrorKind::FileFormat,
                       "header line 3: unknown header keyword 'remark'");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("d.ply", "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n")),
                       ErrorKind::FileFormat, "mesh has no faces: the PLY header has no 'face' element");
  text = ascii_ply();
  text.replace(text.find("element vertex"), 0, "element nothing 2000000000\n");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("f.ply", text)), ErrorKind::FileFormat,
                       "element 'nothing' declares 2000000000 records but no properties");
  SL_EXPECT_ERROR_KIND(
      read_mesh_file(dir.write("e.ply",
                               "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int "
                               "vertex_indices\nelement vertex 3\nproperty float x\nproperty "
                               "float y\nproperty float z\nend_header\n3 0 1 2\n0 0 0\n1 0 0\n0 1 0\n")),
      ErrorKind::FileFormat, "the 'face' element comes before the 'vertex' element");
}

TEST(PlyReader, RejectsAsciiRecordsWithWrongTokens) {
  TempDir dir;
  std::string text = ascii_ply();
  text.replace(text.find("\n0 1 0\n"), 7, "\n0 one 0\n");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("a.ply", text)), ErrorKind::FileFormat,
                       "line 14: vertex 3 property 'y': expected a number, got 'one'");
  text = ascii_ply();
  text.replace(text.find("\n3 0 1 1\n"), 9, "\n2 0 1\n");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("b.ply", text)), ErrorKind::FileFormat,
                       "line 17: face 1 has 2 vertices (at least 3 needed)");
  // A value too many on a vertex line (it would shift into the next records and, read on, make
  // face 0 look empty) is named on its own line.
  text = ascii_ply();
  text.replace(text.find("\n0 1 0\n"), 7, "\n0 1 0 7\n");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("c.ply", text)), ErrorKind::FileFormat,
                       "line 14: vertex 3 has more values than the 3 properties the header declares (next: '7')");
  // A list count beyond its type (uchar) is named as such, not as the file ending in the face.
  text = ascii_ply();
  text.replace(text.find("\n3 0 1 1\n"), 9, "\n259 0 1 1\n");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("d.ply", text)), ErrorKind::FileFormat,
                       "line 17: face 1: vertex count 259 does not fit the list's count type uchar");
  // A record written across lines is still read.
  text = ascii_ply();
  text.replace(text.find("\n0 1 0\n"), 7, "\n0 1\n0\n");
  EXPECT_NO_THROW(read_mesh_file(dir.write("e.ply", text)));
}

// When OpenMesh itself fails, its own messages (captured from its error stream, not printed)
// explain why; here on a list count type it does not know, given to it directly.
TEST(PlyReader, OpenMeshFailuresCarryOpenMeshsMessages) {
  const std::string bytes = binary_ply<std::uint32_t, std::int32_t>(false, "uint", "int");
  SL_EXPECT_ERROR_KIND(
      read_with_openmesh(bytes, "ply", "m.ply"), ErrorKind::FileFormat,
      "m.ply: OpenMesh's PLY reader failed: Unsupported Index type for property list: uint; [PLYReader] : "
      "Unable to parse header");
}

}  // namespace
}  // namespace sightline
