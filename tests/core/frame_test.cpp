#include <sightline/frame.hpp>

#include <gtest/gtest.h>

namespace sightline {
namespace {

TEST(Frame, MakeFrameIsClearedToNoHit) {
  const Frame frame = make_frame(5, 3);
  ASSERT_EQ(frame.pixel_count(), 15u);
  EXPECT_EQ(covered_pixels(frame), 0u);
  for (std::size_t i = 0; i < frame.pixel_count(); ++i) {
    EXPECT_EQ(frame.id[i], kNoHit);
    EXPECT_EQ(frame.depth[i], kNoDepth);
    EXPECT_EQ(frame.color[i], kBackground);
  }
  EXPECT_EQ(frame.index(4, 2), 14u);
}

}  // namespace
}  // namespace sightline
