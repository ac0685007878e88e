#include "check/frame_comparison.hpp"

#include <cmath>

#include "core/invariant.hpp"

namespace sightline::check {

FrameComparison compare_frames(const Scene& scene, const Camera& camera, const Frame& method, const Frame& reference,
                               int subpixel_bits, const glm::dvec3& local_origin, std::size_t max_listed_errors,
                               std::shared_ptr<const LensPoints> lens) {
  SL_CHECK(method.width == reference.width && method.height == reference.height);
  SL_CHECK(method.width == camera.width && method.height == camera.height);
  const ViewTransform view = with_lens(make_view_transform(camera), std::move(lens));
  const PixelClassifier classifier(scene, view, subpixel_bits, local_origin);
  FrameComparison result;
  ComparisonStats& s = result.stats;
  result.classes.assign(method.pixel_count(), PixelClass::Agree);
  s.pixels = method.pixel_count();
  for (int y = 0; y < method.height; ++y)
    for (int x = 0; x < method.width; ++x) {
      const std::size_t i = method.index(x, y);
      const std::uint32_t m = method.id[i], r = reference.id[i];
      if (r != kNoHit) ++s.covered_reference;
      if (m == r) {
        ++s.agree;
        if (r != kNoHit) {
          const double rel = std::abs(double(method.depth[i]) - double(reference.depth[i])) / double(reference.depth[i]);
          s.depth_rel_max = std::max(s.depth_rel_max, rel);
          s.depth_rel_sum_sq += rel * rel;
          ++s.depth_samples;
        }
        continue;
      }
      const Classification c = classifier.classify(x, y, m, r);
      result.classes[i] = c.cls;
      ClassCounts& counts = (m != kNoHit && r != kNoHit) ? s.id_mismatch : s.hit_miss;
      switch (c.cls) {
        case PixelClass::Edge: ++counts.edge; break;
        case PixelClass::DepthTie: ++counts.depth_tie; break;
        default: ++counts.error; break;
      }
      if (c.cls == PixelClass::Error && result.errors.size() < max_listed_errors)
        result.errors.push_back({x, y, m, r, method.depth[i], reference.depth[i], c.reason});
    }
  return result;
}

}  // namespace sightline::check
