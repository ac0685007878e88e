// Outputs appear whole or not at all: the bytes arrive under the real name, no temporary is left
// behind, and a writer that fails leaves an existing file as it was.
#include "core/output_file.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <sightline/error.hpp>

namespace sightline {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sightline_output_file_" + name + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(dir);
  return dir;
}

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t entries(const fs::path& dir) { return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator())); }

TEST(OutputFile, WritesTheBytesIntoANewDirectoryAndLeavesNoTemporary) {
  const fs::path dir = fresh_dir("new");
  const std::string bytes("a\0b\nc", 5);
  write_file_atomically(dir / "sub" / "out.bin", bytes);
  EXPECT_EQ(contents(dir / "sub" / "out.bin"), bytes);
  EXPECT_EQ(entries(dir / "sub"), 1u);
  write_file_atomically(dir / "sub" / "out.bin", std::string_view("replaced"));
  EXPECT_EQ(contents(dir / "sub" / "out.bin"), "replaced");
  fs::remove_all(dir);
}

TEST(OutputFile, AWriterThatThrowsLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = fresh_dir("throw");
  write_file_atomically(dir / "keep.txt", std::string_view("old"));
  EXPECT_THROW(write_file_atomically(dir / "keep.txt",
                                     [](std::ostream& out) {
                                       out << "half of the new";
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(contents(dir / "keep.txt"), "old");
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}

TEST(OutputFile, AnImpossibleTargetIsAnErrorNamingIt) {
  const fs::path dir = fresh_dir("impossible");
  fs::create_directories(dir / "a_directory");
  try {
    write_file_atomically(dir / "a_directory", std::string_view("x"));  // a directory cannot be replaced by a file
    FAIL() << "replaced a directory";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), (dir / "a_directory").string());
    EXPECT_EQ(e.kind(), ErrorKind::FileIo);
  }
  EXPECT_TRUE(fs::is_directory(dir / "a_directory"));
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}

TEST(OutputFile, AFileWhereAFolderShouldBeIsNamed) {
  const fs::path dir = fresh_dir("file_in_the_way");
  write_file_atomically(dir / "scene.obj", std::string_view("v 0 0 0\n"));
  try {
    write_file_atomically(dir / "scene.obj" / "out" / "report.json", std::string_view("{}"));
    FAIL() << "wrote under a file";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), (dir / "scene.obj" / "out" / "report.json").string());
    EXPECT_EQ(e.detail(), "cannot create the output directory: " + (dir / "scene.obj").string() + " is a file");
  }
  fs::remove_all(dir);
}

// A rename replaces whatever the name holds: a FIFO (or, as root, a device such as /dev/full)
// became a regular file, and a symbolic link a file beside the one it names.
TEST(OutputFile, AFifoIsRefusedAndASymbolicLinkIsWrittenThrough) {
  const fs::path dir = fresh_dir("special");
  fs::create_directories(dir);
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  try {
    write_file_atomically(dir / "pipe", std::string_view("x"));
    FAIL() << "replaced a FIFO";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), (dir / "pipe").string());
    EXPECT_NE(std::string(e.what()).find("is a FIFO (named pipe), not a regular file"), std::string::npos) << e.what();
  }
  EXPECT_EQ(fs::status(dir / "pipe").type(), fs::file_type::fifo);
  write_file_atomically(dir / "target.txt", std::string_view("old"));
  fs::create_symlink("target.txt", dir / "link.txt");
  write_file_atomically(dir / "link.txt", std::string_view("new"));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link.txt")));
  EXPECT_EQ(contents(dir / "target.txt"), "new");
  EXPECT_EQ(entries(dir), 3u);  // no temporary left behind
  fs::remove_all(dir);
}

TEST(OutputFile, TheTemporaryKeepsTheExtensionAndIsRemovedUnlessCommitted) {
  const fs::path dir = fresh_dir("temp");
  fs::create_directories(dir);
  {
    TemporaryOutput temp(dir / "frame.exr");
    EXPECT_EQ(temp.path().extension(), ".exr");  // image writers choose the format from it
    EXPECT_EQ(temp.path().parent_path(), dir);   // same directory: the rename is atomic
    std::ofstream(temp.path()) << "x";
  }
  EXPECT_EQ(entries(dir), 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sightline
