#include "core/reconstruction.hpp"

#include <cmath>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/composite.hpp"
#include "core/invariant.hpp"
#include "core/shading.hpp"

namespace sightline {

std::vector<glm::dvec3> primitive_shades(const Scene& scene, const Camera& camera) {
  std::vector<glm::dvec3> shades(scene.triangles.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, shades.size(), 1 << 12), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i)
      shades[i] = glm::dvec3(shade_primitive(scene, static_cast<std::uint32_t>(i), camera.eye));
  });
  return shades;
}

std::vector<SampleTap> sample_taps(const PixelFilter& filter, glm::dvec2 offset) {
  // Pixel p takes the sample of pixel q = p + (dx, dy), which lies offset + (dx, dy) - 0.5 from its centre.
  std::vector<SampleTap> taps;
  const int reach = static_cast<int>(std::ceil(filter.radius + 0.5));
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      const double w = filter_value(filter, offset.x + dx - 0.5, offset.y + dy - 0.5);
      if (w != 0.0) taps.push_back({dx, dy, w});
    }
  return taps;
}

void write_linear_colors(const LinearImage& image, Frame& frame) {
  SL_CHECK(frame.color.size() == image.color.size());
  for (std::size_t i = 0; i < image.color.size(); ++i) frame.color[i] = glm::vec3(image.color[i]);
}

}  // namespace sightline
