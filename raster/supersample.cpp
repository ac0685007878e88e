#include "raster/supersample.hpp"
#include "core/clock.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/invariant.hpp"
#include "core/composite.hpp"
#include "core/shading.hpp"
#include "core/view_transform.hpp"
#include "raster/zbuffer_renderer.hpp"

namespace sightline::raster {
namespace {

using Clock = StageClock;

// The scene sheared so that the image moves by -shift pixels: what lay at pixel position
// c + shift is drawn at c. x_c / w shifts by -2 shift.x / W, y_c / w by +2 shift.y / H; linear
// depth is unchanged (the shear is along right and up). An orthographic image (w = 1) moves with
// a translation.
void shear_vertices(const Scene& scene, const ViewTransform& view, glm::dvec2 shift, Scene& out) {
  const double a = -2.0 * shift.x / (view.width * view.scale_x), b = 2.0 * shift.y / (view.height * view.scale_y);
  const glm::dvec3 direction = a * view.right + b * view.up;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scene.vertices.size(), 1 << 14), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i)
      out.vertices[i] = scene.vertices[i] + (view.orthographic ? 1.0 : view.depth_of(scene.vertices[i])) * direction;
  });
}

}  // namespace

LinearImage render_supersampled_zbuffer(const Scene& scene, const Camera& camera, const SamplingSpec& spec,
                                        const PixelFilter& filter, const ZBufferOptions& options, SupersampleStats* stats) {
  validate_filter(filter);
  if (!pattern_is_shared(spec.pattern))
    throw Error(ErrorKind::InvalidArgument, "AntiAliasing::sampling",
                sampling_name(spec) + " draws its samples per pixel; the z-buffer path takes shared patterns only");
  SupersampleStats local;
  SupersampleStats& s = stats ? *stats : local;
  s = {};
  const std::size_t w = static_cast<std::size_t>(camera.width), n = w * static_cast<std::size_t>(camera.height);
  MemoryLedger own(0);
  MemoryLedger& ledger = options.ledger ? *options.ledger : own;
  // The filtered image and its weights, the shades, and a sheared copy of the vertices.
  ledger.reserve(n * (sizeof(glm::dvec3) + sizeof(double)) + scene.triangles.size() * sizeof(glm::dvec3),
                 fmt::format("the {}x{} supersampled image", camera.width, camera.height), "image");
  if (spec.samples > 1)
    ledger.reserve(scene.vertices.size() * sizeof(glm::dvec3) + scene.triangles.size() * (sizeof(Triangle) + 4),
                   "the sheared copy of the scene", "image");
  const ViewTransform view = make_view_transform(camera);
  const std::vector<glm::dvec3> shades = primitive_shades(scene, camera);
  const glm::dvec3 background(background_linear());
  LinearImage image{camera.width, camera.height, std::vector<glm::dvec3>(n, glm::dvec3(0.0))};
  std::vector<double> weight(n, 0.0);
  Scene sheared;
  ZBufferRenderer renderer;
  Frame frame;
  ZBufferOptions z = options;
  z.resolve_colors = false;
  // One z-buffer serves every sample, reusing its frame: counted once, by its peak, in a ledger
  // limited to what the budget has left.
  MemoryLedger per_sample(ledger.available() + 1);
  z.ledger = &per_sample;
  for (int k = 0; k < spec.samples; ++k) {
    // Visibility of sample k in every pixel.
    auto start = Clock::now();
    const glm::dvec2 offset = sample_offset(spec, 0, 0, k);
    const glm::dvec2 shift = offset - glm::dvec2(0.5);
    if (shift == glm::dvec2(0.0)) {
      renderer.render(scene, camera, z, frame);
    } else {
      if (sheared.vertices.empty()) sheared = scene;
      shear_vertices(scene, view, shift, sheared);
      renderer.render(sheared, camera, z, frame);
    }
    ++s.frames;
    s.samples += n;
    s.visibility_ms += elapsed_ms(start);
    // Gather: pixel p takes the sample of pixel p + (dx, dy) with weight w.
    start = Clock::now();
    const std::vector<SampleTap> taps = sample_taps(filter, offset);
    tbb::parallel_for(0, camera.height, [&](int y) {
      for (int x = 0; x < camera.width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
        for (const SampleTap& t : taps) {
          const int qx = x + t.dx, qy = y + t.dy;
          if (qx < 0 || qy < 0 || qx >= camera.width || qy >= camera.height) continue;
          const std::uint32_t id = frame.id[frame.index(qx, qy)];
          image.color[i] += t.w * (id == kNoHit ? background : shades[id]);
          weight[i] += t.w;
        }
      }
    });
    s.filter_ms += elapsed_ms(start);
  }
  ledger.reserve(per_sample.peak(), "the z-buffer frame of each sample", "image");  // fits: it was limited above
  const auto start = Clock::now();
  for (std::size_t i = 0; i < n; ++i) image.color[i] /= weight[i];
  s.filter_ms += elapsed_ms(start);
  return image;
}

}  // namespace sightline::raster
