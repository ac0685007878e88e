// require_memory (sightline/memory.hpp): the library's memory budget for callers' own allocations;
// and the ledgers behind it (core/memory_budget.hpp): default ledgers share one process-wide pool.
#include <sightline/memory.hpp>

#include <algorithm>
#include <gtest/gtest.h>
#include <memory>
#include <thread>
#include <vector>

#include <sightline/error.hpp>

#include "core/memory_budget.hpp"

namespace sightline {
namespace {

TEST(RequireMemory, AcceptsWhatFitsTheGivenBudget) {
  EXPECT_NO_THROW(require_memory(1000, "a test", 1000));
  EXPECT_NO_THROW(require_memory(1 << 20, "a test"));  // 1 MiB fits 80% of any machine
}

TEST(RequireMemory, RefusesMoreThanTheBudgetNamingSubjectAndWhat) {
  try {
    require_memory(3u << 20, "a batch of 3 frames", 2u << 20, "cameras");
    FAIL() << "3 MiB accepted against a 2 MiB budget";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BudgetExceeded);
    EXPECT_EQ(e.subject(), "cameras");
    EXPECT_EQ(e.detail(), "needs about 3 MiB for a batch of 3 frames, more than the 2 MiB budget");
  }
}

TEST(RequireMemory, DefaultBudgetRefusesAnExabyte) {
  EXPECT_THROW(require_memory(std::uint64_t{1} << 60, "an exabyte"), Error);
}

TEST(DefaultBudget, TwoDefaultLedgersAliveAtOnceShareOnePool) {
  MemoryLedger second;
  auto first = std::make_unique<MemoryLedger>();
  first->reserve(first->limit() / 8 * 7, "seven eighths of the default budget");
  EXPECT_LE(second.available(), second.limit() - first->used());  // what the first holds is the second's loss
  // Half the budget fits an empty pool, not beside the first: refused at once, nothing counted.
  const std::uint64_t half = second.limit() / 2;
  try {
    second.reserve(half, "half of the default budget", "second");
    FAIL() << "two default ledgers together reserved more than the default budget";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BudgetExceeded);
    EXPECT_EQ(e.subject(), "second");
    EXPECT_NE(e.detail().find("for half of the default budget, more than the"), std::string::npos) << e.what();
    EXPECT_NE(e.detail().find("MiB held by other work sharing the default budget"), std::string::npos) << e.what();
  }
  EXPECT_EQ(second.used(), 0u);
  EXPECT_FALSE(second.try_add(static_cast<std::int64_t>(half)));
  // A ledger with its own budget is not in the pool.
  MemoryLedger own(std::uint64_t{1} << 30);
  EXPECT_NO_THROW(own.reserve(std::uint64_t{1} << 30, "its whole budget"));
  // The first gives back what it counted when it goes.
  first.reset();
  EXPECT_NO_THROW(second.reserve(half, "half of the default budget"));
  EXPECT_EQ(second.used(), half);
  EXPECT_TRUE(second.try_add(-static_cast<std::int64_t>(half)));
  EXPECT_EQ(second.used(), 0u);
  EXPECT_EQ(second.available(), second.limit());
}

TEST(DefaultBudget, RequireMemoryDrawsOnTheSamePool) {
  MemoryLedger holder;
  holder.reserve(holder.limit() / 8 * 7, "seven eighths of the default budget");
  EXPECT_THROW(require_memory(holder.limit() / 2, "half of the default budget"), Error);
  EXPECT_NO_THROW(require_memory(holder.limit() / 2, "half of a budget of its own", holder.limit()));
}

TEST(DefaultBudget, ConcurrentDefaultLedgersNeverTogetherExceedTheBudget) {
  // Eight threads, each with its own default ledger, reserve sixteenths until refused.
  constexpr int kThreads = 8;
  std::vector<std::unique_ptr<MemoryLedger>> ledgers;
  for (int t = 0; t < kThreads; ++t) ledgers.push_back(std::make_unique<MemoryLedger>());
  std::uint64_t largest = 0;
  for (const auto& l : ledgers) largest = std::max(largest, l->limit());
  const std::uint64_t chunk = largest / 16 + 1;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      MemoryLedger& l = *ledgers[static_cast<std::size_t>(t)];
      for (int k = 0; k < 16; ++k) {
        if (k % 2 == 0) {
          try {
            l.reserve(chunk, "a sixteenth");
          } catch (const Error&) {
            break;
          }
        } else if (!l.try_add(static_cast<std::int64_t>(chunk))) {
          break;
        }
      }
    });
  for (std::thread& t : threads) t.join();
  std::uint64_t total = 0;
  for (const auto& l : ledgers) total += l->used();
  EXPECT_LE(total, largest);
  EXPECT_GE(total, 15 * chunk - 15);  // the pool was filled, not refused early (the limits may differ a little)
  ledgers.clear();
  const MemoryLedger after;
  EXPECT_EQ(after.available(), after.limit());  // all given back
}

}  // namespace
}  // namespace sightline
