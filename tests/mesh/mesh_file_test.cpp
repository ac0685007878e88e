// read_mesh_file: dispatch by extension, and the file-level errors every format shares.
#include "mesh/mesh_file.hpp"

#include <gtest/gtest.h>

#include "tests/mesh/mesh_test_util.hpp"

namespace sightline {
namespace {

using testing::TempDir;

TEST(MeshFile, PicksTheReaderByExtensionIgnoringCase) {
  TempDir dir;
  EXPECT_EQ(read_mesh_file(dir.write("a.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")).format, "obj");
  EXPECT_EQ(read_mesh_file(dir.write("b.Off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")).format, "off");
}

TEST(MeshFile, RejectsUnknownAndMissingExtensions) {
  TempDir dir;
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("a.xyz", "1 2 3\n")), ErrorKind::FileFormat,
                       "a.xyz: unknown mesh extension '.xyz' (expected .obj, .off, .ply, .stl, .gltf or .glb)");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.write("noext", "1 2 3\n")), ErrorKind::FileFormat,
                       "noext: mesh file has no extension");
}

TEST(MeshFile, RejectsMissingFilesAndDirectories) {
  TempDir dir;
  const auto missing = dir.path() / "gone.ply";
  SL_EXPECT_ERROR_KIND(read_mesh_file(missing), ErrorKind::FileIo, missing.string() + ": file not found");
  std::filesystem::create_directory(dir.path() / "folder.obj");
  SL_EXPECT_ERROR_KIND(read_mesh_file(dir.path() / "folder.obj"), ErrorKind::FileIo,
                       "folder.obj: is a directory, not a file");
}

TEST(MeshFile, ErrorSubjectIsThePathAsGiven) {
  TempDir dir;
  const auto path = dir.write("bad.obj", "v 0 0 0\n");
  try {
    read_mesh_file(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), path.string());
    EXPECT_EQ(e.detail(), "mesh has no faces");
    EXPECT_EQ(e.kind(), ErrorKind::FileFormat);
  }
}

}  // namespace
}  // namespace sightline
