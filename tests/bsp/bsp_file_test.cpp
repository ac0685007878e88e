// The .bsp file: a round trip gives the same tree (and the same image), and truncated, corrupted,
// wrong-version, foreign and stale files each give their documented error — never a crash.
#include <filesystem>
#include <fstream>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "bsp/bsp_file.hpp"
#include "bsp/build_tree.hpp"
#include "bsp/render_painter.hpp"
#include <sightline/error.hpp>
#include "mesh/scene_hash.hpp"
#include "tests/bsp/stress_scenes.hpp"

namespace sightline::bsp {
namespace {

namespace fs = std::filesystem;

class BspFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sightline_bsp_file_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scene_ = testing::shared_edges_scene();
    tree_ = build_tree(scene_, {});
    path_ = dir_ / "scene.bsp";
    write_bsp_file(tree_, scene_, path_);
    bytes_ = read_bytes(path_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::vector<char> read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  fs::path write_variant(const std::vector<char>& bytes, const std::string& name) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
  }
  // The detail of the Error loading `p` throws (fails the test when nothing is thrown); its kind is
  // FileStale for a stale file, else FileFormat.
  std::string load_error(const fs::path& p, const Scene* scene) const {
    try {
      read_bsp_file(p, scene);
    } catch (const Error& e) {
      EXPECT_EQ(e.subject(), p.string());
      EXPECT_EQ(e.kind(), e.detail().starts_with("stale") ? ErrorKind::FileStale : ErrorKind::FileFormat) << e.what();
      return e.detail();
    }
    ADD_FAILURE() << p << " loaded";
    return {};
  }

  fs::path dir_, path_;
  Scene scene_;
  Tree tree_;
  std::vector<char> bytes_;
};

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST_F(BspFile, RoundTripGivesTheSameTreeAndImage) {
  const Tree loaded = read_bsp_file(path_, &scene_);
  ASSERT_EQ(loaded.nodes.size(), tree_.nodes.size());
  ASSERT_EQ(loaded.corners.size(), tree_.corners.size());
  for (std::size_t i = 0; i < tree_.nodes.size(); ++i) {
    EXPECT_EQ(loaded.nodes[i].splitter, tree_.nodes[i].splitter);
    EXPECT_EQ(loaded.nodes[i].child, tree_.nodes[i].child);
    EXPECT_EQ(loaded.nodes[i].first_fragment, tree_.nodes[i].first_fragment);
    EXPECT_EQ(loaded.nodes[i].lo, tree_.nodes[i].lo);
  }
  for (std::size_t i = 0; i < tree_.corners.size(); ++i) {
    EXPECT_EQ(loaded.corners[i].point, tree_.corners[i].point);
    EXPECT_EQ(loaded.corners[i].edge, tree_.corners[i].edge);
  }
  for (std::size_t i = 0; i < tree_.chords.size(); ++i) EXPECT_EQ(loaded.chords[i].direction, tree_.chords[i].direction);
  EXPECT_EQ(loaded.stats.predicates.calls, tree_.stats.predicates.calls);
  EXPECT_EQ(loaded.parameters.candidates, tree_.parameters.candidates);
  Camera camera;
  camera.eye = {2.0, 1.5, 1.2};
  camera.target = {0.5, 0.4, 0.0};
  camera.width = 160;
  camera.height = 120;
  camera.near = 0.1;
  camera.far = 10.0;
  const Frame a = render_painter(scene_, tree_, camera, {}), b = render_painter(scene_, loaded, camera, {});
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.depth, b.depth);
  const BspFileHeader header = read_bsp_header(path_);
  EXPECT_EQ(header.version, kBspFormatVersion);
  EXPECT_EQ(header.nodes, tree_.nodes.size());
  EXPECT_EQ(header.scene_hash, scene_content_hash(scene_));
  EXPECT_EQ(header.file_bytes, bytes_.size());
}

TEST_F(BspFile, EveryTruncationIsReportedAsTruncated) {
  // Every prefix through the header, then a spread of longer ones.
  std::vector<std::size_t> lengths;
  for (std::size_t n = 0; n < 200; ++n) lengths.push_back(n);
  for (std::size_t n = 200; n < bytes_.size(); n += bytes_.size() / 37 + 1) lengths.push_back(n);
  lengths.push_back(bytes_.size() - 1);
  for (const std::size_t n : lengths) {
    const fs::path p = write_variant(std::vector<char>(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(n)), "cut.bsp");
    const std::string detail = load_error(p, &scene_);
    // Shorter than the magic cannot be told from a foreign file.
    EXPECT_TRUE(starts_with(detail, "truncated") || (n < 8 && starts_with(detail, "not a Sightline BSP file")))
        << n << " bytes: " << detail;
  }
}

TEST_F(BspFile, CorruptedBytesAreReportedAsCorrupted) {
  // A flipped bit anywhere after the magic and version: the checksum (or a header check) catches it.
  int checked = 0;
  for (std::size_t offset = 12; offset < bytes_.size(); offset += bytes_.size() / 101 + 1, ++checked) {
    std::vector<char> bad = bytes_;
    bad[offset] = static_cast<char>(bad[offset] ^ 0x10);
    const std::string detail = load_error(write_variant(bad, "flip.bsp"), &scene_);
    // A flip in a count makes the file look too short or too long instead.
    EXPECT_TRUE(starts_with(detail, "corrupted") || starts_with(detail, "truncated")) << "offset " << offset << ": " << detail;
  }
  EXPECT_GT(checked, 50);
  std::vector<char> longer = bytes_;
  longer.push_back(0);
  EXPECT_TRUE(starts_with(load_error(write_variant(longer, "long.bsp"), &scene_), "corrupted"));
}

TEST_F(BspFile, HugeCountsAreCaughtBeforeAnyAllocation) {
  // Two billion nodes would need 80 GB; the length check refuses before allocating.
  std::vector<char> bad = bytes_;
  for (int i = 0; i < 8; ++i) bad[40 + i] = i == 3 ? 0x7f : i < 3 ? static_cast<char>(0xff) : 0;
  const std::string detail = load_error(write_variant(bad, "huge.bsp"), &scene_);
  EXPECT_TRUE(starts_with(detail, "truncated: the header promises")) << detail;
  for (int i = 0; i < 8; ++i) bad[40 + i] = static_cast<char>(0xff);  // beyond any index
  EXPECT_TRUE(starts_with(load_error(write_variant(bad, "huger.bsp"), &scene_), "corrupted: a count"));
}

TEST_F(BspFile, WrongVersionIsReported) {
  std::vector<char> bad = bytes_;
  bad[8] = 2;  // format version 2
  const std::string detail = load_error(write_variant(bad, "v2.bsp"), &scene_);
  EXPECT_TRUE(starts_with(detail, "unsupported format version 2")) << detail;
}

TEST_F(BspFile, ForeignFileIsNotABspFile) {
  const fs::path p = dir_ / "scene.json";
  std::ofstream(p) << "{\"meshes\": []}\n";
  EXPECT_TRUE(starts_with(load_error(p, &scene_), "not a Sightline BSP file"));
  EXPECT_THROW(read_bsp_file(dir_ / "missing.bsp", &scene_), Error);
}

TEST_F(BspFile, FileOfAnotherSceneIsStale) {
  Scene moved = scene_;
  moved.vertices[3].x = std::nextafter(moved.vertices[3].x, 10.0);  // one ulp
  EXPECT_TRUE(starts_with(load_error(path_, &moved), "stale")) << load_error(path_, &moved);
  const Scene other = testing::sliver_scene();
  EXPECT_TRUE(starts_with(load_error(path_, &other), "stale"));
  // Colours and opacity do not make it stale.
  Scene recoloured = scene_;
  recoloured.meshes[0].color = {1.0f, 0.0f, 0.0f};
  recoloured.meshes[1].opacity = 0.5f;
  EXPECT_NO_THROW(read_bsp_file(path_, &recoloured));
}

TEST_F(BspFile, ValidChecksumButBadIndicesIsCorrupted) {
  // A tree with an out-of-range child, written with a correct checksum: the structure check catches it.
  Tree bad = tree_;
  bad.nodes[0].child[1] = 0;  // points back at the root
  write_bsp_file(bad, scene_, dir_ / "cycle.bsp");
  EXPECT_TRUE(starts_with(load_error(dir_ / "cycle.bsp", &scene_), "corrupted: node 0 has child 0"));
  bad = tree_;
  bad.fragments[0].triangle = static_cast<std::uint32_t>(scene_.triangles.size());
  write_bsp_file(bad, scene_, dir_ / "triangle.bsp");
  EXPECT_TRUE(starts_with(load_error(dir_ / "triangle.bsp", &scene_), "corrupted: fragment 0 names triangle"));
  bad = tree_;
  bad.corners[1].edge = PlaneRef::make(bad.fragments[0].triangle + 1, PlaneKind::Edge1);
  write_bsp_file(bad, scene_, dir_ / "edge.bsp");
  EXPECT_TRUE(starts_with(load_error(dir_ / "edge.bsp", &scene_), "corrupted: corner 1"));
  bad = tree_;
  ASSERT_FALSE(bad.chords.empty()) << "the test scene's tree splits triangles";
  bad.chords[0].direction = glm::dvec3(0.0);  // where two planes meet, a line: never a point
  write_bsp_file(bad, scene_, dir_ / "chord.bsp");
  EXPECT_TRUE(starts_with(load_error(dir_ / "chord.bsp", &scene_), "corrupted: chord 0"));
}

TEST_F(BspFile, ValidChecksumButNodesOutOfPreorderIsCorrupted) {
  // The traversal and the exact coverage take a subtree to be the range [node, its end): the
  // root's children swapped, or a front subtree moved after another, are refused, not drawn wrong.
  std::size_t node = 0;
  while (node < tree_.nodes.size() && (tree_.nodes[node].child[0] == kNone || tree_.nodes[node].child[1] == kNone)) ++node;
  ASSERT_LT(node, tree_.nodes.size()) << "the test scene's tree has a node with two children";
  Tree bad = tree_;
  std::swap(bad.nodes[node].child[0], bad.nodes[node].child[1]);
  write_bsp_file(bad, scene_, dir_ / "swapped.bsp");
  EXPECT_TRUE(starts_with(load_error(dir_ / "swapped.bsp", &scene_), fmt::format("corrupted: node {} has children", node)));
  // Renumbered so that the back child is no longer next: every child still after its parent.
  bad = tree_;
  bad.nodes.push_back(bad.nodes[node + 1]);  // the back child's copy at the end, the original left in place
  bad.nodes[node].child[0] = static_cast<std::uint32_t>(bad.nodes.size() - 1);
  write_bsp_file(bad, scene_, dir_ / "moved.bsp");
  EXPECT_TRUE(starts_with(load_error(dir_ / "moved.bsp", &scene_), "corrupted: node"));
}

}  // namespace
}  // namespace sightline::bsp
