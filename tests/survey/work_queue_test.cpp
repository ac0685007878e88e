#include "survey/work_queue.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <numeric>
#include <thread>

namespace sightline::survey {
namespace {

TEST(WorkQueue, HandsOutEveryViewOnceInOrder) {
  std::vector<std::uint64_t> pending(1000);
  std::iota(pending.begin(), pending.end(), 5);
  WorkQueue queue(pending, 4);
  std::vector<std::uint64_t> got;
  std::vector<std::size_t> sizes;
  for (auto chunk = queue.take(); !chunk.empty(); chunk = queue.take()) {
    sizes.push_back(chunk.size());
    got.insert(got.end(), chunk.begin(), chunk.end());
  }
  EXPECT_EQ(got, pending);
  EXPECT_EQ(queue.remaining(), 0u);
  // Guided: the first chunks are the largest allowed, the last ones single views.
  EXPECT_EQ(sizes.front(), kMaxChunkPerWorker);
  EXPECT_EQ(sizes.back(), 1u);
  EXPECT_TRUE(std::is_sorted(sizes.rbegin(), sizes.rend()));
}

TEST(WorkQueue, ARequesterWithMoreThreadsGetsMore) {
  std::vector<std::uint64_t> pending(10000);
  std::iota(pending.begin(), pending.end(), 0);
  WorkQueue queue(pending, 8);
  EXPECT_EQ(queue.take(1).size(), kMaxChunkPerWorker);
  EXPECT_EQ(queue.take(4).size(), 4 * kMaxChunkPerWorker);
}

TEST(WorkQueue, ConcurrentTakersShareTheViewsExactly) {
  std::vector<std::uint64_t> pending(20000);
  std::iota(pending.begin(), pending.end(), 0);
  WorkQueue queue(pending, 4);
  std::vector<std::vector<std::uint64_t>> got(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (auto chunk = queue.take(); !chunk.empty(); chunk = queue.take()) got[t].insert(got[t].end(), chunk.begin(), chunk.end());
    });
  for (std::thread& t : threads) t.join();
  std::vector<std::uint64_t> all;
  for (const auto& g : got) all.insert(all.end(), g.begin(), g.end());
  std::sort(all.begin(), all.end());
  EXPECT_EQ(all, pending);
}

TEST(WorkQueue, EmptyQueueGivesNothing) {
  WorkQueue queue({}, 2);
  EXPECT_TRUE(queue.take().empty());
  EXPECT_EQ(queue.chunks_handed_out(), 0u);
}

}  // namespace
}  // namespace sightline::survey
