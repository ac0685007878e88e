#include "core/composite.hpp"

#include <cmath>

#include "core/shading.hpp"

namespace sightline {

glm::vec3 background_linear() { return kBackground; }

float srgb8_to_linear(std::uint8_t v) {
  const double c = v / 255.0;
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

Rgba8 encode_srgb8(const glm::vec3& linear) {
  return {linear_to_srgb8(linear.x), linear_to_srgb8(linear.y), linear_to_srgb8(linear.z), 255};
}

}  // namespace sightline
