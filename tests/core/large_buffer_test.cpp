#include "core/large_buffer.hpp"

#include <cstdint>
#include <gtest/gtest.h>
#include <numeric>

namespace sightline {
namespace {

TEST(LargeBuffer, GrowingKeepsTheOldElementsAndFillsTheNewOnesOnBothSidesOfTheThreshold) {
  for (const std::size_t n : {std::size_t{1000}, kLargeBufferBytes / sizeof(std::uint32_t) + 12345}) {
    std::vector<std::uint32_t> v(100);
    std::iota(v.begin(), v.end(), 7u);
    resize_large(v, n, 0xABCDu);
    ASSERT_EQ(v.size(), n);
    for (std::size_t i = 0; i < 100; ++i) ASSERT_EQ(v[i], 7u + i) << n;
    for (std::size_t i = 100; i < n; ++i) ASSERT_EQ(v[i], 0xABCDu) << i;
  }
}

TEST(LargeBuffer, ShrinkingAndRegrowingWithinTheCapacityKeepsTheStorage) {
  std::vector<float> v;
  resize_large(v, kLargeBufferBytes, 1.0f);
  const float* storage = v.data();
  resize_large(v, 10, 2.0f);
  EXPECT_EQ(v.size(), 10u);
  EXPECT_EQ(v[9], 1.0f);
  resize_large(v, kLargeBufferBytes / 2, 3.0f);
  EXPECT_EQ(v.data(), storage);
  EXPECT_EQ(v[9], 1.0f);
  EXPECT_EQ(v[10], 3.0f);
  EXPECT_EQ(v.back(), 3.0f);
}

TEST(LargeBuffer, AdviceOnRangesThatHoldNoWholePageIsHarmless) {
  const std::vector<char> bytes(10000, 'x');
  advise_huge_pages(bytes.data() + 1, 3);
  advise_huge_pages(bytes.data() + 1, 0);
  advise_huge_pages(nullptr, 0);
  advise_huge_pages(bytes.data(), bytes.size());
  EXPECT_EQ(bytes[4321], 'x');
}

TEST(LargeBuffer, PrefaultingLeavesTheContentsAsTheyWere) {
  // MADV_POPULATE_WRITE must fault pages in, never write them: pages already written keep their bytes.
  std::vector<std::uint8_t> bytes(3 * kLargeBufferBytes + 777);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i * 131 + 7);
  prefault_pages(bytes.data() + 5, bytes.size() - 5);
  for (std::size_t i = 0; i < bytes.size(); ++i) ASSERT_EQ(bytes[i], static_cast<std::uint8_t>(i * 131 + 7)) << i;
}

}  // namespace
}  // namespace sightline
