#include "raster/image_io.hpp"

#include "core/composite.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <gtest/gtest.h>

#include <sightline/error.hpp>

namespace sightline::raster {
namespace {

namespace fs = std::filesystem;

class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sightline_image_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static Frame sample_frame() {
    Frame f = make_frame(7, 5);
    for (std::size_t i = 0; i < f.pixel_count(); i += 2) {
      f.id[i] = static_cast<std::uint32_t>(i * 1000003u);
      f.depth[i] = 0.1f + static_cast<float>(i) * 1.25f;
    }
    // Linear light that half floats hold exactly (multiples of 1/64 in [0, 1]), in every pixel.
    for (std::size_t i = 0; i < f.pixel_count(); ++i)
      f.color[i] = {static_cast<float>(i) / 64.0f, 1.0f - static_cast<float>(i) / 64.0f, i % 2 ? 0.125f : 0.5f};
    f.id[1] = 0xFFFFFFFEu;  // the largest valid id survives the round trip
    f.depth[1] = 3.0e38f;
    return f;
  }

  fs::path dir_;
};

// Whether OpenImageIO is mapped into this process (CTest runs each test in a process of its own).
bool open_image_io_is_loaded() {
  std::ifstream maps("/proc/self/maps");
  std::stringstream text;
  text << maps.rdbuf();
  return text.str().find("libOpenImageIO") != std::string::npos;
}

TEST_F(ImageIo, OpenImageIoIsLoadedOnlyWhenAnImageOtherThanExrIsWritten) {
  if (::testing::UnitTest::GetInstance()->total_test_count() > 1 &&
      ::testing::UnitTest::GetInstance()->test_to_run_count() > 1)
    GTEST_SKIP() << "needs a process of its own (run through CTest, or with --gtest_filter on this test)";
  EXPECT_FALSE(open_image_io_is_loaded()) << "the library should not need OpenImageIO until an image is read or written";
  write_aov_exr(sample_frame(), dir_ / "f.exr");  // OpenEXR itself
  EXPECT_EQ(read_aov_exr(dir_ / "f.exr").id, sample_frame().id);
  EXPECT_FALSE(open_image_io_is_loaded()) << "EXR files go through OpenEXR, not OpenImageIO";
  write_color_image(sample_frame(), dir_ / "f.png");
  EXPECT_TRUE(open_image_io_is_loaded());
  int width = 0, height = 0;
  EXPECT_EQ(read_rgba8_image(dir_ / "f.png", width, height).size(), sample_frame().pixel_count());
}

TEST_F(ImageIo, AovRoundTripKeepsIdsAndDepthsBitExact) {
  const Frame f = sample_frame();
  write_aov_exr(f, dir_ / "frame.exr");
  const Frame back = read_aov_exr(dir_ / "frame.exr");
  EXPECT_EQ(back.width, f.width);
  EXPECT_EQ(back.height, f.height);
  EXPECT_EQ(back.id, f.id);
  EXPECT_EQ(back.depth, f.depth);  // includes +inf for no hit
  EXPECT_EQ(back.color, f.color);  // linear values, as stored (these are exact in half precision)
}

TEST_F(ImageIo, AovFloatColourRoundTrips) {
  const Frame f = sample_frame();
  write_aov_exr(f, dir_ / "frame.exr", AovColorFormat::Float);
  EXPECT_EQ(read_aov_exr(dir_ / "frame.exr").color, f.color);
}

TEST_F(ImageIo, AovOfManyRowsRoundTripsStripByStripInEveryColourFormat) {
  // Half colour is converted a strip of rows at a time (and a frame without colour is written as
  // the background): 300 rows are two whole strips and a partial one.
  Frame f = make_frame(33, 300);
  for (std::size_t i = 0; i < f.pixel_count(); ++i) {
    f.id[i] = static_cast<std::uint32_t>(i * 7919u % 100003u);
    f.depth[i] = 0.5f + static_cast<float>(i % 977) * 0.25f;
    f.color[i] = {static_cast<float>(i % 64) / 64.0f, static_cast<float>((i / 64) % 64) / 64.0f, static_cast<float>(i % 3) / 4.0f};
  }
  for (const AovColorFormat format : {AovColorFormat::Half, AovColorFormat::Float}) {
    write_aov_exr(f, dir_ / "frame.exr", format);
    const Frame back = read_aov_exr(dir_ / "frame.exr");
    EXPECT_EQ(back.id, f.id);
    EXPECT_EQ(back.depth, f.depth);
    EXPECT_EQ(back.color, f.color);  // exact in half: multiples of 1/64 in [0, 1]
    Frame dark = f;
    dark.color.clear();
    write_aov_exr(dark, dir_ / "dark.exr", format);
    const Frame background = read_aov_exr(dir_ / "dark.exr");
    EXPECT_EQ(background.id, f.id);
    ASSERT_EQ(background.color.size(), f.pixel_count());
    for (const glm::vec3& c : background.color)
      ASSERT_NEAR(c.z, kBackground.z, format == AovColorFormat::Half ? 1e-5 : 0.0);
  }
}

TEST_F(ImageIo, PngRoundTripIsExact) {
  const Frame f = sample_frame();
  write_color_image(f, dir_ / "frame.png");
  int w = 0, h = 0;
  std::vector<Rgba8> srgb;  // a PNG holds the frame's linear colour as 8-bit sRGB
  for (const glm::vec3& c : f.color) srgb.push_back(encode_srgb8(c));
  EXPECT_EQ(read_rgba8_image(dir_ / "frame.png", w, h), srgb);
  EXPECT_EQ(w, 7);
  EXPECT_EQ(h, 5);
}

TEST_F(ImageIo, UnknownExtensionIsAnErrorAndLeavesNoFile) {
  EXPECT_THROW(write_color_image(sample_frame(), dir_ / "frame.notaformat"), Error);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(ImageIo, AovMustBeExr) {
  EXPECT_THROW(write_aov_exr(sample_frame(), dir_ / "frame.png"), Error);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(ImageIo, ReadingAMissingFileNamesIt) {
  try {
    read_aov_exr(dir_ / "missing.exr");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.exr"), std::string::npos);
    EXPECT_EQ(e.kind(), ErrorKind::FileIo);
  }
}

}  // namespace
}  // namespace sightline::raster
