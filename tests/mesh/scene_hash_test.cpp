// The content hash: sensitive to geometry, blind to appearance, independent of how bytes arrive.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "mesh/scene_hash.hpp"
#include <sightline/scene.hpp>
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

TEST(SceneHash, ChangesWithGeometryNotWithAppearance) {
  const Scene scene = load_scene(testing::data_dir() / "default" / "scene.json");
  const std::uint64_t hash = scene_content_hash(scene);
  EXPECT_EQ(scene_content_hash(load_scene(testing::data_dir() / "default" / "scene.json")), hash);

  Scene moved = scene;
  moved.vertices[100].y = std::nextafter(moved.vertices[100].y, 1e9);  // one ulp
  EXPECT_NE(scene_content_hash(moved), hash);
  Scene rewired = scene;
  std::swap(rewired.triangles[7][0], rewired.triangles[7][1]);  // flipped winding
  EXPECT_NE(scene_content_hash(rewired), hash);
  Scene shorter = scene;
  shorter.triangles.pop_back();
  EXPECT_NE(scene_content_hash(shorter), hash);

  Scene restyled = scene;
  restyled.meshes[0].color = {0.0f, 1.0f, 0.0f};
  restyled.meshes[2].opacity = 0.3f;
  restyled.meshes[1].name = "renamed";
  restyled.cameras.clear();
  EXPECT_EQ(scene_content_hash(restyled), hash);
}

TEST(ContentHasher, SameDigestHoweverTheBytesAreSplit) {
  std::vector<unsigned char> bytes(1000);
  std::iota(bytes.begin(), bytes.end(), 0);
  ContentHasher whole;
  whole.add_bytes(bytes.data(), bytes.size());
  for (const std::size_t step : {1u, 7u, 31u, 32u, 33u, 500u}) {
    ContentHasher pieces;
    for (std::size_t i = 0; i < bytes.size(); i += step) pieces.add_bytes(bytes.data() + i, std::min(step, bytes.size() - i));
    EXPECT_EQ(pieces.digest(), whole.digest()) << step;
  }
  // Every byte and every length matters.
  for (std::size_t i = 0; i < bytes.size(); i += 97) {
    std::vector<unsigned char> changed = bytes;
    changed[i] ^= 1;
    ContentHasher h;
    h.add_bytes(changed.data(), changed.size());
    EXPECT_NE(h.digest(), whole.digest()) << i;
  }
  ContentHasher shorter;
  shorter.add_bytes(bytes.data(), bytes.size() - 1);
  EXPECT_NE(shorter.digest(), whole.digest());
}

}  // namespace
}  // namespace sightline
