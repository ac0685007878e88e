// OBJ reader: faces exactly as written (quads, relative indices, slash forms), nothing dropped.
#include <gtest/gtest.h>

#include "mesh/mesh_file.hpp"
#include "tests/mesh/mesh_test_util.hpp"

namespace sightline {
namespace {

using testing::Faces;
using testing::faces_of;
using testing::TempDir;

MeshData read_obj_text(const TempDir& dir, const std::string& text) { return read_mesh_file(dir.write("m.obj", text)); }

TEST(ObjReader, ReadsQuadsNegativeIndicesAndAllSlashForms) {
  TempDir dir;
  const MeshData mesh = read_obj_text(dir,
                                      "# a unit square and a triangle above it\n"
                                      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                      "vt 0 0\nvn 0 0 1\n"
                                      "f 1/1/1 2/1/1 3//1 4/1\n"
                                      "v 0.5 0.5 1.25\n"
                                      "f -5 -4 -1\n");
  EXPECT_EQ(mesh.format, "obj");
  ASSERT_EQ(mesh.positions.size(), 5u);
  EXPECT_EQ(mesh.positions[2], glm::dvec3(1, 1, 0));
  EXPECT_EQ(mesh.positions[4], glm::dvec3(0.5, 0.5, 1.25));
  EXPECT_EQ(faces_of(mesh), (Faces{{0, 1, 2, 3}, {0, 1, 4}}));
  EXPECT_FALSE(mesh.welded_positions);
}

TEST(ObjReader, KeepsDegenerateAndNonManifoldFacesInFileOrder) {
  TempDir dir;
  // Face 1 repeats a vertex; faces 0, 2 and 3 share edge 1-2 (non-manifold).
  const MeshData mesh = read_obj_text(dir,
                                      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1 1\n"
                                      "f 1 2 3\nf 1 2 2\nf 2 3 4\nf 3 2 5\n");
  EXPECT_EQ(faces_of(mesh), (Faces{{0, 1, 2}, {0, 1, 1}, {1, 2, 3}, {2, 1, 4}}));
}

TEST(ObjReader, SkipsOtherStatementsCommentsAndVertexExtras) {
  TempDir dir;
  const MeshData mesh = read_obj_text(dir,
                                      "mtllib scene.mtl\no thing\ng group\ns 1\nusemtl red\n"
                                      "v 0 0 0 1.0\nv 1 0 0 0.5 0.5 0.5\nv 0 1 0  # comment after data\n"
                                      "vp 0.5\nl 1 2\np 3\ncstype bezier\n"
                                      "f 1 2 3 # trailing comment\n");
  EXPECT_EQ(mesh.positions.size(), 3u);
  EXPECT_EQ(mesh.positions[1], glm::dvec3(1, 0, 0));
  EXPECT_EQ(faces_of(mesh), (Faces{{0, 1, 2}}));
}

TEST(ObjReader, JoinsLinesEndingInBackslash) {
  TempDir dir;
  const MeshData mesh = read_obj_text(dir, "v 0 0 0\nv 1 0 \\\n 0\nv 0 1 0\nv 1 1 0\nf 1 2 \\\r\n 4 3\n");
  EXPECT_EQ(mesh.positions[1], glm::dvec3(1, 0, 0));
  EXPECT_EQ(faces_of(mesh), (Faces{{0, 1, 3, 2}}));
}

TEST(ObjReader, AcceptsFacesBeforeTheVerticesTheyUse) {
  TempDir dir;
  const MeshData mesh = read_obj_text(dir, "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_EQ(faces_of(mesh), (Faces{{0, 1, 2}}));
}

TEST(ObjReader, RejectsFaceWithTwoVerticesNamingTheLine) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, "v 0 0 0\nv 1 0 0\nf 1 2\n"), ErrorKind::FileFormat,
                       "line 3: face 0 has 2 vertices (at least 3 needed)");
}

TEST(ObjReader, RejectsOutOfRangeIndexAsWritten) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n"), ErrorKind::FileFormat,
                       "line 5: face 1 uses vertex 9 (mesh has 3)");
}

TEST(ObjReader, RejectsIndexZero) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), ErrorKind::FileFormat,
                       "line 4: vertex index 0 is invalid");
}

TEST(ObjReader, RejectsRelativeIndexBeforeTheFirstVertex) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, "v 0 0 0\nv 1 0 0\nf -1 -2 -3\n"), ErrorKind::FileFormat,
                       "relative vertex index -3 points before");
}

TEST(ObjReader, RejectsGarbageTokens) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, "v 0 zero 0\n"), ErrorKind::FileFormat,
                       "line 1: expected a number, got 'zero'");
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3x\n"), ErrorKind::FileFormat,
                       "line 4: bad face vertex '3x'");
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/a\n"), ErrorKind::FileFormat,
                       "bad face vertex '3/a'");
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, "v 0 0\n"), ErrorKind::FileFormat, "line 1: vertex has 2 numbers");
}

TEST(ObjReader, RejectsNonFiniteCoordinate) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, "v 0 0 0\nv nan 0 0\n"), ErrorKind::FileFormat,
                       "line 2: non-finite coordinate 'nan'");
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, "v 0 1e999 0\n"), ErrorKind::FileFormat,
                       "line 1: non-finite coordinate '1e999'");
}

TEST(ObjReader, ReadsPastAUtf8ByteOrderMarkAndRefusesUtf16) {
  TempDir dir;
  // With the mark taken for a keyword, the first vertex was skipped and every index shifted.
  const MeshData marked = read_obj_text(dir, "\xEF\xBB\xBFv 5 5 5\nv 0 0 0\nv 1 0 0\nf 1 2 3\n");
  ASSERT_EQ(marked.positions.size(), 3u);
  EXPECT_EQ(marked.positions[0], glm::dvec3(5, 5, 5));
  EXPECT_EQ(faces_of(marked), (Faces{{0, 1, 2}}));
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, std::string("\xFF\xFEv\0 \0" "0\0", 8)), ErrorKind::FileFormat, "UTF-16");
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, std::string("v\0 \0" "0\0 \0", 8)), ErrorKind::FileFormat,
                       "the file holds NUL (0x00) bytes: it is binary, not text");
  // Lines ended by CR alone read as one line (its first token then "v", not a number, in the next).
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, "v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r"), ErrorKind::FileFormat,
                       "the file's lines end in CR alone (classic Mac OS)");
  EXPECT_EQ(faces_of(read_obj_text(dir, "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n")), (Faces{{0, 1, 2}}));  // CRLF is fine
}

TEST(ObjReader, RejectsFileWithoutFaces) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n"), ErrorKind::FileFormat,
                       "mesh has no faces");
  SL_EXPECT_ERROR_KIND(read_obj_text(dir, ""), ErrorKind::FileFormat, "mesh has no faces");
}

}  // namespace
}  // namespace sightline
