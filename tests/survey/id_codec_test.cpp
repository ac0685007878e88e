#include "survey/id_codec.hpp"

#include <gtest/gtest.h>
#include <random>

#include <sightline/error.hpp>
#include <sightline/scene.hpp>

namespace sightline::survey {
namespace {

std::vector<std::uint32_t> round_trip(const std::vector<std::uint32_t>& ids) {
  return decode_ids(base64_decode(base64_encode(encode_ids(ids)), "test"), "test");
}

TEST(IdCodec, EmptySetIsZeroBytes) {
  EXPECT_TRUE(encode_ids({}).empty());
  EXPECT_TRUE(round_trip({}).empty());
}

TEST(IdCodec, RunsAreTwoVarintsEach) {
  // {3,4,5} {9} {200..202}: (3, 2) (9-6=3, 0) (200-10=190 -> two bytes, 2).
  const std::vector<std::uint32_t> ids{3, 4, 5, 9, 200, 201, 202};
  const std::vector<std::uint8_t> expected{3, 2, 3, 0, 0xBE, 0x01, 2};
  EXPECT_EQ(encode_ids(ids), expected);
  EXPECT_EQ(round_trip(ids), ids);
}

TEST(IdCodec, RandomSetsRoundTrip) {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint32_t> ids;
    const double density = std::uniform_real_distribution<double>(0.001, 0.99)(rng);
    const std::uint32_t span = trial % 10 == 0 ? 4'000'000'000u : 100'000u;
    std::uint32_t id = static_cast<std::uint32_t>(rng() % 1000);
    while (ids.size() < 5000 && id < span) {
      ids.push_back(id);
      id += 1 + static_cast<std::uint32_t>(std::geometric_distribution<int>(density)(rng)) * (span / 100'000u);
    }
    ASSERT_EQ(round_trip(ids), ids) << "trial " << trial;
  }
}

TEST(IdCodec, LargestIdRoundTrips) {
  const std::vector<std::uint32_t> ids{0, kNoHit - 2, kNoHit - 1};
  EXPECT_EQ(round_trip(ids), ids);
}

TEST(IdCodec, TruncatedOrOverlongVarintsAreErrors) {
  std::vector<std::uint8_t> bytes = encode_ids(std::vector<std::uint32_t>{1000, 5000});
  bytes.pop_back();
  EXPECT_THROW(decode_ids(bytes, "t"), Error);
  const std::vector<std::uint8_t> overlong(11, 0xFF);
  EXPECT_THROW(decode_ids(overlong, "t"), Error);
  // A run that would reach kNoHit.
  const std::vector<std::uint8_t> beyond{0xFF, 0xFF, 0xFF, 0xFF, 0x0F, 0};
  EXPECT_THROW(decode_ids(beyond, "t"), Error);
}

TEST(Base64, MatchesTheRfc4648Vectors) {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},         {"f", "Zg=="},         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},  {"foob", "Zm9vYg=="},  {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, coded] : vectors) {
    const std::string p = plain;
    const std::vector<std::uint8_t> bytes(p.begin(), p.end());
    EXPECT_EQ(base64_encode(bytes), coded);
    EXPECT_EQ(base64_decode(coded, "t"), bytes);
  }
}

TEST(Base64, BadTextIsAnError) {
  EXPECT_THROW(base64_decode("Zm9", "t"), Error);
  EXPECT_THROW(base64_decode("Zm9*", "t"), Error);
  EXPECT_THROW(base64_decode("Z=9v", "t"), Error);
  EXPECT_THROW(base64_decode("Zg==Zm9v", "t"), Error);  // padding inside
}

}  // namespace
}  // namespace sightline::survey
