// COLMAP itself as an independent maker of binary models: `colmap model_converter` turns the text
// fixtures into cameras.bin / images.bin, which must give the cameras (lens distortion included) the
// text gives. Skipped when
// the colmap program is not installed (Debian: apt-get install colmap).
#include <sightline/camera_files.hpp>

#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <unistd.h>

#include "tests/mesh/camera_files/camera_files_test_util.hpp"

namespace sightline {
namespace {

using testing::camera_fixture;
using testing::TempDir;

// The colmap executable on PATH, or empty.
std::filesystem::path find_colmap() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::filesystem::path candidate = std::filesystem::path(dirs.substr(start, end - start)) / "colmap";
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return {};
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A path as one sh word.
std::string quoted(const std::filesystem::path& p) {
  std::string out = "'";
  for (const char c : p.string()) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The fixtures `colmap` (pinhole models) and `colmap_lens` (OPENCV and OPENCV_FISHEYE: COLMAP writes
// their parameters in its own order, so the reader's model table is checked against COLMAP's).
TEST(ColmapProgram, ModelConverterBinaryGivesTheTextModelsCameras) {
  const std::filesystem::path colmap = find_colmap();
  if (colmap.empty()) GTEST_SKIP() << "the colmap program is not on PATH (apt-get install colmap); skipped";
  for (const char* fixture : {"colmap", "colmap_lens"}) {
    SCOPED_TRACE(fixture);
    TempDir dir;
    std::filesystem::create_directories(dir.path() / "bin");
    const std::string command = quoted(colmap) + " model_converter --input_path " + quoted(camera_fixture(fixture)) +
                                " --output_path " + quoted(dir.path() / "bin") + " --output_type BIN > " +
                                quoted(dir.path() / "colmap.log") + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command << "\n" << read_text(dir.path() / "colmap.log");

    const auto text = read_camera_file(camera_fixture(fixture));
    const auto binary = read_camera_file(dir.path() / "bin");
    ASSERT_EQ(binary.size(), text.size());
    // COLMAP writes images in its own order (3.8: hash order), so match them by name.
    std::map<std::string, Camera> by_name;
    for (const NamedCamera& c : binary) by_name.emplace(c.name, c.spec.camera);
    for (const NamedCamera& t : text) {
      SCOPED_TRACE(t.name);
      const auto b = by_name.find(t.name);
      ASSERT_NE(b, by_name.end());
      const Camera& a = t.spec.camera;
      EXPECT_EQ(b->second.width, a.width);
      EXPECT_EQ(b->second.height, a.height);
      EXPECT_EQ(b->second.pinhole, a.pinhole);
      EXPECT_TRUE(b->second.distortion == a.distortion);
      // COLMAP normalises the quaternion before writing it, and the reader normalises again: the
      // pose may differ in the last bits.
      EXPECT_NEAR(glm::length(b->second.eye - a.eye), 0.0, 1e-12);
      EXPECT_NEAR(glm::length(glm::normalize(b->second.target - b->second.eye) - glm::normalize(a.target - a.eye)), 0.0,
                  1e-12);
      EXPECT_NEAR(glm::length(glm::normalize(b->second.up) - glm::normalize(a.up)), 0.0, 1e-12);
    }
  }
}

}  // namespace
}  // namespace sightline
