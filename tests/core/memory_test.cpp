// require_memory (sightline/memory.hpp): the library's memory budget for callers' own allocations.
#include <sightline/memory.hpp>

#include <gtest/gtest.h>

#include <sightline/error.hpp>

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
    EXPECT_EQ(e.subject(), "cameras");
    EXPECT_EQ(e.detail(), "needs about 3 MiB for a batch of 3 frames, more than the 2 MiB budget");
  }
}

TEST(RequireMemory, DefaultBudgetRefusesAnExabyte) {
  EXPECT_THROW(require_memory(std::uint64_t{1} << 60, "an exabyte"), Error);
}

}  // namespace
}  // namespace sightline
