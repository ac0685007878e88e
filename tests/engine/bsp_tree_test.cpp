// BspTree, the public handle: bytes and files round trip, other scenes and damaged bytes are
// refused, progress is reported and cancellation stops the build.
#include <sightline/bsp.hpp>

#include <filesystem>
#include <gtest/gtest.h>
#include <thread>

#include <sightline/error.hpp>

#include "tests/engine/test_scenes.hpp"
#include "tests/support/scene_builder.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

using testing::default_scene;
namespace fs = std::filesystem;

TEST(BspTree, BytesRoundTripToTheSameBytesAndInfo) {
  const BspTree tree = BspTree::build(default_scene());
  const std::vector<std::uint8_t> bytes = tree.to_bytes();
  const BspTree back = BspTree::from_bytes(bytes, default_scene());
  EXPECT_EQ(back.to_bytes(), bytes);
  const BspInfo a = tree.info(), b = back.info();
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.fragments, b.fragments);
  EXPECT_EQ(a.scene_hash, b.scene_hash);
  EXPECT_EQ(a.bytes, bytes.size());
  EXPECT_TRUE(back.matches(default_scene()));
}

TEST(BspTree, AFileSavedIsTheBytesAndLoadsBack) {
  const fs::path path = sightline::testing::process_temp_path("sightline_bsp_tree_test") += ".bsp";
  const BspTree tree = BspTree::build(default_scene());
  tree.save(path);
  EXPECT_EQ(fs::file_size(path), tree.to_bytes().size());
  EXPECT_EQ(BspTree::load(path, default_scene()).to_bytes(), tree.to_bytes());
  const BspInfo header = BspTree::read_info(path);
  EXPECT_EQ(header.fragments, tree.info().fragments);
  EXPECT_EQ(header.bytes, fs::file_size(path));
  fs::remove(path);
}

TEST(BspTree, BytesOfAnotherSceneAreStaleAndDamagedBytesAreRefused) {
  Scene box;
  box.source = "box";
  testing::append_box(box, {0, 0, 0}, {1, 1, 1});
  const std::vector<std::uint8_t> bytes = BspTree::build(box).to_bytes();
  try {
    (void)BspTree::from_bytes(bytes, default_scene(), "box.bsp");
    FAIL() << "accepted a tree of another scene";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "box.bsp");
    EXPECT_EQ(e.detail().rfind("stale", 0), 0u) << e.what();
  }
  for (std::size_t cut : {std::size_t{0}, std::size_t{10}, bytes.size() / 2, bytes.size() - 1}) {
    const std::vector<std::uint8_t> truncated(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut));
    EXPECT_THROW((void)BspTree::from_bytes(truncated, box), Error) << cut;
  }
  std::vector<std::uint8_t> flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x10;
  EXPECT_THROW((void)BspTree::from_bytes(flipped, box), Error);
}

TEST(BspTree, AnEmptyTreeHasNothingToSave) {
  const BspTree empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_THROW((void)empty.to_bytes(), Error);
  EXPECT_FALSE(empty.matches(default_scene()));
}

TEST(BspTree, TheBuildReportsProgressOnTheCallingThreadAndEndsWithEverythingPlaced) {
  const std::thread::id caller = std::this_thread::get_id();
  std::uint64_t last_done = 0, last_total = 0;
  int calls = 0;
  const BspTree tree = BspTree::build(default_scene(), {}, [&](std::uint64_t done, std::uint64_t total) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    ++calls, last_done = done, last_total = total;
    return true;
  });
  EXPECT_GE(calls, 1);
  EXPECT_EQ(last_done, last_total);
  EXPECT_EQ(last_total, tree.info().fragments);
}

TEST(BspTree, ACallbackThatSaysStopCancelsTheBuild) {
  EXPECT_THROW((void)BspTree::build(default_scene(), {}, [](std::uint64_t, std::uint64_t) { return false; }), Cancelled);
  // An exception from the callback stops the build and comes back as it was.
  EXPECT_THROW((void)BspTree::build(default_scene(), {}, [](std::uint64_t, std::uint64_t) -> bool { throw std::runtime_error("x"); }),
               std::runtime_error);
}

TEST(BspTree, BuildOptionsOutOfRangeAreErrors) {
  BspBuildOptions options;
  options.candidates = 0;
  EXPECT_THROW((void)BspTree::build(default_scene(), options), Error);
}

}  // namespace
}  // namespace sightline
