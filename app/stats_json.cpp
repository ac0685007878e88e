#include "app/stats_json.hpp"

#include "core/pixel_filter.hpp"
#include "core/sample_pattern.hpp"
#include "raster/depth_format.hpp"

namespace sightline::app {
namespace {

nlohmann::json binning_stats_json(const BinningStats& b) {
  return {{"isa", b.isa},
          {"tiles", b.tiles},
          {"tiles_untouched", b.tiles_untouched},
          {"setup_triangles", b.setup_triangles},
          {"kernel_tier", {{"int32", b.kernel_tier[0]}, {"double", b.kernel_tier[1]}, {"int64", b.kernel_tier[2]}}},
          {"point_triangles", b.point_triangles},
          {"point_samples", b.point_samples},
          {"no_sample_triangles", b.no_sample_triangles},
          {"bin_entries", b.bin_entries},
          {"binning_bytes", b.binning_bytes},
          {"tile_edge_rejected", b.tile_edge_rejected},
          {"tile_depth_rejected", b.tile_depth_rejected},
          {"blocks_visited", b.blocks_visited},
          {"blocks_edge_rejected", b.blocks_edge_rejected},
          {"blocks_depth_rejected", b.blocks_depth_rejected},
          {"blocks_rasterized", b.blocks_rasterized},
          {"thin_rows", b.thin_rows},
          {"triangles_depth_rejected", b.triangles_depth_rejected}};
}

nlohmann::json zbuffer_json(const ZBufferStats& s, const RenderOptions& options) {
  nlohmann::json j = {{"raster", s.fast_path ? "fast" : "reference"},
                      {"depth_format", raster::depth_format_name(options.depth_format)},
                      {"triangles", primitive_stats_json(s.primitives)},
                      {"pixels", {{"tested", s.pixels_tested}, {"written", s.pixels_written}, {"exact_depth_ties", s.exact_depth_ties},
                                 {"exact_tie_multiprecision", s.exact_tie_multiprecision}}},
                      {"stages_ms", {{"transform", s.transform_ms}, {"raster", s.raster_ms}, {"resolve", s.resolve_ms}}}};
  if (s.fast_path) {
    j["binning"] = binning_stats_json(s.binning);
    j["clusters"] = {{"clusters", s.clusters.clusters},
                     {"frustum_culled", s.clusters.frustum_culled},
                     {"backface_culled", s.clusters.backface_culled},
                     {"facing", s.clusters.facing},
                     {"test_ms", s.clusters.test_ms},
                     {"occluders", s.clusters.occluders},
                     {"occlusion_culled", s.clusters.occlusion_culled},
                     {"occluded_triangles", s.clusters.occluded_triangles},
                     {"occlusion_ms", s.clusters.occlusion_ms},
                     {"hidden_estimate", s.clusters.hidden_estimate}};
    j["stages_ms"]["setup"] = s.setup_ms;
  }
  return j;
}

nlohmann::json raycast_json(const RayCastStats& s) {
  return {{"rays", s.rays},
          {"hits", s.hits},
          {"mrays_per_s", s.trace_ms > 0 ? double(s.rays) / (s.trace_ms * 1e3) : 0.0},
          {"stages_ms", {{"bvh_build", s.build_ms}, {"trace", s.trace_ms}, {"resolve", s.resolve_ms}}}};
}

nlohmann::json painter_json(const PainterStats& s) {
  const TraversalStats& t = s.traversal;
  return {{"traversal", {{"nodes_visited", t.nodes_visited}, {"subtrees_culled", t.subtrees_culled},
                         {"fragments_visited", t.fragments_visited}, {"eye_on_plane", t.eye_on_plane},
                         {"predicates", {{"calls", t.predicates.calls}, {"exact", t.predicates.exact}}}}},
          {"triangles", primitive_stats_json(s.primitives)},
          {"pixels", {{"tested", s.pixels_tested}, {"written", s.pixels_written}, {"blended", s.pixels_blended}}},
          {"stages_ms", {{"transform", s.transform_ms}, {"draw", s.draw_ms}, {"resolve", s.resolve_ms}}}};
}

nlohmann::json depth_sort_json(const DepthSortStats& s) {
  return {{"polygons", {{"in", s.polygons.triangles_in}, {"culled_backface", s.polygons.culled_backface},
                        {"rejected_outcode", s.polygons.rejected_outcode}, {"edge_on", s.polygons.edge_on},
                        {"clipped_near", s.polygons.clipped_near}, {"painted", s.painted}}},
          {"ordering", {{"pairs_examined", s.pairs_examined},
                        {"proved_by", {{"depth", s.proved_by.depth}, {"bounds", s.proved_by.bounds},
                                       {"behind_plane", s.proved_by.behind_plane},
                                       {"in_front_of_plane", s.proved_by.in_front_of_plane},
                                       {"projections_disjoint", s.proved_by.projections_disjoint},
                                       {"behind_over_overlap", s.proved_by.behind_over_overlap}}},
                        {"reordered", s.reordered}, {"splits", s.splits},
                        {"orient3d_calls", s.orient.calls}, {"orient3d_exact", s.orient.exact}}},
          {"stages_ms", {{"sort", s.sort_ms}, {"paint", s.paint_ms}, {"resolve", s.resolve_ms}}}};
}

nlohmann::json scanline_json(const ScanlineStats& s) {
  return {{"triangles", primitive_stats_json(s.primitives)},
          {"scan", {{"runs", s.runs}, {"segments", s.segments}, {"overlap_segments", s.overlap_segments},
                    {"coherent_segments", s.coherent_segments}, {"pixel_compares", s.pixel_compares}}},
          {"stages_ms", {{"setup", s.setup_ms}, {"scan", s.scan_ms}, {"resolve", s.resolve_ms}}}};
}

nlohmann::json warnock_json(const WarnockStats& s) {
  return {{"triangles", primitive_stats_json(s.primitives)},
          {"areas", {{"examined", s.areas}, {"empty", s.empty}, {"single", s.single}, {"surrounder", s.surrounder},
                     {"pixels", s.pixels}, {"classifications", s.classified}, {"max_level", s.max_level}}},
          {"stages_ms", {{"setup", s.setup_ms}, {"subdivide", s.subdivide_ms}, {"resolve", s.resolve_ms}}}};
}

// One overload per alternative of RenderStats::detail, for std::visit.
struct DetailJson {
  const RenderOptions& options;
  nlohmann::json operator()(const ZBufferStats& s) const { return zbuffer_json(s, options); }
  nlohmann::json operator()(const RayCastStats& s) const { return raycast_json(s); }
  nlohmann::json operator()(const PainterStats& s) const { return painter_json(s); }
  nlohmann::json operator()(const DepthSortStats& s) const { return depth_sort_json(s); }
  nlohmann::json operator()(const ScanlineStats& s) const { return scanline_json(s); }
  nlohmann::json operator()(const WarnockStats& s) const { return warnock_json(s); }
};

}  // namespace

nlohmann::json primitive_stats_json(const PrimitiveStats& p) {
  return {{"in", p.triangles_in},           {"culled_backface", p.culled_backface},
          {"rejected_outcode", p.rejected_outcode}, {"culled_frustum", p.culled_frustum}, {"clipped", p.clipped},
          {"clipped_away", p.clipped_away}, {"degenerate", p.degenerate},
          {"rasterized", p.rasterized}};
}

nlohmann::json render_stats_json(const RenderStats& stats, const RenderOptions& options) {
  return std::visit(DetailJson{options}, stats.detail);
}

nlohmann::json antialias_stats_json(const AntiAliasStats& stats, const AntiAliasing& aa) {
  nlohmann::json out;
  out["aa"] = aa.exact ? std::string("exact") : sampling_name(aa.sampling);
  out["filter"] = {{"kind", filter_name(aa.filter.kind)}, {"radius", aa.filter.radius}};
  if (stats.exact) {
    const ExactCoverageStats& s = *stats.exact;
    out["exact"] = {{"fragments", s.fragments},       {"fragments_culled", s.fragments_culled},
                    {"fragments_clipped", s.fragments_clipped}, {"pixel_visits", s.pixel_visits},
                    {"visible_parts", s.visible_parts}, {"max_pieces", s.max_pieces},
                    {"ms", s.ms}};
  }
  if (stats.supersample) {
    const SupersampleStats& s = *stats.supersample;
    out["visibility"] = stats.visibility == Method::RayCast ? "raycast" : "zbuffer";
    out["supersample"] = {{"frames", s.frames}, {"samples", s.samples}, {"visibility_ms", s.visibility_ms},
                          {"filter_ms", s.filter_ms}};
  }
  return out;
}

}  // namespace sightline::app
