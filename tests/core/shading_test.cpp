// The parallel colour resolve (runs of one id, a per-task cache) against the plain one, pixel by
// pixel and bit for bit, on frames whose ids come in runs of every length, collide in the cache
// and leave holes.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/shading.hpp"
#include "tests/support/random_scenes.hpp"

namespace sightline {
namespace {

Frame frame_of_runs(int width, int height, std::uint32_t triangles, unsigned seed) {
  Frame frame;
  frame.width = width;
  frame.height = height;
  frame.id.resize(frame.pixel_count());
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::uint32_t> pick(0, triangles - 1);
  std::geometric_distribution<std::size_t> run(0.05);
  for (std::size_t i = 0; i < frame.id.size();) {
    // Ids 4096 apart share a cache slot; kNoHit is the background.
    const std::uint32_t r = pick(rng);
    const std::uint32_t id = r % 7 == 0 ? kNoHit : (r % 5 == 0 ? (r % 3) * 4096 % triangles : r);
    for (std::size_t n = 1 + run(rng); n > 0 && i < frame.id.size(); --n) frame.id[i++] = id;
  }
  frame.color.resize(frame.pixel_count());
  return frame;
}

TEST(Shading, ParallelResolveEqualsThePlainOneBitForBit) {
  const Scene scene = testing::random_soup(3, 9000);
  Camera camera;
  camera.eye = {0.3, 2.0, 4.0};
  for (const auto& [width, height] : {std::pair{640, 480}, std::pair{97, 13}, std::pair{1, 1}}) {
    Frame parallel = frame_of_runs(width, height, static_cast<std::uint32_t>(scene.triangles.size()), 7);
    Frame plain = parallel;
    resolve_colors_parallel(scene, camera, parallel);
    resolve_colors(scene, camera, plain);
    ASSERT_EQ(parallel.color.size(), plain.color.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < plain.color.size(); ++i)
      differing += std::memcmp(&plain.color[i], &parallel.color[i], sizeof(glm::vec3)) != 0;
    EXPECT_EQ(differing, 0u) << width << "x" << height;
  }
}

}  // namespace
}  // namespace sightline
