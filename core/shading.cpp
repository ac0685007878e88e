#include "core/shading.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace sightline {
namespace {

constexpr float kAmbient = 0.18f;
constexpr float kDiffuse = 0.82f;


}  // namespace

glm::vec3 shade_primitive(const Scene& scene, std::uint32_t id, const glm::dvec3& eye) {
  const Triangle& t = scene.triangles[id];
  const glm::dvec3 p0 = scene.vertices[t[0]], p1 = scene.vertices[t[1]], p2 = scene.vertices[t[2]];
  const glm::dvec3 normal = glm::cross(p1 - p0, p2 - p0);
  const glm::dvec3 to_eye = eye - (p0 + p1 + p2) / 3.0;
  const double lengths = glm::length(normal) * glm::length(to_eye);
  const double cosine = lengths > 0.0 ? std::abs(glm::dot(normal, to_eye)) / lengths : 0.0;
  const float intensity = kAmbient + kDiffuse * static_cast<float>(std::min(cosine, 1.0));
  return scene.mesh_of(id).color * intensity;
}

std::uint8_t linear_to_srgb8(float linear) {
  // 4096 linear steps are finer than any 8-bit sRGB step (the smallest is ~1/3300 near black).
  static const std::array<std::uint8_t, 4097> table = [] {
    std::array<std::uint8_t, 4097> t{};
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double c = static_cast<double>(i) / 4096.0;
      const double srgb = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
      t[i] = static_cast<std::uint8_t>(std::lround(srgb * 255.0));
    }
    return t;
  }();
  const float c = std::clamp(linear, 0.0f, 1.0f);
  return table[static_cast<std::size_t>(std::lround(c * 4096.0f))];
}

void resolve_colors(const Scene& scene, const Camera& camera, Frame& frame) {
  for (std::size_t i = 0; i < frame.pixel_count(); ++i) {
    if (frame.id[i] == kNoHit) {
      frame.color[i] = kBackground;
      continue;
    }
    frame.color[i] = shade_primitive(scene, frame.id[i], camera.eye);
  }
}

void resolve_colors_parallel(const Scene& scene, const Camera& camera, Frame& frame) {
  constexpr std::size_t kCache = 4096;  // direct-mapped by id: a block of rows of a fine mesh shows thousands
  const auto rows = static_cast<std::size_t>(frame.height), width = static_cast<std::size_t>(frame.width);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rows, 8), [&](const tbb::blocked_range<std::size_t>& range) {
    std::array<std::uint32_t, kCache> cached_id;
    std::array<glm::vec3, kCache> cached_color;
    cached_id.fill(kNoHit);
    // By runs of one id (the background, a large triangle): one look-up, then a plain fill.
    const std::uint32_t* ids = frame.id.data();
    glm::vec3* out = frame.color.data();
    const std::size_t end = range.end() * width;
    for (std::size_t i = range.begin() * width; i < end;) {
      const std::uint32_t id = ids[i];
      std::size_t j = i + 1;
      while (j < end && ids[j] == id) ++j;
      glm::vec3 color = kBackground;
      if (id != kNoHit) {
        const std::size_t slot = id % kCache;
        if (cached_id[slot] != id) {
          cached_id[slot] = id;
          cached_color[slot] = shade_primitive(scene, id, camera.eye);
        }
        color = cached_color[slot];
      }
      std::fill(out + i, out + j, color);
      i = j;
    }
  });
}

}  // namespace sightline
