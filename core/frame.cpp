#include <sightline/frame.hpp>

#include <algorithm>
#include <fmt/format.h>

#include "core/large_buffer.hpp"
#include "core/memory_budget.hpp"

namespace sightline {

Frame make_frame(int width, int height, MemoryLedger& ledger, bool color) {
  ledger.reserve(frame_bytes(width, height, color), fmt::format("a {}x{} frame", width, height), "image");
  Frame frame;
  frame.width = width;
  frame.height = height;
  const std::size_t n = frame.pixel_count();
  if (color) resize_large(frame.color, n, kBackground);
  resize_large(frame.depth, n, kNoDepth);
  resize_large(frame.id, n, kNoHit);
  return frame;
}

Frame make_frame(int width, int height, std::uint64_t memory_budget_bytes) {
  MemoryLedger ledger(memory_budget_bytes);
  return make_frame(width, height, ledger);
}

std::size_t covered_pixels(const Frame& frame) {
  return static_cast<std::size_t>(std::count_if(frame.id.begin(), frame.id.end(), [](std::uint32_t id) { return id != kNoHit; }));
}

}  // namespace sightline
