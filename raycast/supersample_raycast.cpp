#include "raycast/supersample_raycast.hpp"
#include "core/clock.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "core/composite.hpp"
#include "core/view_transform.hpp"

namespace sightline::raycast {
namespace {

using Clock = StageClock;

constexpr int kBandRows = 16;

struct SampleRay {
  glm::dvec3 origin, direction;
};

// The ray through image position (sx, sy), forward component 1 (t = linear depth): from the eye,
// or for an orthographic view from that position on the eye's plane, along forward.
SampleRay sample_ray(const ViewTransform& view, double sx, double sy) {
  const double u = 2.0 * sx / view.width - 1.0, v = 1.0 - 2.0 * sy / view.height;
  return {view.ndc_ray_origin(u, v), view.orthographic ? view.forward : view.ndc_ray_direction(u, v)};
}

}  // namespace

LinearImage render_supersampled_raycast(const Scene& scene, const RayCaster& caster, const Camera& camera,
                                                const SamplingSpec& spec, const PixelFilter& filter,
                                                SupersampleStats* stats, MemoryLedger* ledger) {
  validate_filter(filter);
  {
    MemoryLedger own(0);
    MemoryLedger& l = ledger ? *ledger : own;
    // The image, the shades, and the samples of one band of rows with the rows its filter reaches.
    const int band_rows = std::min(camera.height, kBandRows + 2 * (static_cast<int>(std::ceil(filter.radius + 0.5)) - 1));
    l.reserve(static_cast<std::uint64_t>(camera.width) * static_cast<std::uint64_t>(camera.height) * sizeof(glm::dvec3) +
                  scene.triangles.size() * sizeof(glm::dvec3) +
                  static_cast<std::uint64_t>(band_rows) * static_cast<std::uint64_t>(camera.width) *
                      static_cast<std::uint64_t>(spec.samples) * (sizeof(glm::dvec3) + sizeof(glm::dvec2)),
              fmt::format("the {}x{} image of {} rays per pixel", camera.width, camera.height, spec.samples), "image");
  }
  SupersampleStats local;
  SupersampleStats& s = stats ? *stats : local;
  s = {};
  const ViewTransform view = make_view_transform(camera);
  const std::vector<glm::dvec3> shades = primitive_shades(scene, camera);
  const glm::dvec3 background(background_linear());
  const int width = camera.width, height = camera.height, n = spec.samples;
  // A sample of pixel q is at least |q - p| - 0.5 from p's centre in x and in y.
  const int reach = static_cast<int>(std::ceil(filter.radius + 0.5)) - 1;
  LinearImage image{width, height, std::vector<glm::dvec3>(static_cast<std::size_t>(width) * static_cast<std::size_t>(height))};
  std::vector<glm::dvec3> sample_color;
  std::vector<glm::dvec2> sample_position;  // offsets, kept so the gather need not hash again
  for (int y0 = 0; y0 < height; y0 += kBandRows) {
    const int y1 = std::min(height, y0 + kBandRows), r0 = std::max(0, y0 - reach), r1 = std::min(height, y1 + reach);
    // Cast every sample of rows [r0, r1).
    auto start = Clock::now();
    const std::size_t row_samples = static_cast<std::size_t>(width) * static_cast<std::size_t>(n);
    sample_color.assign(static_cast<std::size_t>(r1 - r0) * row_samples, glm::dvec3(0.0));
    sample_position.assign(sample_color.size(), glm::dvec2(0.0));
    tbb::parallel_for(r0, r1, [&](int y) {
      for (int x = 0; x < width; ++x)
        for (int k = 0; k < n; ++k) {
          const glm::dvec2 o = sample_offset(spec, x, y, k);
          const SampleRay ray = sample_ray(view, x + o.x, y + o.y);
          const auto hit = caster.intersect(ray.origin, ray.direction, camera.near, camera.far);
          const std::size_t i = static_cast<std::size_t>(y - r0) * row_samples + static_cast<std::size_t>(x) * static_cast<std::size_t>(n) +
                                static_cast<std::size_t>(k);
          sample_color[i] = hit ? shades[hit->id] : background;
          sample_position[i] = o;
        }
    });
    s.samples += static_cast<std::uint64_t>(r1 - r0) * row_samples;
    s.visibility_ms += elapsed_ms(start);
    // Gather into rows [y0, y1): pixel p weighs each sample of its neighbours by its filter.
    start = Clock::now();
    tbb::parallel_for(y0, y1, [&](int y) {
      for (int x = 0; x < width; ++x) {
        glm::dvec3 sum(0.0);
        double weight = 0.0;
        for (int qy = std::max(r0, y - reach); qy <= std::min(r1 - 1, y + reach); ++qy)
          for (int qx = std::max(0, x - reach); qx <= std::min(width - 1, x + reach); ++qx)
            for (int k = 0; k < n; ++k) {
              const std::size_t i = static_cast<std::size_t>(qy - r0) * row_samples +
                                    static_cast<std::size_t>(qx) * static_cast<std::size_t>(n) + static_cast<std::size_t>(k);
              const glm::dvec2 o = sample_position[i];
              const double w = filter_value(filter, qx + o.x - (x + 0.5), qy + o.y - (y + 0.5));
              if (w == 0.0) continue;
              sum += w * sample_color[i];
              weight += w;
            }
        image.color[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] = sum / weight;
      }
    });
    s.filter_ms += elapsed_ms(start);
  }
  return image;
}

}  // namespace sightline::raycast
