#include "survey/survey_files.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sightline/error.hpp>
#include "tests/support/test_paths.hpp"

namespace sightline::survey {
namespace {

FacesFile faces() { return {"zbuffer", 12, 0xabcdef, {0, 3, 12, 7, 0}}; }

PvsFile pvs() {
  PvsFile p;
  p.cells = {2, 1, 2};
  p.samples_per_cell = 3;
  p.region.min = {-1, -2, -3};
  p.region.max = {4, 5, 6};
  p.triangles = 100;
  p.seed = 9;
  p.scene_hash = 77;
  p.sets = {{0, 1, 2, 50}, {}, {99}, {3, 5, 7, 8, 9}};
  return p;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::FileFormat) << e.what();
    return e.detail();
  }
  return "";
}

TEST(FacesFile, RoundTripsAndHasTheDocumentedLayout) {
  const std::vector<std::uint8_t> bytes = faces_to_bytes(faces());
  ASSERT_EQ(bytes.size(), 16 + 7 + 24 + 4 * 5 + 8u);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 7), "SLFACES");
  EXPECT_EQ(bytes[8], 1);                                            // version, little-endian
  EXPECT_EQ(bytes[16 + 7 + 24 + 4 * 1], 3);                          // count of triangle 1
  const FacesFile back = faces_from_bytes(bytes, "f");
  EXPECT_EQ(back.method, "zbuffer");
  EXPECT_EQ(back.views, 12u);
  EXPECT_EQ(back.scene_hash, 0xabcdefu);
  EXPECT_EQ(back.counts, faces().counts);
}

TEST(FacesFile, DamageIsNamed) {
  std::vector<std::uint8_t> bytes = faces_to_bytes(faces());
  EXPECT_EQ(message_of([&] { faces_from_bytes(std::vector<std::uint8_t>(bytes.begin(), bytes.end() - 1), "f"); }),
            fmt::format("corrupted or truncated: the checksum over its {} bytes does not match", bytes.size() - 1));
  std::vector<std::uint8_t> flipped = bytes;
  flipped[30] ^= 1;
  EXPECT_EQ(message_of([&] { faces_from_bytes(flipped, "f"); }),
            fmt::format("corrupted or truncated: the checksum over its {} bytes does not match", bytes.size()));
  std::vector<std::uint8_t> other = bytes;
  other[0] = 'X';
  EXPECT_EQ(message_of([&] { faces_from_bytes(other, "f"); }), "not a Sightline faces file");
  EXPECT_EQ(message_of([&] { faces_from_bytes(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 12), "f"); }),
            "truncated: shorter than the header");
  EXPECT_EQ(message_of([&] { pvs_from_bytes(bytes, "f"); }), "not a Sightline pvs file");
}

TEST(PvsFile, RoundTripsWithOffsetsToEveryCell) {
  const std::vector<std::uint8_t> bytes = pvs_to_bytes(pvs());
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 5), "SLPVS");
  const PvsFile back = pvs_from_bytes(bytes, "p");
  EXPECT_EQ(back.sets, pvs().sets);
  EXPECT_EQ(back.cells, pvs().cells);
  EXPECT_EQ(back.region.max.y, 5.0);
  EXPECT_EQ(back.seed, 9u);
  // The first offset (right after the 100-byte header) is 0, the second cell starts after a u32
  // count and two runs ({0,1,2} and {50}) of two bytes each.
  EXPECT_EQ(bytes[100], 0);
  EXPECT_EQ(bytes[108], 4 + 4);
}

TEST(PvsFile, IdsBeyondTheSceneAreCorruption) {
  PvsFile p = pvs();
  p.sets[1] = {100};
  EXPECT_NE(message_of([&] { pvs_from_bytes(pvs_to_bytes(p), "p"); }).find("corrupted"), std::string::npos);
}

TEST(SurveyFiles, AtomicWriteReplacesWholeFiles) {
  const auto path = sightline::testing::process_temp_path("sightline_survey_atomic") += ".bin";
  write_file_atomically(path, std::string("first version"));
  write_file_atomically(path, std::string("second"));
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "second");
  // A missing directory is made (core/output_file.hpp); one that cannot be, below a file, is an error.
  EXPECT_THROW(write_file_atomically(path / "x", std::string("y")), Error);
  std::filesystem::remove(path);
  EXPECT_THROW(read_file_bytes(path), Error);
}

}  // namespace
}  // namespace sightline::survey
