// Straight-alpha "over" compositing in linear RGB: the one definition shared by the BSP painter
// and the ray-cast reference that gathers every hit, so both round identically.
#pragma once

#include <glm/vec3.hpp>

#include <sightline/frame.hpp>

namespace sightline {

// src over dst with straight alpha: src * alpha + dst * (1 - alpha), per channel.
inline glm::vec3 composite_over(const glm::vec3& dst, const glm::vec3& src, float alpha) {
  return glm::vec3(src.x * alpha + dst.x * (1.0f - alpha), src.y * alpha + dst.y * (1.0f - alpha),
                   src.z * alpha + dst.z * (1.0f - alpha));
}

// kBackground (linear RGB).
glm::vec3 background_linear();

// 8-bit sRGB code -> linear [0, 1].
float srgb8_to_linear(std::uint8_t v);

// Linear RGB -> opaque 8-bit sRGB.
Rgba8 encode_srgb8(const glm::vec3& linear);

}  // namespace sightline
