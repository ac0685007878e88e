// One frame of each method, and anti-aliased colour, from the options every method shares
// (sightline/options.hpp) to each renderer's own.
#include <fmt/format.h>

#include <sightline/error.hpp>

#include "bsp/bsp_tree.hpp"
#include "bsp/exact_coverage.hpp"
#include "bsp/render_painter.hpp"
#include "core/clock.hpp"
#include "core/pixel_filter.hpp"
#include "core/sample_pattern.hpp"
#include "engine/renderer_p.hpp"
#include "raster/depth_sort.hpp"
#include "raster/fixed_point.hpp"
#include "raster/irregular_zbuffer.hpp"
#include "raster/render_zbuffer.hpp"
#include "raster/scanline_surfaces.hpp"
#include "raster/supersample.hpp"
#include "raster/warnock.hpp"
#include "raycast/supersample_raycast.hpp"

namespace sightline::engine {
namespace {

raster::ZBufferOptions zbuffer_options(const RenderOptions& o, MemoryLedger& ledger) {
  raster::ZBufferOptions z;
  z.subpixel_bits = o.subpixel_bits;
  z.cull = o.cull;
  z.path = o.experimental.raster;
  z.isa = o.experimental.isa;
  z.exact_depth_ties = o.experimental.exact_depth_ties;
  z.resolve_colors = o.color;
  z.depth_format = o.depth_format;
  z.ledger = &ledger;
  return z;
}

raster::SurfaceOptions surface_options(const RenderOptions& o, MemoryLedger& ledger) { return {o.subpixel_bits, o.cull, &ledger}; }

ZBufferStats render_zbuffer(const RendererState& impl, const Camera& camera, const RenderOptions& o, Frame& frame,
                            MemoryLedger& ledger) {
  raster::ZBufferOptions z = zbuffer_options(o, ledger);
  const std::shared_ptr<const raster::PlaneGroups> planes = impl.plane_groups();
  z.planes = planes.get();
  ZBufferStats s;
  if (camera.distortion) {
    raster::validate_irregular_options(z);  // before the lens's samples are made
    const std::shared_ptr<const raster::DistortedSamples> samples = impl.distorted_samples(camera, o.subpixel_bits);
    raster::render_zbuffer_irregular(*impl.scene, camera, z, frame, &s, samples.get());
    if (!planes) impl.note_depth_ties(s.exact_depth_ties);
    return s;
  }
  if (o.experimental.raster == RasterPath::Reference || o.depth_format != DepthFormat::InverseW) {
    frame = raster::render_zbuffer_reference(*impl.scene, camera, z, &s);
    if (!o.color) frame.color.clear();
    if (!planes) impl.note_depth_ties(s.exact_depth_ties);
    return s;
  }
  // The fast path keeps its buffers between frames: one z-buffer per concurrent call, pooled.
  std::unique_ptr<raster::ZBufferRenderer> renderer = impl.take_zbuffer();
  z.clusters = &impl.clusters();
  try {
    renderer->render(*impl.scene, camera, z, frame, &s);
  } catch (...) {
    impl.give_back(std::move(renderer));
    throw;
  }
  impl.give_back(std::move(renderer));
  if (!planes) impl.note_depth_ties(s.exact_depth_ties);
  return s;
}

PainterStats render_bsp(const RendererState& impl, const Camera& camera, const RenderOptions& o, RenderResult& result,
                        MemoryLedger& ledger) {
  // The frame (the painter draws into it, no canvas beside it) is held back while the tree is
  // (perhaps) built, so that a budget too small for the picture is said before seconds of
  // building, not after.
  const std::uint64_t picture = frame_bytes(camera.width, camera.height, o.color);
  ledger.reserve(picture, fmt::format("the painter's {}x{} frame", camera.width, camera.height));
  const std::shared_ptr<const bsp::Tree> tree = impl.bsp_tree({}, &ledger);
  ledger.try_add(-static_cast<std::int64_t>(picture));  // render_painter counts them itself
  bsp::PainterOptions p;
  p.subpixel_bits = o.subpixel_bits;
  p.cull = o.cull;
  p.color = o.color;
  p.ledger = &ledger;
  PainterStats s;
  bsp::render_painter(*impl.scene, *tree, camera, p, result.frame, &s, o.record_layers ? &result.layers : nullptr);
  result.composited = true;
  return s;
}

}  // namespace

void validate_render_options(const RenderOptions& o) {
  raster::validate_subpixel_bits(o.subpixel_bits);
  if (o.threads < 0 || o.threads > kMaxThreads)
    throw Error(ErrorKind::InvalidArgument, "RenderOptions::threads",
                fmt::format("must be 0..{} (0: all cores), got {}", kMaxThreads, o.threads));
}

void refuse_distortion(const Camera& camera, const std::string& what) {
  if (!camera.distortion) return;
  throw Error(ErrorKind::InvalidArgument, "camera",
              fmt::format("{} cannot take a camera with lens distortion ({} model): only the ray caster (method "
                          "raycast) and the z-buffer (method zbuffer) sample each pixel's undistorted ray so far",
                          what, distortion_model_name(camera.distortion->model)));
}

void render_method(const RendererState& impl, const Camera& camera, Method method, const RenderOptions& o, RenderResult& r) {
  if (method != Method::RayCast && method != Method::ZBuffer) refuse_distortion(camera, fmt::format("method {}", method_name(method)));
  if (method != Method::RayCast) {
    raster::validate_fixed_point_range(camera.width, camera.height, o.subpixel_bits);
    raster::validate_orthographic_magnification(camera, impl.scene->bounds);
  }
  const auto start = StageClock::now();
  const Scene& scene = *impl.scene;
  MemoryLedger ledger(o.memory_budget_bytes);
  // Only the frame's buffers are kept from the last result (the z-buffer and the painter render
  // into them).
  r.stats = {};
  r.composited = false;
  r.layers.clear();
  r.stats.method = method;
  switch (method) {
    case Method::ZBuffer: r.stats.detail = render_zbuffer(impl, camera, o, r.frame, ledger); break;
    case Method::RayCast: {
      const raycast::RayCaster& caster = impl.ray_caster(&ledger);
      RayCastStats s;
      r.frame = caster.render(camera, &s, &ledger);
      s.build_ms = caster.build_ms();
      r.stats.detail = s;
      break;
    }
    case Method::Bsp: r.stats.detail = render_bsp(impl, camera, o, r, ledger); break;
    case Method::DepthSort: {
      DepthSortStats s;
      r.frame = raster::render_depth_sort(scene, camera, surface_options(o, ledger), &s);
      r.stats.detail = s;
      break;
    }
    case Method::Scanline: {
      ScanlineStats s;
      r.frame = raster::render_scanline(scene, camera, surface_options(o, ledger), &s);
      r.stats.detail = s;
      break;
    }
    case Method::Warnock: {
      WarnockStats s;
      r.frame = raster::render_warnock(scene, camera, surface_options(o, ledger), &s);
      r.stats.detail = s;
      break;
    }
  }
  // Every method honours `color`; the z-buffer and the painter skip the work itself.
  if (!o.color) r.frame.color.clear();
  r.stats.ms = elapsed_ms(start);
  r.stats.memory_bytes = ledger.peak();
}

AntialiasResult render_antialiased(const RendererState& impl, const Camera& camera, const AntiAliasing& aa,
                                   const RenderOptions& o) {
  refuse_distortion(camera, "anti-aliasing");
  validate_filter(aa.filter);
  if (!aa.exact) validate_sampling(aa.sampling, "AntiAliasing::sampling");
  const auto start = StageClock::now();
  const Scene& scene = *impl.scene;
  MemoryLedger ledger(o.memory_budget_bytes);
  AntialiasResult result;
  if (aa.exact) {
    const std::shared_ptr<const bsp::Tree> tree = impl.bsp_tree({}, &ledger);
    ExactCoverageStats s;
    bsp::CoverageImage image = bsp::render_exact_coverage(scene, *tree, camera, {aa.filter, o.cull, &ledger}, &s);
    result.image = {image.width, image.height, std::move(image.color)};
    result.stats.exact = s;
  } else {
    SupersampleStats s;
    if (pattern_is_shared(aa.sampling.pattern)) {
      result.image = raster::render_supersampled_zbuffer(scene, camera, aa.sampling, aa.filter, zbuffer_options(o, ledger), &s);
      result.stats.visibility = Method::ZBuffer;
    } else {
      result.image =
          raycast::render_supersampled_raycast(scene, impl.ray_caster(&ledger), camera, aa.sampling, aa.filter, &s, &ledger);
      result.stats.visibility = Method::RayCast;
    }
    result.stats.supersample = s;
  }
  result.stats.ms = elapsed_ms(start);
  result.stats.memory_bytes = ledger.peak();
  return result;
}

}  // namespace sightline::engine
