// The one frame every renderer fills: colour, linear view depth and primitive id per pixel.
//
// Layout: row-major, row 0 is the top row, index = y * width + x.
// - color: linear RGB in float32 (light, not sRGB codes: average, blend and compare it as it is),
//          kBackground where nothing was hit. Converted to 8-bit sRGB only when written to PNG and
//          other 8-bit formats; EXR files hold it as it is. Empty when RenderOptions::color is off.
// - depth: float32 linear view depth (distance along the camera's forward axis), +inf for no hit.
// - id:    uint32 primitive id (global triangle index in scene order), kNoHit for no hit.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <limits>
#include <vector>

#include <sightline/export.hpp>
#include <sightline/scene.hpp>

namespace sightline {

// An 8-bit sRGB pixel with straight alpha: the currency of 8-bit images (PNG output, the 2D canvas).
struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

// The background: sRGB (24, 24, 32), decoded to linear light.
inline const glm::vec3 kBackground{0.009134058702220787f, 0.009134058702220787f, 0.014443843596092545f};
// The same as an 8-bit sRGB pixel (for 8-bit images such as the check's difference images).
inline constexpr Rgba8 kBackgroundSrgb8{24, 24, 32, 255};
inline constexpr float kNoDepth = std::numeric_limits<float>::infinity();

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3> color;  // linear RGB
  std::vector<float> depth;
  std::vector<std::uint32_t> id;

  std::size_t pixel_count() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x); }
  bool hit(std::size_t i) const { return id[i] != kNoHit; }
};

// A linear-RGB image in double precision: anti-aliased colour (Renderer::antialias) and the exact
// images it is measured against. Row-major, row 0 at the top.
struct LinearImage {
  int width = 0, height = 0;
  std::vector<glm::dvec3> color;
};

// A cleared frame: background colour, +inf depth, kNoHit ids. Throws Error(BudgetExceeded, "image", ...)
// when its buffers alone would exceed the memory budget (0: the default, sightline/memory.hpp).
SL_API Frame make_frame(int width, int height, std::uint64_t memory_budget_bytes = 0);

// Number of pixels with a hit.
SL_API std::size_t covered_pixels(const Frame& frame);

}  // namespace sightline
