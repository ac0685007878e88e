#include <sightline/frame.hpp>

#include <algorithm>
#include <fmt/format.h>

#include "core/memory_budget.hpp"

namespace sightline {

Frame make_frame(int width, int height, std::uint64_t memory_budget_bytes) {
  // Colour, depth and id, plus about as much again in every renderer's working buffers.
  const std::uint64_t pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  MemoryBudget{memory_budget_bytes}.require(2 * pixels * (sizeof(glm::vec3) + sizeof(float) + sizeof(std::uint32_t)),
                                            fmt::format("a {}x{} frame", width, height), "image");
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
