// for_each_meeting_pair against every pair tested one by one: each meeting pair reported exactly
// once, none that does not meet, on boxes of mesh-like, mixed and crowded sizes.
#include "mesh/box_pairs_p.hpp"

#include <algorithm>
#include <glm/common.hpp>
#include <gtest/gtest.h>
#include <mutex>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace sightline {
namespace {

bool meet(const FloatBox& a, const FloatBox& b) {
  for (int k = 0; k < 3; ++k)
    if (a.lo[k] > b.hi[k] || b.lo[k] > a.hi[k]) return false;
  return true;
}

using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

Pairs every_pair_one_by_one(const std::vector<FloatBox>& boxes) {
  Pairs pairs;
  for (std::uint32_t i = 0; i < boxes.size(); ++i)
    for (std::uint32_t j = i + 1; j < boxes.size(); ++j)
      if (!is_empty(boxes[i]) && !is_empty(boxes[j]) && meet(boxes[i], boxes[j])) pairs.emplace_back(i, j);
  return pairs;
}

// The pairs reported, each as (smaller, larger), sorted; duplicates kept so that they show.
Pairs reported_pairs(const std::vector<FloatBox>& boxes, PairSearch* result = nullptr) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const FloatBox& b : boxes)
    if (!is_empty(b))
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], double(b.lo[k])), hi[k] = std::max(hi[k], double(b.hi[k]));
  Pairs pairs;
  std::mutex lock;
  const PairSearch search = for_each_meeting_pair(boxes, lo, hi, [&](std::uint32_t i, std::span<const std::uint32_t> partners) {
    EXPECT_FALSE(partners.empty());
    const std::lock_guard guard(lock);
    for (const std::uint32_t j : partners) {
      EXPECT_NE(i, j);
      pairs.emplace_back(std::min(i, j), std::max(i, j));
    }
    return true;
  });
  if (result) *result = search;
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

FloatBox box(glm::dvec3 lo, glm::dvec3 size) { return float_box_around(lo, lo + size); }

// Triangle-sized boxes over a wavy sheet, a few long ones across it, some empty, some repeated.
std::vector<FloatBox> mesh_like_boxes(unsigned seed, int count) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<FloatBox> boxes;
  for (int i = 0; i < count; ++i) {
    const double x = unit(random), y = unit(random);
    const glm::dvec3 at(x, y, 0.1 * std::sin(6 * x) * std::cos(5 * y));
    const double r = unit(random);
    if (r < 0.03) boxes.push_back(kEmptyFloatBox);
    else if (r < 0.05) boxes.push_back(box(at, {0.5 * unit(random), 0.01, 0.02}));  // a long strip
    else if (r < 0.07 && !boxes.empty()) boxes.push_back(boxes[random() % boxes.size()]);  // a repeat
    else boxes.push_back(box(at, glm::dvec3(0.03 * unit(random), 0.03 * unit(random), 0.01 * unit(random))));
  }
  return boxes;
}

TEST(BoxPairs, EveryMeetingPairOnceOnMeshLikeBoxes) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const std::vector<FloatBox> boxes = mesh_like_boxes(seed, 400 * static_cast<int>(seed));
    PairSearch result{};
    EXPECT_EQ(reported_pairs(boxes, &result), every_pair_one_by_one(boxes)) << "seed " << seed;
    EXPECT_EQ(result, PairSearch::Complete);
  }
}

TEST(BoxPairs, BoxesThatOnlyTouchMeet) {
  // A lattice of unit cubes sharing faces, edges and corners: each meets its 26 neighbours.
  std::vector<FloatBox> boxes;
  for (int x = 0; x < 6; ++x)
    for (int y = 0; y < 6; ++y)
      for (int z = 0; z < 3; ++z) boxes.push_back(box({x, y, z}, {1, 1, 1}));
  const Pairs expected = every_pair_one_by_one(boxes);
  EXPECT_EQ(reported_pairs(boxes), expected);
  EXPECT_GT(expected.size(), boxes.size() * 6);
}

TEST(BoxPairs, FewBoxesAndOnlyEmptyOnes) {
  EXPECT_TRUE(reported_pairs({}).empty());
  EXPECT_TRUE(reported_pairs({box({0, 0, 0}, {1, 1, 1})}).empty());
  EXPECT_TRUE(reported_pairs({kEmptyFloatBox, kEmptyFloatBox, kEmptyFloatBox}).empty());
  const std::vector<FloatBox> same(40, box({0, 0, 0}, {0, 0, 0}));  // 40 copies of one point
  EXPECT_EQ(reported_pairs(same).size(), 40u * 39u / 2u);
}

TEST(BoxPairs, AStopEndsTheSearch) {
  const std::vector<FloatBox> boxes = mesh_like_boxes(3, 3000);
  std::atomic<int> calls{0};
  const PairSearch result = for_each_meeting_pair(boxes, glm::dvec3(-1), glm::dvec3(2), [&](std::uint32_t, std::span<const std::uint32_t>) {
    ++calls;
    return false;
  });
  EXPECT_EQ(result, PairSearch::Stopped);
  EXPECT_LT(calls.load(), 200);  // each thread finishes at most its current leaf
}

TEST(BoxPairs, AFloodThroughOnePointGivesUp) {
  // 200,000 needles through the origin: every pair meets, 2e10 of them.
  std::vector<FloatBox> boxes;
  std::mt19937 random(5);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  for (int i = 0; i < 200000; ++i) {
    const double a = angle(random);
    const glm::dvec3 end(std::cos(a), std::sin(a), 0.0);
    boxes.push_back(float_box_around(glm::min(end, glm::dvec3(0.0)), glm::max(end, glm::dvec3(0.0))));
  }
  std::atomic<long> reported{0};
  const PairSearch result = for_each_meeting_pair(boxes, glm::dvec3(-1), glm::dvec3(1), [&](std::uint32_t, std::span<const std::uint32_t> p) {
    reported += static_cast<long>(p.size());
    return true;
  });
  EXPECT_EQ(result, PairSearch::TooMuchWork);
}

}  // namespace
}  // namespace sightline
