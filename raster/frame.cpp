#include "raster/frame.hpp"

#include <algorithm>

namespace sightline {

Frame make_frame(int width, int height) {
  Frame frame;
  frame.width = width;
  frame.height = height;
  const std::size_t n = frame.pixel_count();
  frame.color.assign(n, kBackground);
  frame.depth.assign(n, kNoDepth);
  frame.id.assign(n, kNoHit);
  return frame;
}

std::size_t covered_pixels(const Frame& frame) {
  return static_cast<std::size_t>(std::count_if(frame.id.begin(), frame.id.end(), [](std::uint32_t id) { return id != kNoHit; }));
}

}  // namespace sightline
