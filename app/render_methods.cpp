#include "app/render_methods.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <map>

#include "app/bsp_cache.hpp"
#include "bsp/render_painter.hpp"
#include <sightline/error.hpp>
#include "app/usage_error.hpp"
#include "raster/depth_sort.hpp"
#include "raster/render_zbuffer.hpp"
#include "raster/scanline_surfaces.hpp"
#include "raster/warnock.hpp"

namespace sightline::app {
namespace {

nlohmann::json primitive_stats_json(const raster::PrimitiveStats& p) {
  return {{"in", p.triangles_in},           {"culled_backface", p.culled_backface},
          {"rejected_outcode", p.rejected_outcode}, {"clipped", p.clipped},
          {"clipped_away", p.clipped_away}, {"degenerate", p.degenerate},
          {"rasterized", p.rasterized}};
}

nlohmann::json binning_stats_json(const raster::BinningStats& b) {
  return {{"isa", b.isa},
          {"tiles", b.tiles},
          {"tiles_untouched", b.tiles_untouched},
          {"setup_triangles", b.setup_triangles},
          {"kernel_tier", {{"int32", b.kernel_tier[0]}, {"double", b.kernel_tier[1]}, {"int64", b.kernel_tier[2]}}},
          {"point_triangles", b.point_triangles},
          {"point_samples", b.point_samples},
          {"bin_entries", b.bin_entries},
          {"binning_bytes", b.binning_bytes},
          {"tile_edge_rejected", b.tile_edge_rejected},
          {"tile_depth_rejected", b.tile_depth_rejected},
          {"blocks_visited", b.blocks_visited},
          {"blocks_edge_rejected", b.blocks_edge_rejected},
          {"blocks_depth_rejected", b.blocks_depth_rejected},
          {"blocks_rasterized", b.blocks_rasterized},
          {"triangles_depth_rejected", b.triangles_depth_rejected}};
}

RenderOutcome render_zbuffer(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  raster::ZBufferOptions options;
  options.subpixel_bits = settings.subpixel_bits;
  options.cull = settings.cull;
  options.path = settings.raster;
  options.depth_format = settings.depth_format;
  raster::ZBufferStats s;
  RenderOutcome outcome{raster::render_zbuffer(scene, camera, options, &s), {}};
  const bool fast = settings.raster == raster::RasterPath::Fast && settings.depth_format == raster::DepthFormat::InverseW;
  outcome.stats = {{"raster", fast ? "fast" : "reference"},
                   {"depth_format", raster::depth_format_name(settings.depth_format)},
                   {"triangles", primitive_stats_json(s.primitives)},
                   {"pixels", {{"tested", s.pixels_tested}, {"written", s.pixels_written}}},
                   {"stages_ms", {{"transform", s.transform_ms}, {"raster", s.raster_ms}, {"resolve", s.resolve_ms}}}};
  if (fast) {
    outcome.stats["binning"] = binning_stats_json(s.binning);
    outcome.stats["stages_ms"]["setup"] = s.setup_ms;
  }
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

raster::SurfaceOptions surface_options(const RenderSettings& settings) {
  return {settings.subpixel_bits, settings.cull};
}

RenderOutcome render_depth_sort(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  raster::DepthSortStats s;
  RenderOutcome outcome{raster::render_depth_sort(scene, camera, surface_options(settings), &s), {}};
  outcome.stats = {{"polygons", {{"in", s.polygons.triangles_in}, {"culled_backface", s.polygons.culled_backface},
                                 {"rejected_outcode", s.polygons.rejected_outcode}, {"edge_on", s.polygons.edge_on},
                                 {"clipped_near", s.polygons.clipped_near}, {"painted", s.painted}}},
                   {"ordering", {{"pairs_examined", s.pairs_examined},
                                 {"passed_test", {{"1_depth", s.passed_test[1]}, {"2_bounds", s.passed_test[2]},
                                                  {"3_behind_plane", s.passed_test[3]}, {"4_in_front_of_plane", s.passed_test[4]},
                                                  {"5_projections_disjoint", s.passed_test[5]},
                                                  {"6_behind_over_overlap", s.passed_test[6]}}},
                                 {"reordered", s.reordered}, {"splits", s.splits},
                                 {"orient3d_calls", s.orient.calls}, {"orient3d_exact", s.orient.exact}}},
                   {"stages_ms", {{"sort", s.sort_ms}, {"paint", s.paint_ms}, {"resolve", s.resolve_ms}}}};
  return outcome;
}

RenderOutcome render_scanline(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  raster::ScanlineStats s;
  RenderOutcome outcome{raster::render_scanline(scene, camera, surface_options(settings), &s), {}};
  outcome.stats = {{"triangles", primitive_stats_json(s.primitives)},
                   {"scan", {{"runs", s.runs}, {"segments", s.segments}, {"overlap_segments", s.overlap_segments},
                             {"coherent_segments", s.coherent_segments}, {"pixel_compares", s.pixel_compares}}},
                   {"stages_ms", {{"setup", s.setup_ms}, {"scan", s.scan_ms}, {"resolve", s.resolve_ms}}}};
  return outcome;
}

RenderOutcome render_warnock(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  raster::WarnockStats s;
  RenderOutcome outcome{raster::render_warnock(scene, camera, surface_options(settings), &s), {}};
  outcome.stats = {{"triangles", primitive_stats_json(s.primitives)},
                   {"areas", {{"examined", s.areas}, {"empty", s.empty}, {"single", s.single}, {"surrounder", s.surrounder},
                              {"pixels", s.pixels}, {"classifications", s.classified}, {"max_level", s.max_level}}},
                   {"stages_ms", {{"setup", s.setup_ms}, {"subdivide", s.subdivide_ms}, {"resolve", s.resolve_ms}}}};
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

// An option taking one of the names in `choices` (case-insensitive), stored as its value.
template <class T>
void add_choice_option(CLI::App& command, const std::string& flag, T& target, const std::map<std::string, T>& choices,
                       const std::string& help, const std::string& default_name) {
  command.add_option(flag, target, help)->transform(CLI::CheckedTransformer(choices, CLI::ignore_case))->default_str(default_name);
}

}  // namespace

void add_raster_option(CLI::App& command, RenderSettings& settings) {
  add_choice_option(command, "--raster", settings.raster,
                    {{"fast", raster::RasterPath::Fast}, {"reference", raster::RasterPath::Reference}},
                    "Z-buffer path: fast (tiled, SIMD, threads) or reference (the exact scalar loop); "
                    "both give identical id and depth buffers",
                    "fast");
  std::map<std::string, raster::DepthFormat> formats;
  for (const raster::DepthFormat f : raster::depth_formats()) formats[raster::depth_format_name(f)] = f;
  add_choice_option(command, "--depth-format", settings.depth_format, formats,
                    "Z-buffer depth storage: inverse-w (the engine's float32 1/w), or the experiments fixed16, fixed24, "
                    "float32 (standard z) and float32-reversed (run by the reference path)",
                    "inverse-w");
}

const std::vector<std::string>& method_names() {
  static const std::vector<std::string> names{"zbuffer", "raycast", "bsp", "depthsort", "scanline", "warnock"};
  return names;
}

RenderOutcome render_with(const std::string& method, const Scene& scene, const Camera& camera,
                          const RenderSettings& settings) {
  if (method == "zbuffer") return render_zbuffer(scene, camera, settings);
  if (method == "raycast") return render_raycast(scene, camera, settings);
  if (method == "bsp") return render_bsp(scene, camera, settings);
  if (method == "depthsort") return render_depth_sort(scene, camera, settings);
  if (method == "scanline") return render_scanline(scene, camera, settings);
  if (method == "warnock") return render_warnock(scene, camera, settings);
  throw UsageError(fmt::format("unknown method '{}' (known: {})", method, fmt::join(method_names(), ", ")));
}

}  // namespace sightline::app
