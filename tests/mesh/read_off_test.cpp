// OFF reader: faces exactly as written, comments and face colours handled, bad records rejected
// with their line; and the OpenMesh behaviour that made us write our own reader.
#include <gtest/gtest.h>

#include "mesh/mesh_file.hpp"
#include "mesh/openmesh_importer_p.hpp"
#include "tests/mesh/mesh_test_util.hpp"

namespace sightline {
namespace {

using testing::Faces;
using testing::faces_of;
using testing::TempDir;

// A quad, a face repeating a vertex, and two triangles that put a third face on edge 1-2.
const std::string kOff = "OFF\n5 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1.25\n4 0 1 2 3\n3 0 1 1\n3 1 2 4\n3 2 1 4\n";
const Faces kFaces = {{0, 1, 2, 3}, {0, 1, 1}, {1, 2, 4}, {2, 1, 4}};

TEST(OffReader, ReadsExactlyKeepingDegenerateAndNonManifoldFaces) {
  TempDir dir;
  const MeshData mesh = read_mesh_file(dir.write("m.off", kOff));
  EXPECT_EQ(mesh.format, "off");
  ASSERT_EQ(mesh.positions.size(), 5u);
  EXPECT_EQ(mesh.positions[4], glm::dvec3(0.5, 0.5, 1.25));
  EXPECT_EQ(faces_of(mesh), kFaces);
}

TEST(OffReader, ReadsPastAUtf8ByteOrderMark) {
  TempDir dir;
  EXPECT_EQ(faces_of(read_mesh_file(dir.write("bom.off", "\xEF\xBB\xBF" + kOff))), kFaces);
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("wide.off", "\xFF\xFEO\0F\0F\0")), ErrorKind::FileFormat, "UTF-16");
}

TEST(OffReader, RefusesMoreFacesThanTheHeaderDeclares) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("more.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n")),
                       ErrorKind::FileFormat, "line 7: more data after the 1 faces the header declares");
  // Comments and blank lines after the last face are fine.
  EXPECT_EQ(read_mesh_file(dir.write("tail.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n\n# end\n\n")).face_count(), 1u);
}

TEST(OffReader, KeepsDoublePrecisionCoordinates) {
  TempDir dir;
  const MeshData mesh = read_mesh_file(dir.write("m.off", "OFF\n3 1 0\n0.1 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_EQ(mesh.positions[0].x, 0.1);
}

TEST(OffReader, AcceptsCommentsCountsOnTheHeaderLineColoursAndPrefixes) {
  TempDir dir;
  const MeshData mesh = read_mesh_file(dir.write("m.off",
                                                 "# made by hand\nCOFF 5 4 0  # counts on the header line\n\n"
                                                 "0 0 0 255 0 0\n1 0 0 255 0 0\n1 1 0 0 255 0\n0 1 0 0 0 255\n"
                                                 "0.5 0.5 1.25 1 1 1\n# faces with colours\n4 0 1 2 3 255 0 0\n"
                                                 "3 0 1 1 0.5 0.5 0.5 1\n3 1 2 4\n3 2 1 4 9\n"));
  EXPECT_EQ(mesh.positions[3], glm::dvec3(0, 1, 0));
  EXPECT_EQ(faces_of(mesh), kFaces);
}

// The reason read_off.cpp exists: OpenMesh's OFF reader keeps repeated vertices, but misreads
// valid files without reporting an error. If this test starts failing, OpenMesh was fixed.
TEST(OffReader, OpenMeshMisreadsOffComments) {
#ifdef SIGHTLINE_SANITIZED
  GTEST_SKIP() << "OpenMesh walks ~32k garbage faces here: instant in Release, ~500 s under ASan";
#endif
  const std::string with_comment = "OFF\n# comment\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_NE(read_with_openmesh(with_comment, "off", "m.off").positions.size(), 3u);
}

TEST(OffReader, OpenMeshMisreadsOffFaceColours) {
  const MeshData plain = read_with_openmesh(kOff, "off", "m.off");
  EXPECT_EQ(faces_of(plain), kFaces);  // verbatim: the repeated vertex is kept

  const std::string with_colour = "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n3 2 1 0\n";
  const MeshData coloured = read_with_openmesh(with_colour, "off", "m.off");
  ASSERT_EQ(coloured.face_count(), 2u);
  EXPECT_NE(faces_of(coloured)[1], (std::vector<std::uint32_t>{2, 1, 0}));
}

TEST(OffReader, RejectsBadRecordsNamingTheLine) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("a.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n")),
                       ErrorKind::FileFormat, "line 4: vertex 1 has a non-finite coordinate (nan)");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("b.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")),
                       ErrorKind::FileFormat, "line 6: face 0 uses vertex 3 (mesh has 3)");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("c.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n")),
                       ErrorKind::FileFormat, "line 6: face 0 has 2 vertices (at least 3 needed)");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("d.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n")),
                       ErrorKind::FileFormat, "line 4: vertex 1 has 2 coordinates (expected x y z)");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("e.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n")),
                       ErrorKind::FileFormat, "line 6: face 0 lists 2 of its 3 vertices");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("f.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 red\n")),
                       ErrorKind::FileFormat, "line 6: face 0: expected colour numbers after the indices, got 'red'");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("g.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n")),
                       ErrorKind::FileFormat, "line 4: vertex 1: expected a number, got 'x'");
}

TEST(OffReader, RejectsTruncatedFile) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")),
                       ErrorKind::FileFormat, "truncated: the file ends before face 1 of 2");
}

TEST(OffReader, RejectsHugeDeclaredCountsBeforeAllocating) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("m.off", "OFF\n1000000000 1 0\n0 0 0\n")), ErrorKind::FileFormat,
                       "declares 1000000000 vertices but only 6 bytes of data follow");
}

TEST(OffReader, RejectsOtherHeaders) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("a.off", "PLY\n3 1 0\n")), ErrorKind::FileFormat, "not an OFF file");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("b.off", "4OFF\n3 1 0\n")), ErrorKind::FileFormat,
                       "(vertices of dimension other than 3) is not supported");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("c.off", "OFF BINARY\n")), ErrorKind::FileFormat,
                       "binary OFF ('OFF BINARY') is not supported");
  // Its binary data is no reason to call it "not text": the header says what it is.
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("c2.off", std::string("OFF BINARY\n\0\0\0\3", 15))), ErrorKind::FileFormat,
                       "binary OFF ('OFF BINARY') is not supported");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("d.off", "OFF\nthree 1 0\n")), ErrorKind::FileFormat,
                       "line 2: expected the number of vertices, got 'three'");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("e.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")), ErrorKind::FileFormat,
                       "mesh has no faces");
}

}  // namespace
}  // namespace sightline
