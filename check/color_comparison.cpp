#include "check/color_comparison.hpp"

#include "core/composite.hpp"

#include <algorithm>
#include <cmath>

#include "check/pixel_classifier.hpp"
#include "core/exact_predicates.hpp"
#include "core/invariant.hpp"

namespace sightline::check {

ColorStats compare_colors(const Scene& scene, const Camera& camera, const Frame& method,
                          const std::vector<std::vector<std::uint32_t>>& method_layers, const Frame& reference,
                          const raycast::AllHitsCaster& caster, int subpixel_bits, const glm::dvec3& local_origin) {
  SL_CHECK(method.width == reference.width && method.height == reference.height);
  const ViewTransform view = make_view_transform(camera);
  const PixelClassifier classifier(scene, view, subpixel_bits, local_origin);
  const auto on_an_edge = [&](int x, int y, std::uint32_t id) {
    const Triangle& t = scene.triangles[id];
    const double tolerance = classifier.triangle_tolerance_px(id);
    for (int e = 0; e < 3; ++e)
      if (pixel_centre_near_segment(view, x, y, scene.vertices[t[e]], scene.vertices[t[(e + 1) % 3]], tolerance))
        return true;
    return false;
  };
  ColorStats s;
  s.pixels = method.pixel_count();
  for (int y = 0; y < method.height; ++y)
    for (int x = 0; x < method.width; ++x) {
      const std::size_t i = method.index(x, y);
      const Rgba8 a = encode_srgb8(method.color[i]), b = encode_srgb8(reference.color[i]);  // levels of the 8-bit output
      const std::array<int, 3> d{std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)};
      bool above = false;
      for (std::size_t c = 0; c < 3; ++c) {
        s.max_levels[c] = std::max(s.max_levels[c], static_cast<double>(d[c]));
        s.sum_sq_levels[c] += static_cast<double>(d[c]) * d[c];
        above |= d[c] > 1;
      }
      if (!above) continue;
      ++s.above_one_level;
      // An edge of anything either side drew here, or two reference layers at a tie.
      std::vector<std::uint32_t> candidates = method_layers.empty() ? std::vector<std::uint32_t>{} : method_layers[i];
      if (method.id[i] != kNoHit) candidates.push_back(method.id[i]);
      const std::vector<raycast::LayerHit> layers = caster.hits(view, x, y);
      for (const raycast::LayerHit& layer : layers) candidates.push_back(layer.id);
      // (A near or far plane's cut through a triangle is an edge of what is drawn, as in the ids' classes.)
      bool explained = std::any_of(candidates.begin(), candidates.end(),
                                   [&](std::uint32_t id) { return on_an_edge(x, y, id) || classifier.on_clip_boundary(x, y, id); });
      for (std::size_t k = 1; k < layers.size() && !explained; ++k)
        explained = classifier.classify(x, y, layers[k - 1].id, layers[k].id).cls == PixelClass::DepthTie;
      if (explained) {
        ++s.explained;
      } else if (s.unexplained_x < 0) {
        s.unexplained_x = x;
        s.unexplained_y = y;
      }
    }
  return s;
}

}  // namespace sightline::check
