#include "app/render_methods.hpp"

#include <fmt/format.h>

#include "mesh/error.hpp"
#include "raster/render_zbuffer.hpp"

namespace sightline::app {
namespace {

nlohmann::json primitive_stats_json(const raster::PrimitiveStats& p) {
  return {{"in", p.triangles_in},           {"culled_backface", p.culled_backface},
          {"rejected_outcode", p.rejected_outcode}, {"clipped", p.clipped},
          {"clipped_away", p.clipped_away}, {"degenerate", p.degenerate},
          {"rasterized", p.rasterized}};
}

RenderOutcome render_zbuffer(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  raster::ZBufferOptions options;
  options.subpixel_bits = settings.subpixel_bits;
  options.cull = settings.cull;
  raster::ZBufferStats s;
  RenderOutcome outcome{raster::render_zbuffer_reference(scene, camera, options, &s), {}};
  outcome.stats = {{"triangles", primitive_stats_json(s.primitives)},
                   {"pixels", {{"tested", s.pixels_tested}, {"written", s.pixels_written}}},
                   {"stages_ms", {{"transform", s.transform_ms}, {"raster", s.raster_ms}, {"resolve", s.resolve_ms}}}};
  return outcome;
}

RenderOutcome render_raycast(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  raycast::RayCastStats s;
  RenderOutcome outcome{raycast::render_raycast(scene, camera, settings.raycast, &s), {}};
  outcome.stats = {{"rays", s.rays},
                   {"hits", s.hits},
                   {"mrays_per_s", s.trace_ms > 0 ? double(s.rays) / (s.trace_ms * 1e3) : 0.0},
                   {"stages_ms", {{"bvh_build", s.build_ms}, {"trace", s.trace_ms}, {"resolve", s.resolve_ms}}}};
  return outcome;
}

}  // namespace

const std::vector<std::string>& method_names() {
  static const std::vector<std::string> names{"zbuffer", "raycast"};
  return names;
}

RenderOutcome render_with(const std::string& method, const Scene& scene, const Camera& camera,
                          const RenderSettings& settings) {
  if (method == "zbuffer") return render_zbuffer(scene, camera, settings);
  if (method == "raycast") return render_raycast(scene, camera, settings);
  throw UsageError(fmt::format("unknown method '{}' (known: {})", method, fmt::join(method_names(), ", ")));
}

}  // namespace sightline::app
