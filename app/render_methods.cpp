#include "app/render_methods.hpp"

#include <fmt/format.h>

#include "app/bsp_cache.hpp"
#include "bsp/render_painter.hpp"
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

RenderOutcome render_bsp(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  const std::shared_ptr<BspCache> cache = settings.bsp ? settings.bsp : std::make_shared<BspCache>();
  const bsp::BspTree& tree = cache->tree_for(scene);
  bsp::PainterOptions options;
  options.subpixel_bits = settings.subpixel_bits;
  options.cull = settings.cull;
  bsp::PainterStats s;
  RenderOutcome outcome;
  outcome.frame = bsp::render_painter(scene, tree, camera, options, &s, settings.record_layers ? &outcome.layers : nullptr);
  outcome.composited = true;
  const bsp::TraversalStats& t = s.traversal;
  outcome.stats = {{"tree", cache->report()},
                   {"bsp", bsp_stats_json(tree.stats, tree.parameters)},
                   {"traversal", {{"nodes_visited", t.nodes_visited}, {"subtrees_culled", t.subtrees_culled},
                                  {"fragments_visited", t.fragments_visited}, {"eye_on_plane", t.eye_on_plane},
                                  {"predicates", {{"calls", t.predicates.calls}, {"exact", t.predicates.exact}}}}},
                   {"triangles", primitive_stats_json(s.primitives)},
                   {"pixels", {{"tested", s.pixels_tested}, {"written", s.pixels_written}, {"blended", s.pixels_blended}}},
                   {"stages_ms", {{"tree", cache->report().value("ms", 0.0)}, {"transform", s.transform_ms},
                                  {"draw", s.draw_ms}, {"resolve", s.resolve_ms}}}};
  return outcome;
}

}  // namespace

const std::vector<std::string>& method_names() {
  static const std::vector<std::string> names{"zbuffer", "raycast", "bsp"};
  return names;
}

RenderOutcome render_with(const std::string& method, const Scene& scene, const Camera& camera,
                          const RenderSettings& settings) {
  if (method == "zbuffer") return render_zbuffer(scene, camera, settings);
  if (method == "raycast") return render_raycast(scene, camera, settings);
  if (method == "bsp") return render_bsp(scene, camera, settings);
  throw UsageError(fmt::format("unknown method '{}' (known: {})", method, fmt::join(method_names(), ", ")));
}

}  // namespace sightline::app
