// The exact scalar z-buffer: the reference every faster path must equal pixel for pixel.
#include <chrono>
#include <fmt/format.h>

#include <sightline/error.hpp>
#include "raster/depth_format.hpp"
#include "raster/depth_tie.hpp"
#include "core/clock.hpp"
#include "raster/rasterize_triangle.hpp"
#include "raster/render_zbuffer.hpp"
#include "core/shading.hpp"

namespace sightline::raster {
namespace {

using Clock = StageClock;


// Rasterizes every primitive in id order into keys (larger = nearer); key_at(t, e0, e1, e2) gives
// a sample's key and wins(z, stored, id, stored_id, x, y) decides the depth test.
template <class Key, class KeyAt, class Wins>
void draw_primitives(const Scene& scene, const PreparedView& prepared, Frame& frame, std::vector<Key>& keys,
                     KeyAt&& key_at, Wins&& wins, ZBufferStats& s) {
  SetupBatch batch;
  const auto primitive_count = static_cast<std::uint32_t>(scene.triangles.size());
  for (std::uint32_t id = 0; id < primitive_count; ++id) {
    const std::size_t n = setup_primitive(scene, prepared, id, batch, s.primitives);
    for (std::size_t k = 0; k < n; ++k) {
      const TriangleSetup& t = batch[k];
      for_each_covered_pixel(t, prepared.mapping, [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
        ++s.pixels_tested;
        const std::size_t i = frame.index(x, y);
        const Key z = key_at(t, e0, e1, e2);
        if (wins(z, keys[i], id, frame.id[i], x, y)) {
          keys[i] = z;
          frame.id[i] = id;
          ++s.pixels_written;
        }
      });
    }
  }
}

}  // namespace

void inverse_depth_to_linear(const std::vector<float>& inv_w, std::vector<float>& depth, const DepthReadout& readout) {
  depth.resize(inv_w.size());
  for (std::size_t i = 0; i < inv_w.size(); ++i) depth[i] = inv_w[i] > 0.0f ? linear_depth(inv_w[i], readout) : kNoDepth;
}

Frame render_zbuffer_reference(const Scene& scene, const Camera& camera, const ZBufferOptions& options,
                               ZBufferStats* stats) {
  validate_subpixel_bits(options.subpixel_bits);
  if (camera.orthographic && options.depth_format != DepthFormat::InverseW)
    throw Error(ErrorKind::InvalidArgument, "RenderOptions::depth_format",
                fmt::format("the depth-format experiments encode a pinhole's 1/w; an orthographic camera takes the "
                            "engine's own format only, got {}",
                            depth_format_name(options.depth_format)));
  ZBufferStats local;
  ZBufferStats& s = stats ? *stats : local;
  s = {};
  MemoryLedger own(0);
  MemoryLedger& ledger = options.ledger ? *options.ledger : own;

  // The frame first: it is most of the need, so a budget too small for it says so.
  Frame frame = make_frame(camera.width, camera.height, ledger, options.resolve_colors);

  // Transform every vertex once.
  auto start = Clock::now();
  const PreparedView prepared = prepare_view(scene, camera, options.subpixel_bits, options.cull, &ledger);
  s.transform_ms = elapsed_ms(start);

  // Rasterize primitives in id order into the engine's float32 1/w buffer, or into keys of
  // another depth format (raster/depth_format.hpp).
  start = Clock::now();
  const std::uint64_t pixels = frame.pixel_count();
  if (options.depth_format == DepthFormat::InverseW) {
    ledger.reserve(pixels * sizeof(float), "the reference z-buffer's 1/w buffer");
    std::vector<float> inv_w(frame.pixel_count(), 0.0f);  // 0 = infinitely far
    // Float32 decides unless two depths are within its error of each other; then the planes are
    // compared exactly along the pixel-centre ray (raster/depth_tie.hpp).
    const DepthTieResolver resolver(scene, prepared.view, options.exact_depth_ties, options.planes);
    draw_primitives(scene, prepared, frame, inv_w,
                    [](const TriangleSetup& t, std::int64_t e0, std::int64_t e1, std::int64_t e2) { return t.inv_w_at(e0, e1, e2); },
                    [&](float z, float stored, std::uint32_t id, std::uint32_t stored_id, int x, int y) {
                      return depth_test_wins(z, stored, id, stored_id, x, y, resolver, &s.exact_depth_ties);
                    },
                    s);
    s.exact_tie_multiprecision = resolver.multiprecision_evaluations();
    s.raster_ms = elapsed_ms(start);
    start = Clock::now();
    inverse_depth_to_linear(inv_w, frame.depth, depth_readout(prepared.mapping));
  } else {
    const DepthEncoder encoder(options.depth_format, prepared.view.near, prepared.view.far);
    ledger.reserve(pixels * sizeof(double), "the reference z-buffer's depth keys");
    std::vector<double> keys(frame.pixel_count(), kClearedKey);
    draw_primitives(scene, prepared, frame, keys,
                    [&](const TriangleSetup& t, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
                      return encoder.encode(t.inv_w_at_exact(e0, e1, e2));
                    },
                    // The depth-format experiments keep the plain strict test: they measure what
                    // their storage loses, and the first-drawn triangle keeps equal keys.
                    [](double z, double stored, std::uint32_t, std::uint32_t, int, int) { return z > stored; },
                    s);
    s.raster_ms = elapsed_ms(start);
    start = Clock::now();
    frame.depth.resize(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i)
      frame.depth[i] = keys[i] > kClearedKey ? static_cast<float>(encoder.decode(keys[i])) : kNoDepth;
  }

  // Resolve colour.
  if (options.resolve_colors) resolve_colors(scene, camera, frame);
  s.resolve_ms = elapsed_ms(start);
  return frame;
}

}  // namespace sightline::raster
